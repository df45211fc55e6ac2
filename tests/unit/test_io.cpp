// Output writers: byte-exact checks, because a results file that is subtly
// wrong (off-by-one header, lost precision) is worse than one that fails.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/csv_table.hpp"
#include "grist/io/pvd_writer.hpp"
#include "grist/io/vtk_writer.hpp"

namespace fs = std::filesystem;
using namespace grist;

namespace {

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

std::string base64Decode(const std::string& s) {
  const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    if (c == '=') break;
    const auto pos = abc.find(c);
    if (pos == std::string::npos) ADD_FAILURE() << "bad base64 char " << int(c);
    acc = acc << 6 | static_cast<std::uint32_t>(pos);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>(acc >> bits & 0xff);
    }
  }
  return out;
}

// Decoded payload (without the UInt64 byte-count header) of the DataArray
// named `name`; checks the header matches the payload length.
std::string arrayPayload(const std::string& xml, const std::string& name) {
  const auto tag = xml.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) {
    ADD_FAILURE() << "no DataArray " << name;
    return {};
  }
  EXPECT_NE(xml.find("format=\"binary\"", tag), std::string::npos);
  const auto begin = xml.find('>', tag) + 1;
  const auto end = xml.find("</DataArray>", begin);
  std::string text = xml.substr(begin, end - begin);
  std::erase_if(text, [](char c) { return c == ' ' || c == '\n'; });
  const std::string raw = base64Decode(text);
  EXPECT_GE(raw.size(), 8u);
  std::uint64_t n = 0;
  std::memcpy(&n, raw.data(), 8);  // test host is little-endian like the file
  EXPECT_EQ(n, raw.size() - 8) << name;
  return raw.substr(8);
}

template <class T>
std::vector<T> decodeArray(const std::string& xml, const std::string& name) {
  const std::string p = arrayPayload(xml, name);
  std::vector<T> v(p.size() / sizeof(T));
  std::memcpy(v.data(), p.data(), v.size() * sizeof(T));
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("grist_test_io_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir);
  }
  fs::path dir;
};

}  // namespace

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  const std::string all = [] {
    std::string s;
    for (int i = 0; i < 256; ++i) s += static_cast<char>(i);
    return s;
  }();
  EXPECT_EQ(base64Decode(base64Encode(all)), all);
}

