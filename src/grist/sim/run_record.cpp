#include "grist/sim/run_record.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/sim/simulation.hpp"

#ifndef GRIST_VERSION
#define GRIST_VERSION "unknown"
#endif
#ifndef GRIST_COMMIT
#define GRIST_COMMIT "unknown"
#endif

namespace grist {

namespace {
std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}
}  // namespace

void writeRunRecord(const std::filesystem::path& folder, const Simulation& sim, const RunOptions& options) {
  const Scenario& s = sim.scenario();
  nlohmann::json now = {
      {"start_time", utcNow()},
      {"scenario", s.file},
      {"scenario_hash", fmt::format("{:016x}", fnv1a64(s.source.data(), s.source.size()))},
      {"grist_version", GRIST_VERSION},
      {"grist_commit", GRIST_COMMIT},
      {"threads", options.threads > 0 ? options.threads : omp_get_max_threads()},
      {"command", sim.commandLine()}};
  const std::filesystem::path file = folder / "run.json";
  nlohmann::json record;
  if (!sim.resumedFrom().empty()) {
    // A resume: the record of the run it continues, plus this segment.
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    record = nlohmann::json::parse(text.str(), nullptr, false);
    if (!record.is_object()) record = {{"note", "run.json of the first segment was missing or unreadable"}};
    now["checkpoint"] = sim.resumedFrom();
    now["step"] = sim.steps();
    now["time"] = sim.time();
    record["resumes"].push_back(now);
  } else {
    record = now;
    record["name"] = s.name;
    record["seed"] = s.seed;
  }
  writeFileAtomic(file, record.dump(2) + "\n");
}

void checkResumedSeed(const std::filesystem::path& folder, std::uint64_t seed, bool fromCommandLine) {
  std::ifstream in(folder / "run.json");
  if (!in) return;
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json record = nlohmann::json::parse(text.str(), nullptr, false);
  if (!record.is_object() || !record.contains("seed") || !record["seed"].is_number_unsigned()) return;
  const auto started = record["seed"].get<std::uint64_t>();
  if (started == seed) return;
  throw Error(SourceLocation{"command line", 0, "--seed"},
              fmt::format("the seed the run in {} started with, {} (its run.json){}", folder.string(), started,
                          fromCommandLine ? "" : fmt::format("; add --seed {}", started)),
              fromCommandLine ? fmt::format("--seed {}", seed) : fmt::format("{} (simulation.seed)", seed));
}

}  // namespace grist
