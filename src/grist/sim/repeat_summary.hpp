// The summary of a repeat (`grist run FILE --repeat K`): every measurement of
// the K runs' results.json as mean, sample standard deviation, min, max and
// each run's value, the contract of docs/output.md ("Repeats").
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grist {

/// Statistics of one field over the runs, in run order. `values` holds one
/// entry per run, a double or null (the run had no value); nulls are skipped:
/// `count` is the number of values used, mean/std/min/max are null when it
/// is 0. std is the sample standard deviation (n - 1 in the denominator),
/// 0 for a single value.
nlohmann::json fieldStatistics(const std::vector<nlohmann::json>& values);

/// The summary.json object. `results[k]` is run k's results.json, `seeds[k]`
/// its seed and `runs[k]` its folder name (all three the same length, >= 1).
/// Each measurement that any run has gets its `type` and `unit` (and
/// `reference`, when given) from the first run that has it, and statistics
/// (fieldStatistics) for every top-level field that is a number in some run,
/// `value` always; a run without the measurement, or with the field null or
/// missing, counts as null for it. Pure: the same input gives the same text.
nlohmann::json summariseRepeats(const std::vector<nlohmann::json>& results, const std::vector<std::uint64_t>& seeds,
                                const std::vector<std::string>& runs);

}  // namespace grist
