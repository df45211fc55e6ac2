// Editing a scenario text in tests: replace one exact snippet, find the line
// of another. Both insist the snippet occurs exactly once, so a test cannot
// silently edit or point at the wrong place.
#pragma once
#include <gtest/gtest.h>

#include <cstddef>
#include <exception>
#include <string>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/scenario/scenario.hpp"

namespace grist::test {

inline std::size_t occurrences(const std::string& text, const std::string& s) {
  std::size_t n = 0;
  for (std::size_t p = text.find(s); p != std::string::npos; p = text.find(s, p + 1)) ++n;
  return n;
}

/// `base` with the single occurrence of `from` replaced by `to`.
inline std::string replaceOnce(const std::string& base, const std::string& from, const std::string& to) {
  EXPECT_EQ(occurrences(base, from), 1u) << "test bug: '" << from << "' must occur exactly once";
  std::string t = base;
  const std::size_t p = t.find(from);
  if (p != std::string::npos) t.replace(p, from.size(), to);
  return t;
}

/// 1-based line of the single occurrence of `needle` in `text`.
inline int lineOf(const std::string& text, const std::string& needle) {
  EXPECT_EQ(occurrences(text, needle), 1u) << "test bug: '" << needle << "' must occur exactly once";
  const std::size_t p = text.find(needle);
  if (p == std::string::npos) return -1;
  int line = 1;
  for (std::size_t k = 0; k < p; ++k) line += text[k] == '\n';
  return line;
}

/// parseScenario(text, file) must throw a grist::Error located at `line`,
/// naming `key`, with what was expected and found, whose message contains
/// every fragment.
inline void expectParseError(const std::string& text, const std::string& file, int line, const std::string& key,
                             const std::vector<std::string>& fragments, const std::string& what0 = "") {
  try {
    parseScenario(text, file);
    ADD_FAILURE() << "no error" << what0 << "; expected one at line " << line << " for key '" << key << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().file, file) << what;
    EXPECT_EQ(e.where().line, line) << what;
    EXPECT_EQ(e.where().key, key) << what;
    EXPECT_EQ(what.rfind(file + ":" + std::to_string(line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("key '" + key + "'"), std::string::npos) << what;
    EXPECT_FALSE(e.expected().empty()) << what;
    EXPECT_FALSE(e.found().empty()) << what;
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a grist::Error: " << e.what();
  }
}

}  // namespace grist::test
