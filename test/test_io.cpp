// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Point-set input and output: round trips, refused input, atomic writing.

#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/duplicate_points.h>
#include <CGAL/Meshless_subdivision/sampling.h>

#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace fs = std::filesystem;

namespace {

class IO_test : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string t = (fs::temp_directory_path() / "meshless_io_XXXXXX").string();
    std::vector<char> name(t.begin(), t.end());
    name.push_back('\0');
    ASSERT_NE(::mkdtemp(name.data()), nullptr);
    dir_ = name.data();
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    for (const auto& e : fs::recursive_directory_iterator(dir_, ec))
      fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  void write_text(const std::string& name, const std::string& text) const {
    std::ofstream os(path(name), std::ios::binary);
    os << text;
  }
  std::vector<std::string> files(const std::string& d) const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  std::string dir_;
};

/// returns points with awkward coordinates: thirds, -0, subnormals, huge and tiny values.
template <int m>
MS::Point_vector<m> awkward_points(std::size_t n) {
  MS::Point_vector<m> p = MS::random_sphere_points<m>(n, 42);
  p[0].setConstant(1. / 3.);
  p[1].setConstant(-0.);
  p[2].setConstant(std::numeric_limits<double>::denorm_min());
  p[3].setConstant(1e300);
  p[4].setConstant(-1e-300);
  p[5].setConstant(std::nextafter(1., 2.));
  return p;
}

/// expects `a` and `b` to hold the same doubles, to the bit.
template <int m>
void expect_bitwise_equal(const MS::Point_vector<m>& a, const MS::Point_vector<m>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < m; ++c)
      ASSERT_EQ(std::memcmp(&a[i][c], &b[i][c], sizeof(double)), 0)
          << "point " << i << " coordinate " << c << ": " << a[i][c] << " vs " << b[i][c];
}

/// returns the message of the std::invalid_argument that `f` throws ("" if none).
template <class F>
std::string invalid_argument_message(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("WRONG EXCEPTION TYPE: ") + e.what();
  }
  return "NO EXCEPTION";
}

#define EXPECT_REFUSED(expr, ...)                                                  \
  do {                                                                             \
    const std::string message_ = invalid_argument_message([&] { (void)(expr); }); \
    for (const char* key_ : {__VA_ARGS__})                                         \
      EXPECT_NE(message_.find(key_), std::string::npos)                            \
          << "message '" << message_ << "' lacks '" << key_ << "'";                \
  } while (0)

// ---------------------------------------------------------------------------
// Round trips

TEST_F(IO_test, BinaryPlyRoundTripIsExactToTheBit) {
  const auto p = awkward_points<3>(500);
  MS::write_points<3>(path("a.ply"), p);
  std::ifstream in(path("a.ply"), std::ios::binary);
  std::string l1, l2;
  std::getline(in, l1);
  std::getline(in, l2);
  EXPECT_EQ(l1, "ply");
  EXPECT_EQ(l2, "format binary_little_endian 1.0");
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("a.ply")));
}

TEST_F(IO_test, AsciiPlyRoundTripIsExact) {
  const auto p = awkward_points<3>(300);
  MS::write_points<3>(path("a.ply"), p, true);
  std::ifstream in(path("a.ply"));
  std::string l1, l2;
  std::getline(in, l1);
  std::getline(in, l2);
  EXPECT_EQ(l2, "format ascii 1.0");
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("a.ply")));
}

TEST_F(IO_test, XyzRoundTripIsExact) {
  const auto p = awkward_points<3>(300);
  MS::write_points<3>(path("a.xyz"), p);
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("a.xyz")));
  MS::write_points<3>(path("a.TXT"), p);
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("a.TXT")));
}

TEST_F(IO_test, OffIsReadByCgal) {
  const auto p = awkward_points<3>(50);
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n# a comment\n" << p.size() << " 1 0\n";
  for (const auto& v : p) os << v[0] << " " << v[1] << " " << v[2] << "\n";
  os << "3 0 1 2\n";
  write_text("a.off", os.str());
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("a.off")));
}

