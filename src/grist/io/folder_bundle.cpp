#include "grist/io/folder_bundle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/binary_stream.hpp"

namespace grist {

namespace fs = std::filesystem;

std::string packFolder(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && !e.is_symlink()) files.push_back(fs::relative(e.path(), dir));
  std::sort(files.begin(), files.end());  // the same bundle whatever order the directory lists
  BinaryWriter w;
  w.pod<std::uint64_t>(files.size());
  for (const fs::path& f : files) {
    std::ifstream in(dir / f, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read {}", (dir / f).string()));
    std::stringstream ss;
    ss << in.rdbuf();
    w.str(f.generic_string());
    w.str(ss.str());
  }
  return w.bytes();
}

void unpackFolder(const std::string& bundle, const fs::path& dir, const std::string& what) {
  BinaryReader r(bundle.data(), bundle.size(), what);
  const auto n = r.pod<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    const fs::path rel = fs::path(r.str()).lexically_normal();
    const std::string content = r.str();
    if (rel.empty() || rel.is_absolute() || *rel.begin() == "..")
      throw Error(SourceLocation{what, 0, "(file bundle)"}, "paths inside the run folder",
                  fmt::format("\"{}\"", rel.string()));
    ensureDirectory((dir / rel).parent_path());
    writeFileAtomic(dir / rel, content);
  }
  if (!r.atEnd()) r.fail("bytes after the last file");
}

}  // namespace grist
