#include "grist/calibrate/study_store.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"

namespace grist::calibrate {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string number(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

std::string csvField(const std::string& s) {
  return s.find_first_of(",\"") == std::string::npos ? s : fmt::format("\"{}\"", s);
}

nlohmann::json studyJson(const StudySpec& s) {
  nlohmann::json j;
  j["base"] = s.baseFile;
  for (const auto& p : s.parameters)
    j["parameters"].push_back(
        {{"path", p.path}, {"min", p.min}, {"max", p.max}, {"scale", p.log ? "log" : "linear"}, {"levels", p.levels}});
  for (const auto& t : s.targets) j["targets"].push_back({{"measurement", t.measurement}, {"field", t.field}});
  j["repeats"] = s.repeats;
  if (s.commonSeeds) j["seeds"] = "common";  // absent for per_point: older study folders keep their digest
  j["method"] = {{"type", s.method.type},       {"levels", s.method.levels},
                 {"points", s.method.points},   {"seed", s.method.seed},
                 {"alpha", s.method.alpha},     {"center_points", s.method.centrePoints}};
  // What shapes an adaptive method's path; its budget (max_runs,
  // max_points, tolerances) may grow on --resume to continue it.
  if (s.method.type == "optimise") {
    j["method"]["algorithm"] = s.method.algorithm;
    j["method"]["start"] = s.method.start;
  } else if (s.method.type == "bayesian") {
    j["method"]["initial_points"] = s.method.initialPoints;
    j["method"]["batch"] = s.method.batch;
    j["method"]["posterior_samples"] = s.method.posteriorSamples;
  }
  return j;
}

}  // namespace

std::string studyDigest(const StudySpec& s) {
  nlohmann::json j = studyJson(s);
  j["base_text"] = s.baseText;
  const std::string text = j.dump();
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return fmt::format("{:016x}", h);
}

StudyStore::StudyStore(const fs::path& dir, const StudySpec& spec, bool resume) : dir_(dir), spec_(spec) {
  const SourceLocation where{"command line", 0, resume ? "--resume" : "--out"};
  const fs::path studyFile = dir / "study.json";
  if (!resume && fs::exists(studyFile))
    throw Error(where, "a folder without a study, or --resume to continue the one in it",
                fmt::format("{} holds a study ({})", dir.string(), studyFile.string()));
  if (resume && !fs::exists(studyFile))
    throw Error(where, "a study folder with study.json", fmt::format("none in {}", dir.string()));
  ensureDirectory(dir);
  lock_ = std::make_unique<FolderLock>(dir);  // one study per folder
  const std::string digest = studyDigest(spec);
  if (resume) {
    const nlohmann::json old = nlohmann::json::parse(readText(studyFile), nullptr, false);
    const std::string found = old.is_object() && old.contains("digest") && old["digest"].is_string()
                                  ? old["digest"].get<std::string>()
                                  : std::string("none");
    if (found != digest)
      throw Error(where,
                  fmt::format("the study of {} (digest {}): the same base scenario, parameters, measurements, "
                              "repeats and method",
                              dir.string(), found),
                  fmt::format("{} with digest {}", spec.file, digest));
    if (fs::exists(dir / "runs.csv"))
      for (const RunRecord& r : parseCsv(spec, readText(dir / "runs.csv"), (dir / "runs.csv").string()))
        records_[{r.point, r.repeat}] = r;
  }
  nlohmann::json j = studyJson(spec);
  j["study"] = spec.file;
  j["digest"] = digest;
  j["objective"] = spec.objective == ObjectiveKind::Multiplicative ? "multiplicative" : "weighted_squares";
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    j["targets"][t]["value"] = spec.targets[t].value;
    j["targets"][t]["uncertainty"] = spec.targets[t].uncertainty;
    j["targets"][t]["weight"] = spec.targets[t].weight;
  }
  j["base_seed"] = spec.baseSeed;
  writeFileAtomic(studyFile, j.dump(2) + "\n");
}