TEST_F(IO_test, ColumnsAndPlyRoundTripInDimensionsFourAndFive) {
  const auto p4 = awkward_points<4>(200);
  MS::write_points<4>(path("a4.xyz"), p4);
  expect_bitwise_equal<4>(p4, MS::read_points<4>(path("a4.xyz")));
  MS::write_points<4>(path("a4.ply"), p4);
  expect_bitwise_equal<4>(p4, MS::read_points<4>(path("a4.ply")));
  MS::write_points<4>(path("a4a.ply"), p4, true);
  expect_bitwise_equal<4>(p4, MS::read_points<4>(path("a4a.ply")));

  const auto p5 = awkward_points<5>(200);
  MS::write_points<5>(path("a5.txt"), p5);
  expect_bitwise_equal<5>(p5, MS::read_points<5>(path("a5.txt")));
  MS::write_points<5>(path("a5.ply"), p5);
  expect_bitwise_equal<5>(p5, MS::read_points<5>(path("a5.ply")));
}

TEST_F(IO_test, ColumnFilesFollowTheXyzConventions) {
  // a count line, comments, blank lines, CRLF, extra columns (normals), commas, a '+' sign
  write_text("a.xyz", "5\n# comment\n\n1 0 0 9 9 9\r\n0,1,0\n  0; 0; 1\n-1 0 0 red\n+0 -1 0\n");
  const auto p = MS::read_points<3>(path("a.xyz"));
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], MS::Vector<3>(1, 0, 0));
  EXPECT_EQ(p[1], MS::Vector<3>(0, 1, 0));
  EXPECT_EQ(p[2], MS::Vector<3>(0, 0, 1));
  EXPECT_EQ(p[3], MS::Vector<3>(-1, 0, 0));
  EXPECT_EQ(p[4], MS::Vector<3>(0, -1, 0));
  // PWN: points with normals, normals ignored
  write_text("a.pwn", "1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n0 0 -1 0 0 -1\n");
  EXPECT_EQ(MS::read_points<3>(path("a.pwn"))[3], MS::Vector<3>(0, 0, -1));
  // read in R^4, a file of six columns gives the first four
  write_text("b.xyz", "1 2 3 4 5 6\n7 8 9 10 11 12\n");
  EXPECT_EQ(MS::read_points<4>(path("b.xyz"), 2)[1], MS::Vector<4>(7, 8, 9, 10));
}

TEST_F(IO_test, PlyFromOtherWritersIsRead) {
  // CGAL's own binary writer
  typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;
  const auto p = awkward_points<3>(100);
  std::vector<Point_3> q;
  for (const auto& v : p) q.emplace_back(v[0], v[1], v[2]);
  ASSERT_TRUE(CGAL::IO::write_PLY(path("cgal.ply"), q, CGAL::parameters::use_binary_mode(true)));
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("cgal.ply")));
  // float properties, other properties, a face element, big endian
  write_text("f.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "1 0 0 255\n0 1 0 0\n0 0 1 0\n0.5 0.5 0.5 1\n3 0 1 2\n");
  const auto f = MS::read_points<3>(path("f.ply"));
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[3], MS::Vector<3>(0.5, 0.5, 0.5));
  std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                   "property double z\nend_header\n";
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) {
      const double x = p[static_cast<std::size_t>(k)][c];
      std::uint64_t u;
      std::memcpy(&u, &x, 8);
      for (int b = 7; b >= 0; --b) be += static_cast<char>((u >> (8 * b)) & 0xFF);
    }
  write_text("be.ply", be);
  const auto g = MS::read_points<3>(path("be.ply"));
  ASSERT_EQ(g.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(g[k], p[k]);
}

