#include "grist/calibrate/study_runner.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/process_pool.hpp"  // logTail
#include "grist/sim/simulation.hpp"

namespace grist::calibrate {

namespace fs = std::filesystem;

std::vector<double> targetValues(const StudySpec& spec, const std::string& resultsJson) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v(spec.targets.size(), nan);
  const nlohmann::json j = nlohmann::json::parse(resultsJson, nullptr, false);
  if (!j.is_object() || !j.contains("measurements") || !j["measurements"].is_object()) return v;
  const auto& m = j["measurements"];
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    const StudyTarget& st = spec.targets[t];
    if (!m.contains(st.measurement) || !m[st.measurement].is_object()) continue;
    const auto& o = m[st.measurement];
    if (o.contains(st.field) && o[st.field].is_number()) v[t] = o[st.field].get<double>();
  }
  return v;
}

std::vector<double> otherValues(const StudySpec& spec, const std::string& resultsJson) {
  std::vector<double> v(spec.otherMeasurements.size(), std::numeric_limits<double>::quiet_NaN());
  const nlohmann::json j = nlohmann::json::parse(resultsJson, nullptr, false);
  if (!j.is_object() || !j.contains("measurements") || !j["measurements"].is_object()) return v;
  const auto& m = j["measurements"];
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string& name = spec.otherMeasurements[k];
    if (m.contains(name) && m[name].is_object() && m[name].contains("value") && m[name]["value"].is_number())
      v[k] = m[name]["value"].get<double>();
  }
  return v;
}

std::string failureReason(const std::filesystem::path& log, const std::string& exit) {
  // grist's own last word: its "error:" or "run failed:" line, else the exit.
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("error: ", 0) == 0 || line.rfind("run failed: ", 0) == 0) last = line;
  return last.empty() ? exit : exit + ": " + last;
}

std::vector<double> meanMeasured(const std::vector<const RunRecord*>& records, std::size_t targets) {
  std::vector<double> mean(targets, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t t = 0; t < targets; ++t) {
    double sum = 0;
    int n = 0;
    for (const RunRecord* r : records)
      if (r && t < r->measured.size() && !std::isnan(r->measured[t])) sum += r->measured[t], ++n;
    if (n > 0) mean[t] = sum / n;
  }
  return mean;
}

StudyRunner::StudyRunner(const StudySpec& spec, StudyStore& store, RunExecutor& executor, bool quiet)
    : spec_(spec), store_(store), executor_(executor), quiet_(quiet) {}

std::vector<std::vector<double>> StudyRunner::measure(const std::vector<UnitPoint>& points) {
  struct Pending {
    int point, repeat;
    std::uint64_t seed;
    std::vector<double> values;
  };
  std::vector<Pending> pending;
  std::vector<RunRequest> jobs;
  const int first = nextPoint_;
  nextPoint_ += static_cast<int>(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    const int p = first + static_cast<int>(j);
    const std::vector<double> values = spec_.values(points[j]);
    for (int r = 0; r < spec_.repeats; ++r) {
      if (const RunRecord* old = store_.find(p, r)) {
        if (old->parameters != values)
          throw Error(SourceLocation{(store_.dir() / "runs.csv").string(), 0, "--resume"},
                      fmt::format("point {} with the parameter values this study gives it", p),
                      "other values: the folder holds another study's runs");
        ++reused_;
        continue;
      }
      const fs::path folder = store_.runFolder(p, r);
      fs::remove_all(folder);  // an unfinished run of a killed study starts afresh (runs are deterministic)
      ensureDirectory(folder);
      std::string yaml = spec_.scenarioText(values);
      writeFileAtomic(folder / "scenario.yaml", yaml);
      const std::uint64_t seed = spec_.runSeed(p, r);
      jobs.push_back({folder, std::move(yaml), seed});
      pending.push_back({p, r, seed, values});
    }
  }
  const int total = static_cast<int>(jobs.size());
  int finished = 0;
  const bool interrupted = executor_.execute(jobs, [&](std::size_t k, const RunOutcome& e) {
    if (!e.ok && e.afterStop) return true;  // stopped by Ctrl-C: not finished, run again on --resume
    const Pending& q = pending[k];
    const fs::path folder = store_.runFolder(q.point, q.repeat);
    RunRecord rec{q.point, q.repeat, q.seed, q.values, {}, e.ok ? "ok" : "failed"};
    rec.wallSeconds = e.seconds;
    if (e.ok) {
      std::ifstream in(folder / "results.json", std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      rec.measured = targetValues(spec_, ss.str());
      rec.others = otherValues(spec_, ss.str());
    } else {
      rec.measured.assign(spec_.targets.size(), std::numeric_limits<double>::quiet_NaN());
      rec.others.assign(spec_.otherMeasurements.size(), std::numeric_limits<double>::quiet_NaN());
      rec.reason = failureReason(folder / "console.log", e.description);
      std::fprintf(stderr, "calibrate: run %s failed with %s; the end of its console.log:\n%s\n",
                   folder.filename().c_str(), e.description.c_str(), logTail(folder / "console.log").c_str());
    }
    store_.add(rec);
    ++finished;
    if (!quiet_) {
      std::string m;
      for (std::size_t t = 0; t < rec.measured.size(); ++t)
        m += fmt::format(" {} = {}", spec_.targets[t].label(), std::isnan(rec.measured[t]) ? std::string("none") : fmt::format("{:.6g}", rec.measured[t]));
      std::fprintf(stderr, "calibrate: %s %s, %d of %d, %.1f s:%s\n", folder.filename().c_str(),
                   e.ok ? "finished" : "FAILED", finished, total, e.seconds, m.c_str());
    }
    return true;
  });
  started_ += finished;
  if (interrupted)
    throw Interrupted(fmt::format("interrupted: {} of {} runs of this batch finished and are stored in {}; continue "
                                  "with: grist calibrate {} --out {} --resume",
                                  finished, total, (store_.dir() / "runs.csv").string(), spec_.file,
                                  store_.dir().string()));
  std::vector<std::vector<double>> out;
  for (std::size_t j = 0; j < points.size(); ++j) {
    std::vector<const RunRecord*> recs;
    for (int r = 0; r < spec_.repeats; ++r) recs.push_back(store_.find(first + static_cast<int>(j), r));
    out.push_back(meanMeasured(recs, spec_.targets.size()));
  }
  return out;
}

}  // namespace grist::calibrate
