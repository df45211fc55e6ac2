#include "grist/sim/repeat_summary.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "grist/core/error.hpp"

namespace grist {

nlohmann::json fieldStatistics(const std::vector<nlohmann::json>& values) {
  std::vector<double> x;
  for (const auto& v : values)
    if (v.is_number()) x.push_back(v.get<double>());
  nlohmann::json out;
  const std::size_t n = x.size();
  if (n == 0) {
    out["mean"] = out["std"] = out["min"] = out["max"] = nullptr;
  } else {
    // Sums in run order, so the result depends only on the runs' values and
    // their order, never on which process finished first.
    double sum = 0;
    for (double v : x) sum += v;
    const double mean = sum / static_cast<double>(n);
    double squares = 0;  // two passes: no cancellation of sum(x^2) - n mean^2
    for (double v : x) squares += (v - mean) * (v - mean);
    out["mean"] = mean;
    out["std"] = n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : 0.0;
    out["min"] = *std::min_element(x.begin(), x.end());
    out["max"] = *std::max_element(x.begin(), x.end());
  }
  out["values"] = values;
  out["count"] = n;
  return out;
}

nlohmann::json summariseRepeats(const std::vector<nlohmann::json>& results, const std::vector<std::uint64_t>& seeds,
                                const std::vector<std::string>& runs) {
  if (results.empty() || results.size() != seeds.size() || results.size() != runs.size())
    throw Error("summariseRepeats: one results object, seed and folder per run, at least one run");
  const nlohmann::json& first = results.front();
  nlohmann::json s;
  s["scenario"] = first.value("scenario", nlohmann::json());
  s["name"] = first.value("name", nlohmann::json());
  s["repeats"] = results.size();
  s["seeds"] = seeds;
  s["runs"] = runs;
  // Measurement names, and per name the numeric top-level fields, over all runs
  // (std::set: sorted, so the order does not depend on the runs' order).
  std::set<std::string> names;
  for (const auto& r : results)
    if (r.contains("measurements") && r["measurements"].is_object())
      for (const auto& [name, m] : r["measurements"].items()) names.insert(name);
  nlohmann::json measurements = nlohmann::json::object();
  for (const std::string& name : names) {
    std::vector<const nlohmann::json*> entry(results.size(), nullptr);
    for (std::size_t k = 0; k < results.size(); ++k) {
      const nlohmann::json& r = results[k];
      if (r.contains("measurements") && r["measurements"].is_object() && r["measurements"].contains(name) &&
          r["measurements"][name].is_object())
        entry[k] = &r["measurements"][name];
    }
    nlohmann::json out;
    std::set<std::string> fields{"value"};
    for (const nlohmann::json* m : entry) {
      if (!m) continue;
      for (const char* key : {"type", "unit", "reference"})
        if (!out.contains(key) && m->contains(key)) out[key] = (*m)[key];
      for (const auto& [key, v] : m->items())
        if (v.is_number()) fields.insert(key);
    }
    for (const std::string& field : fields) {
      std::vector<nlohmann::json> values;
      for (const nlohmann::json* m : entry) {
        const bool has = m && m->contains(field) && (*m)[field].is_number();
        values.push_back(has ? (*m)[field] : nlohmann::json());
      }
      out[field] = fieldStatistics(values);
    }
    measurements[name] = out;
  }
  s["measurements"] = measurements;
  return s;
}

}  // namespace grist