// The per-point properties besides coordinates and normals: read from the
// vertex element of ASCII, binary and big-endian files, in the file's order;
// list properties named, not read; written back in their own types (integers
// rounded and clamped) and read again.
TEST_F(IO_test, PointPropertiesRoundTrip) {
  write_text("f.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "property float nx\nproperty uchar red\nproperty list uchar int idx\nproperty short t\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "1 0 0 0 255 2 7 8 -3\n0 1 0 0 0 0 4\n0 0 1 0 0 1 5 0\n0.5 0.5 0.5 0 1 0 -32768\n3 0 1 2\n");
  MS::Point_properties f = MS::read_point_properties<3>(path("f.ply"));
  EXPECT_EQ(f.names, (std::vector<std::string>{"red", "t"}));
  EXPECT_EQ(f.types, (std::vector<std::string>{"uchar", "short"}));
  EXPECT_EQ(f.not_read, (std::vector<std::string>{"idx"}));
  EXPECT_EQ(f.values, (std::vector<double>{255, -3, 0, 4, 0, 0, 1, -32768}));
  // big endian: a double x y z, a ushort and a float
  std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                   "property double z\nproperty ushort u\nproperty float w\nend_header\n";
  for (int k = 0; k < 2; ++k) {
    for (int c = 0; c < 3; ++c) be += std::string(8, '\0');
    const unsigned u = k == 0 ? 513u : 65535u;
    be += static_cast<char>(u >> 8);
    be += static_cast<char>(u & 0xFF);
    const float w = k == 0 ? 0.25f : -1.5f;
    std::uint32_t b;
    std::memcpy(&b, &w, 4);
    for (int i = 3; i >= 0; --i) be += static_cast<char>((b >> (8 * i)) & 0xFF);
  }
  write_text("be.ply", be);
  const MS::Point_properties g = MS::read_point_properties<3>(path("be.ply"));
  EXPECT_EQ(g.names, (std::vector<std::string>{"u", "w"}));
  EXPECT_EQ(g.values, (std::vector<double>{513, 0.25, 65535, -1.5}));
  // written and read again, ASCII and binary, with normals and without
  const auto p = awkward_points<3>(50);
  MS::Point_vector<3> normals(p.size(), MS::Vector<3>(0., 0., 1.));
  MS::Point_properties q;
  q.names = {"red", "intensity", "label", "weight"};
  q.types = {"uchar", "float", "short", "double"};
  for (std::size_t i = 0; i < p.size(); ++i)
    q.values.insert(q.values.end(), {300. - 7. * double(i), 0.1 * double(i), -40000. + 1999.6 * double(i), p[i][0]});
  for (bool ascii : {false, true})
    for (bool with_normals : {false, true}) {
      MS::write_points_with_properties<3>(path("q.ply"), p, with_normals ? normals : MS::Point_vector<3>(), q, ascii);
      expect_bitwise_equal<3>(p, MS::read_points<3>(path("q.ply")));
      const MS::Point_properties r = MS::read_point_properties<3>(path("q.ply"));
      ASSERT_EQ(r.names, q.names);
      ASSERT_EQ(r.types, q.types);
      ASSERT_EQ(r.values.size(), q.values.size());
      for (std::size_t k = 0; k < q.values.size(); ++k)
        ASSERT_EQ(r.values[k], MS::internal::ply_stored_value(q.values[k], q.types[k % 4])) << k;
    }
  EXPECT_EQ(MS::internal::ply_stored_value(300., "uchar"), 255.);
  EXPECT_EQ(MS::internal::ply_stored_value(-2., "uchar"), 0.);
  EXPECT_EQ(MS::internal::ply_stored_value(127.5, "uchar"), 128.);
  MS::Point_properties bad = q;
  bad.types[1] = "float128";
  EXPECT_REFUSED(MS::write_points_with_properties<3>(path("bad.ply"), p, normals, bad), "intensity", "float128");
  // formats without properties
  MS::write_points<3>(path("p.xyz"), p);
  EXPECT_EQ(MS::read_point_properties<3>(path("p.xyz")).size(), 0u);
}

// ---------------------------------------------------------------------------
// Refused input

TEST_F(IO_test, MissingAndEmptyFilesAreRefused) {
  EXPECT_REFUSED(MS::read_points<3>(path("nothing.xyz")), "cannot open", "nothing.xyz");
  EXPECT_REFUSED(MS::read_points<3>(path("nothing.ply")), "cannot open");
  EXPECT_REFUSED(MS::read_points<3>(dir_ + "/"), "directory");
  write_text("empty.xyz", "");
  EXPECT_REFUSED(MS::read_points<3>(path("empty.xyz")), "contains no points");
  write_text("empty.ply", "");
  EXPECT_REFUSED(MS::read_points<3>(path("empty.ply")), "contains no points");
  write_text("comments.xyz", "# nothing\n\n   \n# here\n");
  EXPECT_REFUSED(MS::read_points<3>(path("comments.xyz")), "contains no points");
}

