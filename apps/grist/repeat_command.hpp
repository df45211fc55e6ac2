// `grist run FILE --repeat K [--jobs P] [--seed S]`: K runs of one scenario
// with derived seeds, each into DIR/repeat_<kk>, then DIR/summary.json
// (docs/output.md, "Repeats").
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace grist {

struct RepeatRequest {
  std::string file;                        ///< scenario YAML
  std::string out;                         ///< --out, "" for output.directory
  std::string repeat;                      ///< --repeat text
  std::optional<std::string> jobs;         ///< --jobs text
  std::optional<std::string> seed;         ///< --seed text: the seed the runs' seeds derive from
  std::optional<std::string> threads;      ///< --threads text: threads of each run
  bool quiet = false;
  bool continues = false;                  ///< --resume or --restart given (refused)
  std::string argv0;                       ///< argv[0] of this process, for the runs' command lines
};

/// Runs the repeat; returns the exit code (0). Throws grist::Error for bad
/// input (before any run starts), grist::RunError when a run fails and
/// grist::Interrupted on SIGINT/SIGTERM (forwarded to the runs).
int runRepeats(const RepeatRequest& request);

/// A whole-number option in [lo, hi] (digits only, so "2.5", "-1", " 2" are
/// refused as typed), else grist::Error naming the option and `expected`.
long long parseWhole(const std::string& text, const char* key, long long lo, long long hi,
                     const std::string& expected);

/// A --seed value: a whole number from 0 to 2^64 - 1, else grist::Error.
std::uint64_t parseSeed(const std::string& text);

}  // namespace grist
