// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A libFuzzer target for the point-file readers: each input is written to a
// file of the extension MESHLESS_FUZZ_EXTENSION (".ply", ".off" or ".xyz")
// and read by `read_points<3>()` (and, for PLY and columns, `read_points<4>()`).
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

#ifndef MESHLESS_FUZZ_EXTENSION
#error "define MESHLESS_FUZZ_EXTENSION as \".ply\", \".off\" or \".xyz\""
#endif

namespace {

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
    return dir + "/input" MESHLESS_FUZZ_EXTENSION;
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

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = input_path();
  {
    std::ofstream os(path, std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  read<3>(path);
  if (std::string(MESHLESS_FUZZ_EXTENSION) != ".off") read<4>(path);
  return 0;
}
