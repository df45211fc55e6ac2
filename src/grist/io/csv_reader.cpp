#include "grist/io/csv_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "grist/core/error.hpp"

namespace grist {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

std::optional<std::size_t> CsvDocument::find(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

std::size_t CsvDocument::require(const std::string& name, const std::string& what) const {
  if (const auto k = find(name)) return *k;
  std::string found;
  for (const auto& c : columns) found += (found.empty() ? "" : ",") + c;
  throw Error(SourceLocation{file, headerLine, "column '" + name + "'"}, "a column '" + name + "' (" + what + ")",
              "header '" + found + "'");
}

std::string CsvDocument::text(const CsvRow& row, std::size_t column) const {
  return column < row.cells.size() ? row.cells[column] : std::string();
}

double CsvDocument::number(const CsvRow& row, std::size_t column, const std::string& expected) const {
  const std::string s = text(row, column);
  const SourceLocation where{file, row.line, fmt::format("column {} ({})", column + 1, columns[column])};
  if (s.empty()) throw Error(where, expected, "an empty cell");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) throw Error(where, expected, "'" + s + "'");
  return v;
}

CsvDocument readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(SourceLocation{path, 0, ""}, "a readable CSV file", "no such file or no permission to read it");
  CsvDocument doc;
  doc.file = path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (doc.columns.empty()) {
      doc.headerLine = n;
      for (auto c : split(t)) {
        std::transform(c.begin(), c.end(), c.begin(), [](unsigned char ch) { return std::tolower(ch); });
        doc.columns.push_back(c);
      }
      continue;
    }
    CsvRow row{n, split(t)};
    if (row.cells.size() > doc.columns.size())
      throw Error(SourceLocation{path, n, ""}, fmt::format("at most {} cells, as the header has", doc.columns.size()),
                  fmt::format("{} cells", row.cells.size()));
    doc.rows.push_back(std::move(row));
  }
  if (doc.columns.empty()) throw Error(SourceLocation{path, 0, ""}, "a header line of column names", "an empty file");
  return doc;
}

}  // namespace grist
