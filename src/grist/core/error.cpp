#include "grist/core/error.hpp"

#include <fmt/format.h>

namespace grist {

namespace {
std::string compose(const SourceLocation& w, const std::string& expected, const std::string& found,
                    const std::string& hint) {
  std::string where = w.file.empty() ? std::string("<input>") : w.file;
  if (w.line > 0) where += fmt::format(":{}", w.line);
  std::string msg = fmt::format("{}: key '{}': expected {}, found {}", where, w.key, expected, found);
  if (!hint.empty()) msg += fmt::format(" ({})", hint);
  return msg;
}
}  // namespace

Error::Error(SourceLocation where, std::string expected, std::string found, std::string hint)
    : std::runtime_error(compose(where, expected, found, hint)),
      where_(std::move(where)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

Error::Error(const std::string& message) : std::runtime_error(message) {}

}  // namespace grist
