// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A libFuzzer target for the point-file readers: each input is written to a
// file of the extension of the target, ".ply", ".off" or ".xyz", and read by
// `read_points<3>()` (and, for PLY and columns, `read_points<4>()`).  One
// object serves the three targets fuzz_ply, fuzz_off and fuzz_xyz: the
// extension is the end of the program's name (test/CMakeLists.txt).
// A reader may refuse the input (std::invalid_argument, std::runtime_error);
// it must not crash, read out of bounds, leak, hang or allocate without
// bound (libFuzzer's -rss_limit_mb and AddressSanitizer report those).

#include <CGAL/Meshless_subdivision/IO.h>

#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

/// the extension of the input files, from the program's name (LLVMFuzzerInitialize())
std::string extension;

/// the file each input is written to, in a directory of its own removed at exit
const std::string& input_path() {
  static const std::string path = [] {
    std::string t = (std::filesystem::temp_directory_path() / "meshless_fuzz_XXXXXX").string();
    std::vector<char> name(t.begin(), t.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) std::abort();
    static std::string dir = name.data();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    return dir + "/input" + extension;
  }();
  return path;
}

template <int m>
void read(const std::string& path) {
  try {
    const auto points = CGAL::Meshless_subdivision::read_points<m>(path, 1);
    if (points.empty()) std::abort();  // read_points promises at least min_points points
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
}

}  // namespace

/// sets the extension from the program's name: fuzz_ply, fuzz_off or fuzz_xyz.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  const std::string name = *argc > 0 ? std::filesystem::path((*argv)[0]).filename().string() : std::string();
  for (const char* format : {"ply", "off", "xyz"})
    if (name == std::string("fuzz_") + format) extension = std::string(".") + format;
  if (extension.empty()) {
    std::fprintf(stderr, "%s: the program's name must be fuzz_ply, fuzz_off or fuzz_xyz (the format it reads)\n",
                 name.c_str());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = input_path();
  {
    std::ofstream os(path, std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  read<3>(path);
  if (extension != ".off") read<4>(path);
  return 0;
}
