#include "repeat_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/core/random.hpp"
#include "grist/core/thread_policy.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/folder_lock.hpp"
#include "grist/io/process_pool.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/repeat_summary.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace fs = std::filesystem;

namespace {

bool allDigits(const std::string& t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

long long parseWhole(const std::string& text, const char* key, long long lo, long long hi,
                     const std::string& expected) {
  const SourceLocation where{"command line", 0, key};
  if (!allDigits(text)) throw Error(where, expected, fmt::format("'{}'", text));
  errno = 0;
  const unsigned long long n = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || n > static_cast<unsigned long long>(hi) || static_cast<long long>(n) < lo)
    throw Error(where, expected, fmt::format("'{}'", text));
  return static_cast<long long>(n);
}

namespace {

std::string runName(int k) { return fmt::format("repeat_{:02d}", k); }

nlohmann::json readResults(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (!in || !j.is_object()) throw RunError(fmt::format("{} is missing or not a JSON object", file.string()));
  return j;
}

}  // namespace

std::uint64_t parseSeed(const std::string& text) {
  const SourceLocation where{"command line", 0, "--seed"};
  const std::string expected = "a whole number from 0 to 18446744073709551615";
  if (!allDigits(text)) throw Error(where, expected, fmt::format("'{}'", text));
  errno = 0;
  const unsigned long long n = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw Error(where, expected, fmt::format("'{}'", text));
  return n;
}

int runRepeats(const RepeatRequest& r) {
  const int runs = static_cast<int>(parseWhole(r.repeat, "--repeat", 1, 1000, "a whole number of runs from 1 to 1000"));
  int jobs = 1;
  if (r.jobs)
    jobs = static_cast<int>(parseWhole(*r.jobs, "--jobs", 1, 1000000, "a whole number of processes, 1 or more"));
  if (r.continues)
    throw Error(SourceLocation{"command line", 0, "--repeat"},
                "--repeat without --resume or --restart (continue one run of a repeat with `grist run FILE --out "
                "DIR/repeat_kk --seed S_k --resume`, S_k from DIR/repeat_kk/run.json)",
                "--repeat with --resume or --restart");
  const std::uint64_t baseSeed = r.seed ? parseSeed(*r.seed) : 0;
  const std::string threadsGiven = r.threads ? std::to_string(parseThreadCount(*r.threads)) : std::string();
  // Bad input stops here, before any folder or process exists.
  const Scenario scenario = loadScenario(r.file);
  const std::uint64_t seed = r.seed ? baseSeed : scenario.seed;
  jobs = std::min(jobs, runs);
  // Each run's threads: as given, or the cores a plain run would take (the
  // free ones by the load average) shared among the processes.
  const std::string threads =
      r.threads ? threadsGiven : std::to_string(std::max(1, chooseThreads(0).threads / jobs));
  const fs::path dir = r.out.empty() ? fs::path(scenario.output.directory) : fs::path(r.out);
  ensureDirectory(dir);
  FolderLock lock(dir);  // one repeat per folder; each run also locks its own
  fs::remove(dir / "summary.json");  // an old summary must not outlive a failed repeat

  std::vector<std::uint64_t> seeds;
  std::vector<std::string> names;
  for (int k = 0; k < runs; ++k) {
    seeds.push_back(repeatSeed(seed, static_cast<std::uint64_t>(k)));
    names.push_back(runName(k));
  }

  // Run k: `grist run FILE --out DIR/repeat_kk --seed S_k --threads T --quiet`
  // (the same binary), its console in DIR/repeat_kk/console.log.
  std::vector<ProcessJob> jobList;
  for (int k = 0; k < runs; ++k) {
    const fs::path folder = dir / names[static_cast<std::size_t>(k)];
    jobList.push_back({{r.argv0, "run", r.file, "--out", folder.string(), "--seed",
                        std::to_string(seeds[static_cast<std::size_t>(k)]), "--threads", threads, "--quiet"},
                       folder / "console.log"});
  }
  std::vector<std::string> failures;
  int finished = 0;
  const PoolOutcome outcome = runProcesses(jobList, jobs, [&](std::size_t k, const ProcessExit& e) {
    if (e.ok) {
      ++finished;
      if (!r.quiet)
        std::fprintf(stderr, "repeat: %s (seed %llu) finished, %d of %d, %.1f s\n", names[k].c_str(),
                     static_cast<unsigned long long>(seeds[k]), finished, runs, e.seconds);
      return true;
    }
    if (e.afterStop) return true;
    failures.push_back(fmt::format("run {} (seed {}) failed with {}; the end of {}:\n{}", names[k], seeds[k],
                                   e.description, (dir / names[k] / "console.log").string(),
                                   logTail(dir / names[k] / "console.log")));
    return false;  // the runs still going stop with a checkpoint; no new ones start
  });
  const std::vector<bool>& done = outcome.finished;
  const bool stopping = outcome.interrupted || !failures.empty();
  if (!failures.empty()) {
    std::string message;
    for (const auto& f : failures) message += (message.empty() ? "" : "\n") + f;
    throw RunError(message + fmt::format("\nthe runs still going were stopped; no {} written",
                                         (dir / "summary.json").string()));
  }
  if (stopping && finished < runs) {
    std::string left;
    for (std::size_t k = 0; k < done.size(); ++k)
      if (!done[k]) left += (left.empty() ? "" : ", ") + names[k];
    throw Interrupted(fmt::format("interrupted: {} of {} runs finished; not finished: {}; no {} written. A run "
                                  "that was stepping wrote a checkpoint; continue it with: grist run {} --out {} "
                                  "--seed S_k --resume (S_k: the seed in its run.json), or repeat all",
                                  finished, runs, left, (dir / "summary.json").string(), r.file,
                                  (dir / "repeat_kk").string()));
  }
  std::vector<nlohmann::json> results;
  for (const auto& n : names) results.push_back(readResults(dir / n / "results.json"));
  writeFileAtomic(dir / "summary.json", summariseRepeats(results, seeds, names).dump(2) + "\n");
  std::printf("finished: %d runs; summary in %s\n", runs, (dir / "summary.json").string().c_str());
  return 0;
}

}  // namespace grist
