// The one error type for bad input and failed runs. It carries where the
// problem is (file, YAML line, key), what was expected and what was found, so
// the CLI can print a message a user can act on and exit with code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace grist {

struct SourceLocation {
  std::string file;  ///< scenario file ("" when not from a file)
  int line = 0;      ///< 1-based YAML line, 0 when unknown
  std::string key;   ///< dotted key path, e.g. "materials.glass.density"
};

class Error : public std::runtime_error {
 public:
  Error(SourceLocation where, std::string expected, std::string found, std::string hint = {});
  /// An error without a source location (I/O failures, blow-ups).
  explicit Error(const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  SourceLocation where_;
  std::string expected_, found_;
};

/// Failure of a running simulation (blow-up), distinct from bad input.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grist
