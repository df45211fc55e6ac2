// Reading a small lab CSV table (compression tests, force records,
// drop-weight results): a header line of column names, then rows of cells;
// blank lines and lines starting with '#' are skipped. Every cell keeps its
// file line so that a bad value is reported by file, line and column.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace grist {

struct CsvRow {
  int line = 0;  ///< 1-based line in the file
  std::vector<std::string> cells;
};

struct CsvDocument {
  std::string file;
  int headerLine = 0;
  std::vector<std::string> columns;  ///< trimmed, lower case
  std::vector<CsvRow> rows;

  /// The index of a column, or nullopt.
  std::optional<std::size_t> find(const std::string& name) const;
  /// The index of a column; throws grist::Error naming the header line when absent.
  std::size_t require(const std::string& name, const std::string& what) const;
  /// Cell `column` of `row` as a finite number; throws grist::Error naming
  /// file, line and column when it is empty or not a number.
  double number(const CsvRow& row, std::size_t column, const std::string& expected) const;
  /// The cell text (trimmed); "" when the row is short.
  std::string text(const CsvRow& row, std::size_t column) const;
};

/// Reads `path`; throws grist::Error when it cannot be opened, has no
/// header, or a row has more cells than the header.
CsvDocument readCsv(const std::string& path);

}  // namespace grist
