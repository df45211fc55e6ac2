// packFolder/unpackFolder (grist/io/folder_bundle.hpp), how an MPI worker
// sends a run's folder to rank 0: the files come back byte for byte, in a
// layout that does not depend on the directory's listing order, and a
// bundle that is cut short or names a path outside the folder is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "grist/core/error.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/io/folder_bundle.hpp"

using namespace grist;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grist_bundle_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void put(const fs::path& f, const std::string& s) {
  fs::create_directories(f.parent_path());
  std::ofstream(f, std::ios::binary) << s;
}

std::string get(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(FolderBundle, FilesComeBackByteForByte) {
  const fs::path a = freshDir("a"), b = freshDir("b");
  const std::string binary("x\0y\n\xff", 5);
  put(a / "results.json", "{\"measurements\": {}}\n");
  put(a / "vtk" / "step_0001.vtu", binary);
  put(a / "empty.csv", "");
  const std::string bundle = packFolder(a);
  unpackFolder(bundle, b, "test");
  EXPECT_EQ(get(b / "results.json"), "{\"measurements\": {}}\n");
  EXPECT_EQ(get(b / "vtk" / "step_0001.vtu"), binary);
  EXPECT_TRUE(fs::is_regular_file(b / "empty.csv"));
  EXPECT_EQ(fs::file_size(b / "empty.csv"), 0u);
  // The layout by hand: count 3, then (path, content) in sorted path order.
  BinaryWriter w;
  w.pod<std::uint64_t>(3);
  w.str("empty.csv"), w.str("");
  w.str("results.json"), w.str("{\"measurements\": {}}\n");
  w.str("vtk/step_0001.vtu"), w.str(binary);
  EXPECT_EQ(bundle, w.bytes());
  fs::remove_all(a), fs::remove_all(b);
}

TEST(FolderBundle, RefusesPathsOutsideTheFolder) {
  const fs::path b = freshDir("c");
  for (const std::string bad : {"../escape.txt", "/tmp/abs.txt", "sub/../../escape.txt"}) {
    BinaryWriter w;
    w.pod<std::uint64_t>(1);
    w.str(bad), w.str("x");
    EXPECT_THROW(unpackFolder(w.bytes(), b, "test"), Error) << bad;
  }
  EXPECT_FALSE(fs::exists(b.parent_path() / "escape.txt"));
  EXPECT_TRUE(fs::is_empty(b));
  fs::remove_all(b);
}

TEST(FolderBundle, RefusesATruncatedBundle) {
  const fs::path a = freshDir("d"), b = freshDir("e");
  put(a / "results.json", "0123456789");
  const std::string bundle = packFolder(a);
  EXPECT_THROW(unpackFolder(bundle.substr(0, bundle.size() - 1), b, "test"), Error);
  EXPECT_THROW(unpackFolder(bundle + "z", b, "test"), Error);
  fs::remove_all(a), fs::remove_all(b);
}