TEST(Vtk, PointsStructureAndExactData) {
  const std::vector<Vec3> pts = {{0.1, -2.5, 1e-300}, {1.0 / 3.0, 4, 5}, {-0.0, 7e10, 8}};
  const std::vector<VtkArray> data = {{"radius", 1, {0.5, 0.25, 0.125}, {}},
                                      {"id", 1, {}, {7, -1, 1LL << 40}}};
  const std::string xml = vtkPoints(pts, data);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
  EXPECT_NE(xml.find("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                     "header_type=\"UInt64\">"),
            std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfVerts=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPolys=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("type=\"Float64\" Name=\"radius\""), std::string::npos);
  EXPECT_NE(xml.find("type=\"Int64\" Name=\"id\""), std::string::npos);
  EXPECT_NE(xml.find("Name=\"Points\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_EQ(xml.find("Scalars="), std::string::npos);
  EXPECT_LT(xml.find("<PointData>"), xml.find("<Points>"));
  EXPECT_LT(xml.find("<Points>"), xml.find("<Verts>"));

  const auto xyz = decodeArray<double>(xml, "Points");
  ASSERT_EQ(xyz.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(bits(xyz[i * 3 + c]), bits(pts[i][c])) << i << "," << c;  // bit-exact, incl. -0.0
  EXPECT_EQ(decodeArray<double>(xml, "radius"), (std::vector<double>{0.5, 0.25, 0.125}));
  EXPECT_EQ(decodeArray<std::int64_t>(xml, "id"), (std::vector<std::int64_t>{7, -1, 1LL << 40}));
  EXPECT_EQ(decodeArray<std::int64_t>(xml, "connectivity"), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(decodeArray<std::int64_t>(xml, "offsets"), (std::vector<std::int64_t>{1, 2, 3}));
}

TEST(Vtk, ZeroPointsIsValid) {
  const std::string xml = vtkPoints({}, {{"radius", 1, {}, {}}});
  EXPECT_NE(xml.find("NumberOfPoints=\"0\""), std::string::npos);
  EXPECT_TRUE(decodeArray<double>(xml, "Points").empty());
  EXPECT_TRUE(decodeArray<double>(xml, "radius").empty());
  EXPECT_TRUE(decodeArray<std::int64_t>(xml, "offsets").empty());
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
}

TEST(Vtk, BadArraysThrow) {
  const std::vector<Vec3> pts(2);
  EXPECT_THROW(vtkPoints(pts, {{"r", 1, {1.0}, {}}}), Error);          // too short
  EXPECT_THROW(vtkPoints(pts, {{"r", 1, {1, 2}, {1, 2}}}), Error);     // both set
  EXPECT_THROW(vtkPoints(pts, {{"", 1, {1, 2}, {}}}), Error);          // no name
  EXPECT_THROW(vtkPoints(pts, {{"r", 0, {}, {}}}), Error);             // components
  EXPECT_NO_THROW(vtkPoints(pts, {{"v", 3, {1, 2, 3, 4, 5, 6}, {}}}));
  EXPECT_THROW(vtkTriangles(pts, {{0, 1, 2}}, {}), Error);             // index out of range
}

TEST(Vtk, TrianglesStructureAndExactData) {
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.1}, {1, 1, 1.0 / 7.0}};
  const std::vector<std::array<std::int64_t, 3>> tris = {{0, 1, 2}, {1, 3, 2}};
  const std::string xml =
      vtkTriangles(v, tris, {{"force", 3, {1, 2, 3, 4, 5, 6}, {}}, {"wall", 1, {}, {9, 9}}});
  EXPECT_NE(xml.find("NumberOfPoints=\"4\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfVerts=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPolys=\"2\""), std::string::npos);
  EXPECT_NE(xml.find("Name=\"force\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_LT(xml.find("<CellData>"), xml.find("<Polys>"));
  const auto xyz = decodeArray<double>(xml, "Points");
  ASSERT_EQ(xyz.size(), 12u);
  for (std::size_t i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(xyz[i * 3 + c]), bits(v[i][c]));
  EXPECT_EQ(decodeArray<std::int64_t>(xml, "connectivity"), (std::vector<std::int64_t>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(decodeArray<std::int64_t>(xml, "offsets"), (std::vector<std::int64_t>{3, 6}));
  EXPECT_EQ(decodeArray<double>(xml, "force"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(decodeArray<std::int64_t>(xml, "wall"), (std::vector<std::int64_t>{9, 9}));
}

TEST_F(TempDir, AtomicWriteCreatesAndReplaces) {
  const fs::path p = dir / "out.txt";
  writeFileAtomic(p, "first");
  EXPECT_EQ(slurp(p), "first");
  writeFileAtomic(p, std::string("sec\0ond", 7));
  EXPECT_EQ(slurp(p), std::string("sec\0ond", 7));
  writeFileAtomic(p, "");
  EXPECT_EQ(slurp(p), "");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"out.txt"});  // no temp left behind
}

TEST_F(TempDir, AtomicWriteFailures) {
  EXPECT_THROW(writeFileAtomic(dir / "missing" / "out.txt", "x"), Error);
  try {
    writeFileAtomic(dir / "missing" / "out.txt", "x");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/out.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOENT)), std::string::npos) << e.what();
  }

  const fs::path p = dir / "keep.txt";
  writeFileAtomic(p, "old");
  // Works even as root: a directory squatting on the temp name makes the
  // write fail; the old file must survive and the squatter must not be removed.
  const fs::path squat = dir / (".keep.txt.tmp." + std::to_string(::getpid()));
  fs::create_directory(squat);
  EXPECT_THROW(writeFileAtomic(p, "new"), Error);
  EXPECT_EQ(slurp(p), "old");
  EXPECT_TRUE(fs::is_directory(squat));
  fs::remove(squat);

  if (::geteuid() == 0) {
    GTEST_LOG_(INFO) << "running as root: read-only directory sub-check skipped";
    return;
  }
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  EXPECT_THROW(writeFileAtomic(p, "new"), Error);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add);
  EXPECT_EQ(slurp(p), "old");
}

TEST_F(TempDir, EnsureDirectory) {
  ensureDirectory(dir / "a" / "b");
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
  ensureDirectory(dir / "a" / "b");  // existing directory is fine
  writeFileAtomic(dir / "f", "x");
  EXPECT_THROW(ensureDirectory(dir / "f"), Error);
  EXPECT_THROW(ensureDirectory(dir / "f" / "sub"), Error);
}

TEST(Csv, RoundTripExact) {
  CsvTable t({"time", "energy", "tiny"});
  const std::vector<std::vector<double>> rows = {{0.1, 1e-300, 1 / 3.0}, {-0.0, 1e300, 2.0 / 3.0}, {1, 2, 3}};
  for (const auto& r : rows) t.addRow(r);
  EXPECT_EQ(t.rows(), 3u);
  const std::string s = t.str();
  EXPECT_EQ(s.rfind("time,energy,tiny\n", 0), 0u);
  EXPECT_EQ(s.back(), '\n');
  EXPECT_EQ(s.find('\r'), std::string::npos);
  std::istringstream in(s);
  std::string line;
  std::getline(in, line);
  for (const auto& r : rows) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream ls(line);
    std::string cell;
    for (const double want : r) {
      ASSERT_TRUE(std::getline(ls, cell, ','));
      const double got = std::strtod(cell.c_str(), nullptr);
      EXPECT_EQ(bits(got), bits(want)) << cell;
    }
  }
  EXPECT_NE(s.find("0.1,1e-300,"), std::string::npos);  // shortest form, not %.17g noise
}

TEST(Csv, MismatchAndQuoting) {
  CsvTable t({"a", "b"});
  EXPECT_THROW(t.addRow({1.0}), Error);
  EXPECT_THROW(t.addRow({1.0, 2.0, 3.0}), Error);
  EXPECT_EQ(t.rows(), 0u);
  EXPECT_EQ(t.str(), "a,b\n");
  EXPECT_EQ(CsvTable({"x,y", "q\""}).str(), "\"x,y\",\"q\"\"\"\n");
  EXPECT_THROW(CsvTable({}), Error);
}

TEST(Pvd, ContainsTimesAndFiles) {
  PvdSeries s;
  s.add(0.0, "frames/p_000000.vtp");
  s.add(0.1, "frames/p_000001.vtp");
  s.add(1.0 / 3.0, "frames/a&b.vtp");
  EXPECT_EQ(s.size(), 3u);
  const std::string x = s.str();
  EXPECT_NE(x.find("<VTKFile type=\"Collection\" version=\"0.1\""), std::string::npos);
  EXPECT_NE(x.find("<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"frames/p_000000.vtp\"/>"),
            std::string::npos);
  EXPECT_NE(x.find("timestep=\"0.1\""), std::string::npos);
  EXPECT_NE(x.find("timestep=\"0.3333333333333333\""), std::string::npos);
  EXPECT_NE(x.find("file=\"frames/a&amp;b.vtp\""), std::string::npos);
  EXPECT_NE(x.find("</Collection>\n</VTKFile>"), std::string::npos);
  EXPECT_THROW(s.add(std::nan(""), "x.vtp"), Error);
}