TEST_F(IO_test, TextThatIsNotNumbersIsRefusedWithItsLineAndToken) {
  write_text("a.xyz", "1 0 0\n0 1 0\n0 abc 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("a.xyz")), "line 3", "'abc'", "not a number");
  write_text("b.csv", "x,y,z\n1,0,0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("b.csv")), "line 1", "'x'");
  write_text("c.xyz", "1 0 0\n0 1 0\n0 0 1e5x\n");
  EXPECT_REFUSED(MS::read_points<3>(path("c.xyz")), "line 3", "'1e5x'");
}

TEST_F(IO_test, ShortLinesAreRefusedWithTheLineNumber) {
  write_text("a.xyz", "1 0 0\n0 1\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("a.xyz")), "line 2", "2 numbers", "needs 3", "its dimension m");
  write_text("b.xyz", "1 0 0\n0 1 0\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<4>(path("b.xyz")), "line 1", "needs 4");
}

TEST_F(IO_test, NanAndInfiniteCoordinatesAreRefused) {
  write_text("a.xyz", "1 0 0\n0 1 0\n0 0 1\nnan 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("a.xyz")), "line 4", "NaN", "point 3");
  write_text("b.xyz", "1 0 0\n0 1 0\n0 0 1\n0 -inf -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("b.xyz")), "line 4", "infinite");
  write_text("c.xyz", "1 0 0\n0 1 0\n0 0 1\n0 1e999 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("c.xyz")), "line 4", "infinite");
  // in a binary PLY: by point index
  auto p = awkward_points<3>(20);
  p[7][1] = std::numeric_limits<double>::quiet_NaN();
  MS::write_points<3>(path("d.ply"), p);
  EXPECT_REFUSED(MS::read_points<3>(path("d.ply")), "point 7", "NaN");
  p[7][1] = -std::numeric_limits<double>::infinity();
  MS::write_points<3>(path("e.ply"), p);
  EXPECT_REFUSED(MS::read_points<3>(path("e.ply")), "point 7", "infinite");
  write_text("f.off", "OFF\n4 0 0\n1 0 0\n0 1 0\n0 0 NaN\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("f.off")), "line 5", "NaN");
  // in an ASCII PLY: by line, after the header and the entries of the elements before the vertices
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                             "property double z\nend_header\n";
  write_text("g.ply", header + "1 0 0\n0 1 0\n0 0 nan\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("g.ply")), "line 10", "NaN", "point 2");
  write_text("h.ply", header + "1 0 0\n0 1 0\n0 0 1\n-inf 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("h.ply")), "line 11", "infinite", "point 3");
  write_text("i.ply", "ply\nformat ascii 1.0\nelement other 2\nproperty int a\nelement vertex 4\n"
                      "property double x\nproperty double y\nproperty double z\nend_header\n5\n6\n"
                      "1 0 0\n0 1 0\n0 0 1\n0 NaN -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("i.ply")), "line 15", "NaN", "point 3");
}

TEST_F(IO_test, TruncatedAndMalformedPlyIsRefused) {
  const auto p = awkward_points<3>(100);
  MS::write_points<3>(path("a.ply"), p);
  const auto size = fs::file_size(path("a.ply"));
  fs::resize_file(path("a.ply"), size / 2);
  EXPECT_REFUSED(MS::read_points<3>(path("a.ply")), "truncated", "100 vertices");
  // cut within the last vertex
  MS::write_points<3>(path("b.ply"), p);
  fs::resize_file(path("b.ply"), size - 5);
  EXPECT_REFUSED(MS::read_points<3>(path("b.ply")), "100 vertices", "99");
  // cut within the header
  MS::write_points<3>(path("c.ply"), p);
  fs::resize_file(path("c.ply"), 40);
  EXPECT_REFUSED(MS::read_points<3>(path("c.ply")), "end_header");
  // ASCII with fewer vertex lines than announced
  write_text("d.ply", "ply\nformat ascii 1.0\nelement vertex 10\nproperty double x\nproperty double y\n"
                      "property double z\nend_header\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n-1 0 0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("d.ply")), "10 vertices", "at most 5");
  write_text("e.ply", "solid x\nfacet normal 0 0 1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("e.ply")), "not a PLY file");
  write_text("f.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty int x\nproperty int y\nproperty int z\n"
                      "end_header\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("f.ply")), "float or double", "int");
  write_text("g.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nend_header\n"
                      "1 0\n0 1\n0 0\n0 0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("g.ply")), "'z'");
  write_text("h.ply", "ply\nformat binary_middle_endian 1.0\nelement vertex 4\nend_header\n");
  EXPECT_REFUSED(MS::read_points<3>(path("h.ply")), "format");
  // 3D points asked for in R^4
  MS::write_points<3>(path("i.ply"), p);
  EXPECT_REFUSED(MS::read_points<4>(path("i.ply")), "'x0'", "points of dimension 3");
}

TEST_F(IO_test, TruncatedAndMalformedOffIsRefused) {
  write_text("a.off", "OFF\n10 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n-1 0 0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("a.off")), "10 vertices", "only 5");
  write_text("b.off", "COFF\n4 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("b.off")), "line 1", "OFF");
  write_text("c.off", "OFF\n4 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("c.off")), "line 2");
  write_text("d.off", "OFF\n4 0 0\n1 0 0\n0 1\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("d.off")), "line 4");
  write_text("e.off", "OFF\n4 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n");
  EXPECT_REFUSED(MS::read_points<4>(path("e.off")), "OFF files hold 3D points");
}

TEST_F(IO_test, TooFewPointsAndUnknownExtensionsAreRefused) {
  write_text("a.xyz", "1 0 0\n0 1 0\n0 0 1\n");
  EXPECT_REFUSED(MS::read_points<3>(path("a.xyz")), "holds 3 points", "at least 4");
  EXPECT_EQ(MS::read_points<3>(path("a.xyz"), 3).size(), 3u);
  EXPECT_REFUSED(MS::read_points<3>(path("a.xyz"), 10), "at least 10");
  write_text("b.xyz", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_REFUSED(MS::read_points<4>(path("b.xyz")), "at least 5");
  write_text("c.obj", "v 1 0 0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("c.obj")), "'.obj'", "not supported");
  EXPECT_REFUSED(MS::write_points<3>(path("c.obj"), awkward_points<3>(10)), "'.obj'", "not supported");
  EXPECT_REFUSED(MS::check_output_path<3>(path("out.off")), "not supported");
  EXPECT_FALSE(fs::exists(path("out.off")));
}

// ---------------------------------------------------------------------------
// Duplicates

TEST(Duplicates, MergeRemovesExactlyThePlantedDuplicatesAndKeepsTheOrder) {
  const auto base = MS::random_sphere_points<3>(50, 7);
  MS::Point_vector<3> p;
  std::vector<std::size_t> planted;  // indices in p of the planted copies
  for (std::size_t i = 0; i < base.size(); ++i) {
    p.push_back(base[i]);
    if (i == 10) {
      planted.push_back(p.size());
      p.push_back(base[3]);
    }
    if (i == 20) {
      planted.push_back(p.size());
      p.push_back(base[3]);
      planted.push_back(p.size());
      p.push_back(base[20]);
    }
  }
  planted.push_back(p.size());
  p.push_back(base[49]);
  // a near duplicate is not a duplicate; -0 is 0
  MS::Vector<3> near = base[5];
  near[0] = std::nextafter(near[0], 2.);
  p.push_back(near);
  MS::Point_vector<3> z(2);
  z[0] = MS::Vector<3>(0., 1., 0.5);
  z[1] = MS::Vector<3>(-0., 1., 0.5);

  auto d = MS::find_duplicate_points<3>(p);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ((*d)[0], 3u);
  EXPECT_EQ((*d)[1], planted[0]);

  MS::Point_vector<3> expected(base.begin(), base.end());
  expected.push_back(near);
  MS::Point_vector<3> q = p;
  EXPECT_EQ(MS::merge_duplicate_points<3>(q), planted.size());
  ASSERT_EQ(q.size(), expected.size());
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q[i], expected[i]) << i;
  EXPECT_FALSE(MS::find_duplicate_points<3>(q).has_value());
  EXPECT_EQ(MS::merge_duplicate_points<3>(q), 0u);

  EXPECT_EQ(MS::merge_duplicate_points<3>(z), 1u);
  EXPECT_EQ(z.size(), 1u);

  MS::Point_vector<4> w = MS::random_sphere_points<4>(1000, 3);
  w.push_back(w[999]);
  w.insert(w.begin(), w[500]);  // now w[0] == w[501]
  d = MS::find_duplicate_points<4>(w);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ((*d)[0], 0u);
  EXPECT_EQ((*d)[1], 501u);
  EXPECT_EQ(MS::merge_duplicate_points<4>(w), 2u);
  EXPECT_EQ(w.size(), 1000u);
}

// ---------------------------------------------------------------------------
// Atomic writing

TEST_F(IO_test, AnUnwritablePathThrowsAndLeavesNothing) {
  const auto p = awkward_points<3>(100);
  const std::string missing = path("no/such/dir/out.ply");
  try {
    MS::write_points<3>(missing, p);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out.ply"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(files(dir_).empty());
  EXPECT_THROW(MS::write_values(path("no/values.txt"), {1., 2.}), std::runtime_error);
  EXPECT_TRUE(files(dir_).empty());

  // a directory as the output
  fs::create_directory(path("d.ply"));
  EXPECT_REFUSED(MS::write_points<3>(path("d.ply"), p), "directory");
  EXPECT_TRUE(files(path("d.ply")).empty());

  // a read-only directory (root may write anyway: then there is nothing to check)
  fs::create_directory(path("ro"));
  ::chmod(path("ro").c_str(), 0555);
  if (::geteuid() != 0) {
    try {
      MS::write_points<3>(path("ro/out.xyz"), p);
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(files(path("ro")).empty());
  }
}

TEST_F(IO_test, WritingOverAFileReplacesItWhole) {
  const auto big = awkward_points<3>(2000);
  const auto small = MS::random_sphere_points<3>(10, 1);
  for (const char* name : {"a.ply", "a.xyz"}) {
    MS::write_points<3>(path(name), big, true);
    const auto size_big = fs::file_size(path(name));
    MS::write_points<3>(path(name), small);
    expect_bitwise_equal<3>(small, MS::read_points<3>(path(name)));
    MS::write_points<3>(path("fresh_") + name, small);
    EXPECT_EQ(fs::file_size(path(name)), fs::file_size(path(std::string("fresh_") + name)));
    EXPECT_LT(fs::file_size(path(name)), size_big);
  }
  EXPECT_EQ(files(dir_), (std::vector<std::string>{"a.ply", "a.xyz", "fresh_a.ply", "fresh_a.xyz"}));
  // the permissions of a replaced file are kept
  ::chmod(path("a.xyz").c_str(), 0640);
  MS::write_points<3>(path("a.xyz"), big);
  struct stat st;
  ASSERT_EQ(::stat(path("a.xyz").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST_F(IO_test, WriteValuesWritesOneNumberALine) {
  const std::vector<double> v = {1. / 3., -0., 1e-310, 2.5, std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN()};
  MS::write_values(path("v.txt"), v);
  std::ifstream in(path("v.txt"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), v.size());
  for (std::size_t i = 0; i < 4; ++i) {
    const double x = std::strtod(lines[i].c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&x, &v[i], sizeof x), 0) << lines[i];
  }
  EXPECT_EQ(lines[4], "inf");
  EXPECT_EQ(lines[5], "nan");
  EXPECT_EQ(files(dir_), std::vector<std::string>{"v.txt"});
}


// ---------------------------------------------------------------------------
// Files that are not regular, long names, streams

TEST_F(IO_test, ANamedPipeIsOpenedOnceAndReadAsAStream) {
  const auto p = awkward_points<3>(300);
  MS::write_points<3>(path("src.ply"), p);
  MS::write_points<3>(path("src.xyz"), p);
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << p.size() << " 0 0\n";
  for (const auto& v : p) off << v[0] << " " << v[1] << " " << v[2] << "\n";
  write_text("src.off", off.str());
  for (const std::string ext : {".ply", ".xyz", ".off"}) {
    const std::string fifo = path("pipe" + ext);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::ifstream in(path("src" + ext), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    // the writer opens the pipe once: a reader that opened it twice would wait for a second writer
    std::thread writer([&] {
      std::ofstream os(fifo, std::ios::binary);
      os << bytes;
    });
    const MS::Point_vector<3> q = MS::read_points<3>(fifo);
    writer.join();
    expect_bitwise_equal<3>(p, q);
  }
}

TEST_F(IO_test, AnOutputThatIsNotARegularFileIsRefusedAndLeftAsItIs) {
  const auto p = awkward_points<3>(20);
  ASSERT_EQ(::mkfifo(path("fifo.ply").c_str(), 0600), 0);
  EXPECT_REFUSED(MS::check_output_path<3>(path("fifo.ply")), "named pipe", "regular file");
  EXPECT_REFUSED(MS::write_points<3>(path("fifo.ply"), p), "named pipe");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(path("fifo.ply"))));
  MS::write_points<3>(path("target.ply"), p);
  fs::create_symlink(path("target.ply"), path("link.ply"));
  const auto before = fs::file_size(path("target.ply"));
  EXPECT_REFUSED(MS::write_points<3>(path("link.ply"), awkward_points<3>(200)), "symbolic link");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(path("link.ply"))));
  EXPECT_EQ(fs::file_size(path("target.ply")), before);
  EXPECT_REFUSED(MS::write_values("/dev/null", {1.}), "device");
  EXPECT_REFUSED(MS::check_output_path<3>("/dev/null"), "device");  // (before its missing extension)
  EXPECT_EQ(files(dir_), (std::vector<std::string>{"fifo.ply", "link.ply", "target.ply"}));
}

TEST_F(IO_test, ANameTooLongForItsTemporaryFileIsRefusedBeforeWriting) {
  const long name_max = ::pathconf(dir_.c_str(), _PC_NAME_MAX);
  ASSERT_GT(name_max, 20);
  const std::size_t suffix = std::strlen(".tmp-XXXXXX");
  const std::string too_long = std::string(static_cast<std::size_t>(name_max) - suffix - 3, 'a') + ".xyz";
  const std::string longest = std::string(static_cast<std::size_t>(name_max) - suffix - 4, 'a') + ".xyz";
  const std::string name_max_text = std::to_string(name_max);  // (outlives the macro's list of keys)
  EXPECT_REFUSED(MS::check_output_path<3>(path(too_long)), "temporary", name_max_text.c_str());
  EXPECT_TRUE(files(dir_).empty());
  const auto p = awkward_points<3>(20);
  MS::check_output_path<3>(path(longest));
  MS::write_points<3>(path(longest), p);
  expect_bitwise_equal<3>(p, MS::read_points<3>(path(longest)));
}

TEST_F(IO_test, SeveralFilesAreWrittenAllOrNone) {
  const std::vector<double> a = {1., 2.}, b = {3.};
  MS::write_values(path("old.txt"), {7.});
  auto boom = [](std::ostream&) { throw std::runtime_error("boom"); };
  EXPECT_THROW(MS::internal::write_all_atomically(
                   {MS::internal::values_file(path("a.txt"), a), MS::internal::Output_file{path("b.txt"), boom}}),
               std::runtime_error);
  EXPECT_EQ(files(dir_), std::vector<std::string>{"old.txt"});
  EXPECT_THROW(MS::internal::write_all_atomically(
                   {MS::internal::values_file(path("old.txt"), a), MS::internal::Output_file{path("b.txt"), boom}}),
               std::runtime_error);
  EXPECT_EQ(files(dir_), std::vector<std::string>{"old.txt"});
  EXPECT_EQ(fs::file_size(path("old.txt")), 2u);  // "7\n", unchanged
  // a signal handler's removal takes both temporary files, and nothing is written
  std::vector<std::string> during;
  auto interrupted = [&](std::ostream&) {
    MS::remove_unfinished_output();
    during = files(dir_);
  };
  EXPECT_THROW(MS::internal::write_all_atomically(
                   {MS::internal::values_file(path("a.txt"), a), MS::internal::Output_file{path("b.txt"), interrupted}}),
               std::runtime_error);
  EXPECT_EQ(during, std::vector<std::string>{"old.txt"});
  EXPECT_EQ(files(dir_), std::vector<std::string>{"old.txt"});
  MS::internal::write_all_atomically({MS::internal::values_file(path("a.txt"), a),
                                      MS::internal::values_file(path("b.txt"), b)});
  EXPECT_EQ(files(dir_), (std::vector<std::string>{"a.txt", "b.txt", "old.txt"}));
}

TEST_F(IO_test, PlyPropertiesOfUnknownTypeAreRefusedByName) {
  write_text("a.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float128 w\n"
                      "property double x\nproperty double y\nproperty double z\nend_header\n" +
                      std::string(4 * 40, '\0'));
  EXPECT_REFUSED(MS::read_points<3>(path("a.ply")), "line 4", "'w'", "'float128'");
  write_text("b.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                      "property double z\nelement face 1\nproperty list uchar int24 vertex_indices\nend_header\n"
                      "1 0 0\n0 1 0\n0 0 1\n0 0 0\n3 0 1 2\n");
  EXPECT_REFUSED(MS::read_points<3>(path("b.ply")), "line 8", "'int24'");
}

TEST_F(IO_test, PlyCountsThatTheFileCannotHoldAreRefusedBeforeReading) {
  const std::string xyz = "property double x\nproperty double y\nproperty double z\n";
  std::string four(4 * 24, '\0');
  // an element without properties of 10^12 entries before the vertices
  write_text("a.ply", "ply\nformat binary_little_endian 1.0\nelement nothing 1000000000000\nelement vertex 4\n" +
                          xyz + "end_header\n" + four);
  EXPECT_REFUSED(MS::read_points<3>(path("a.ply")), "line 3", "1000000000000", "'nothing'", "without properties");
  // faces beyond the size of the file
  write_text("b.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4\n" + xyz +
                          "element face 4000000000\nproperty list uint int vertex_indices\nend_header\n" + four);
  EXPECT_REFUSED(MS::read_points<3>(path("b.ply")), "line 7", "4000000000", "'face'", "at most 0");
  // vertices beyond the size of the file
  write_text("c.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\n" + xyz + "end_header\n0 0 0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("c.ply")), "1000000000 vertices", "truncated");
  // a list count in the data beyond the rest of the file (CGAL's reader would size its buffer by it)
  std::string list_file = "ply\nformat binary_little_endian 1.0\nelement vertex 4\n" + xyz +
                          "element face 1\nproperty list uint int vertex_indices\nend_header\n" + four;
  list_file += std::string("\xFF\xFF\xFF\x7F", 4) + std::string(8, '\0');
  write_text("e.ply", list_file);
  EXPECT_EQ(MS::read_points<3>(path("e.ply")).size(), 4u);  // (the faces after the vertices are not read)
  write_text("f.ply", "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uint int vertex_indices\n"
                      "element vertex 4\n" + xyz + "end_header\n" + std::string("\xFF\xFF\xFF\x7F", 4) + four);
  EXPECT_REFUSED(MS::read_points<3>(path("f.ply")), "entry 0", "'face'", "2147483647 items");
  write_text("g.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "element vertex 4\n" + xyz + "end_header\n4000000000 1 2 3\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("g.ply")), "'face'", "4000000000 items");
  // faces before the vertices, in binary and ASCII, are read past
  write_text("h.ply", "ply\nformat binary_big_endian 1.0\nelement face 2\nproperty list uchar int vertex_indices\n"
                      "element vertex 4\n" + xyz + "end_header\n" + std::string("\x01\0\0\0\x02\x00", 6) + four);
  EXPECT_EQ(MS::read_points<3>(path("h.ply")).size(), 4u);
  write_text("i.ply", "ply\nformat ascii 1.0\nelement face 2\nproperty list uchar int vertex_indices\n"
                      "element vertex 4\n" + xyz + "end_header\n3 0 1 2\n0\n1 0 0\n0 1 0\n0 0 1\n0 0 -2.5\n");
  const auto q = MS::read_points<3>(path("i.ply"));
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[3], MS::Vector<3>(0, 0, -2.5));
  // an element without properties that fits is read past
  write_text("d.ply", "ply\nformat binary_little_endian 1.0\nelement nothing 3\nelement vertex 4\n" + xyz +
                          "end_header\n" + four);
  EXPECT_EQ(MS::read_points<3>(path("d.ply")).size(), 4u);
}

TEST_F(IO_test, AnOffCommentAfterBlanksIsAccepted) {
  write_text("a.off", "OFF\n   # an indented comment\n4 0 0\n\t# another\n1 0 0\n0 1 0 # a trailing one\n0 0 1\n"
                      "0 0 0\n");
  const auto p = MS::read_points<3>(path("a.off"));
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[1], MS::Vector<3>(0, 1, 0));
  EXPECT_EQ(p[3], MS::Vector<3>(0, 0, 0));
}

TEST_F(IO_test, DecimalCommasAreRefusedAndCommaColumnsAccepted) {
  write_text("a.xyz", "# a comment\n0,5 1,25 3,0\n1,5 2,25 0,0\n");
  EXPECT_REFUSED(MS::read_points<3>(path("a.xyz"), 1), "line 2", "'0,5'", "decimal comma", "decimal point");
  write_text("b.csv", "1,2,3\n0.5, 1.5, 2\n4;5;6\n7 8 9\n");
  const auto p = MS::read_points<3>(path("b.csv"), 1);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], MS::Vector<3>(1, 2, 3));
  EXPECT_EQ(p[1], MS::Vector<3>(0.5, 1.5, 2));
}

TEST_F(IO_test, NumbersAreReadAndWrittenTheSameInAnyGlobalLocale) {
  const auto p = awkward_points<3>(1200);
  MS::write_points<3>(path("a.ply"), p, true);
  MS::write_points<3>(path("a.xyz"), p);
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << p.size() << " 0 0\n";
  for (const auto& v : p) off << v[0] << " " << v[1] << " " << v[2] << "\n";
  write_text("a.off", off.str());
  // a locale whose decimal separator is a comma (made here, as the machine may have no such locale)
  struct Comma : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
    char do_thousands_sep() const override { return '.'; }
    std::string do_grouping() const override { return "\3"; }
  };
  const std::locale old = std::locale::global(std::locale(std::locale::classic(), new Comma));
  MS::Point_vector<3> a, b, c;
  try {
    a = MS::read_points<3>(path("a.ply"));
    b = MS::read_points<3>(path("a.xyz"));
    c = MS::read_points<3>(path("a.off"));
    MS::write_points<3>(path("b.ply"), p, true);
  } catch (...) {
    std::locale::global(old);
    throw;
  }
  std::locale::global(old);
  expect_bitwise_equal<3>(p, a);
  expect_bitwise_equal<3>(p, b);
  expect_bitwise_equal<3>(p, c);
  expect_bitwise_equal<3>(p, MS::read_points<3>(path("b.ply")));
}

}  // namespace