fs::path StudyStore::runFolder(int point, int repeat) const {
  return dir_ / "runs" / fmt::format("p{:04d}_r{:02d}", point, repeat);
}

const RunRecord* StudyStore::find(int point, int repeat) const {
  const auto it = records_.find({point, repeat});
  return it == records_.end() ? nullptr : &it->second;
}

void StudyStore::add(const RunRecord& r) {
  records_[{r.point, r.repeat}] = r;
  writeFileAtomic(dir_ / "runs.csv", csvText(spec_, records()));
}

std::vector<RunRecord> StudyStore::records() const {
  std::vector<RunRecord> v;
  for (const auto& [key, r] : records_) v.push_back(r);
  return v;
}

std::string StudyStore::csvText(const StudySpec& s, const std::vector<RunRecord>& records) {
  std::string out = "point,repeat,seed";
  for (const auto& p : s.parameters) out += fmt::format(",{}", csvField(p.path));
  for (const auto& t : s.targets) out += fmt::format(",{}", csvField(t.label()));
  for (const auto& m : s.otherMeasurements) out += fmt::format(",{}", csvField(m));
  out += ",wall_seconds,status,reason\n";
  for (const RunRecord& r : records) {
    out += fmt::format("{},{},{}", r.point, r.repeat, r.seed);
    for (double v : r.parameters) out += fmt::format(",{}", number(v));
    for (double v : r.measured) out += fmt::format(",{}", number(v));
    for (std::size_t k = 0; k < s.otherMeasurements.size(); ++k)
      out += fmt::format(",{}", number(k < r.others.size() ? r.others[k] : std::numeric_limits<double>::quiet_NaN()));
    // The reason is one line of text: quotes become apostrophes, so the
    // field needs no escaping beyond its own quotes.
    std::string why = r.reason;
    for (char& c : why)
      if (c == '"') c = '\'';
      else if (c == '\n' || c == '\r') c = ' ';
    out += fmt::format(",{:.3f},{},{}\n", r.wallSeconds, r.status, csvField(why));
  }
  return out;
}

std::vector<RunRecord> StudyStore::parseCsv(const StudySpec& s, const std::string& text, const std::string& file) {
  std::vector<RunRecord> out;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  const std::size_t np = s.parameters.size(), nt = s.targets.size();
  const std::string header = csvText(s, {});
  while (std::getline(in, line)) {
    ++lineNo;
    const auto bad = [&](const std::string& found) {
      throw Error(SourceLocation{file, lineNo, "runs.csv"},
                  "a row point,repeat,seed, the parameters, the targets, the other measurements, wall_seconds, status, reason of this study", found);
    };
    if (lineNo == 1) {
      if (fmt::format("{}\n", line) != header) bad(fmt::format("the header '{}'", line));
      continue;
    }
    // Fields split at commas outside double quotes (only the reason is quoted).
    std::vector<std::string> f(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) f.emplace_back();
      else f.back() += c;
    }
    const std::size_t no = s.otherMeasurements.size();
    if (quoted || f.size() != 6 + np + nt + no) bad(fmt::format("{} fields", f.size()));
    const auto num = [&](const std::string& t) {
      if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size()) bad(fmt::format("'{}'", t));
      return v;
    };
    RunRecord r;
    r.point = static_cast<int>(num(f[0]));
    r.repeat = static_cast<int>(num(f[1]));
    r.seed = std::strtoull(f[2].c_str(), nullptr, 10);
    for (std::size_t k = 0; k < np; ++k) r.parameters.push_back(num(f[3 + k]));
    for (std::size_t k = 0; k < nt; ++k) r.measured.push_back(num(f[3 + np + k]));
    for (std::size_t k = 0; k < no; ++k) r.others.push_back(num(f[3 + np + nt + k]));
    r.wallSeconds = num(f[3 + np + nt + no]);
    r.status = f[4 + np + nt + no];
    r.reason = f[5 + np + nt + no];
    if (r.status != "ok" && r.status != "failed") bad(fmt::format("status '{}'", r.status));
    out.push_back(r);
  }
  return out;
}

}  // namespace grist::calibrate
