#include "repeat_command.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
#include "grist/scenario/scenario.hpp"
#include "grist/sim/repeat_summary.hpp"
#include "grist/sim/simulation.hpp"

extern char** environ;

namespace grist {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t gRepeatStop = 0;
extern "C" void onRepeatStop(int) { gRepeatStop = 1; }

bool allDigits(const std::string& t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// A whole number in [lo, hi] (digits only, so "2.5", "-1", " 2" are refused as typed).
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

std::string runName(int k) { return fmt::format("repeat_{:02d}", k); }

/// The last lines of a run's console log, for the failure message.
std::string tail(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  constexpr std::size_t kMax = 2000;
  if (t.size() > kMax) {
    t = t.substr(t.size() - kMax);
    const auto nl = t.find('\n');
    if (nl != std::string::npos) t = t.substr(nl + 1);
  }
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t.empty() ? std::string("(no output)") : t;
}

struct Child {
  pid_t pid = 0;
  int k = 0;
  std::chrono::steady_clock::time_point start;
};

/// Starts run k as `grist run FILE --out DIR/repeat_kk --seed S_k --threads T
/// --quiet` (the same binary), stdout and stderr into DIR/repeat_kk/console.log,
/// in a process group of its own so a Ctrl-C reaches it once, forwarded.
pid_t spawnRun(const RepeatRequest& r, const fs::path& folder, std::uint64_t seed, const std::string& threads) {
  ensureDirectory(folder);
  const fs::path log = folder / "console.log";
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(fmt::format("cannot open {}: {}", log.string(), std::strerror(errno)));
  std::vector<std::string> args{r.argv0, "run", r.file, "--out", folder.string(), "--seed", std::to_string(seed),
                                "--threads", threads, "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fd);
  if (rc != 0) throw RunError(fmt::format("cannot start {}: {}", folder.string(), std::strerror(rc)));
  return pid;
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return fmt::format("exit code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "an unknown status";
}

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

  struct sigaction sa {};
  sa.sa_handler = onRepeatStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  std::vector<Child> running;
  std::vector<std::string> failures;
  std::vector<bool> done(static_cast<std::size_t>(runs), false);
  int next = 0, finished = 0;
  bool stopping = false, forwarded = false;
  const auto stopAll = [&] {
    for (const Child& c : running) ::kill(c.pid, SIGINT);  // each writes a checkpoint and stops
    forwarded = true;
  };
  for (;;) {
    // No new run once Ctrl-C came: it would get the forwarded signal before its handler is set.
    while (!gRepeatStop && !stopping && failures.empty() && static_cast<int>(running.size()) < jobs && next < runs) {
      const std::size_t k = static_cast<std::size_t>(next);
      running.push_back({spawnRun(r, dir / names[k], seeds[k], threads), next, std::chrono::steady_clock::now()});
      ++next;
    }
    if (gRepeatStop) stopping = true;
    if (running.empty()) break;
    if (gRepeatStop && !forwarded) {
      stopping = true;
      stopAll();
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      ::usleep(20000);
      continue;
    }
    if (pid < 0) throw RunError(fmt::format("waiting for the runs: {}", std::strerror(errno)));
    const auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    const Child c = *it;
    running.erase(it);
    const std::size_t k = static_cast<std::size_t>(c.k);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      done[k] = true;
      ++finished;
      if (!r.quiet)
        std::fprintf(stderr, "repeat: %s (seed %llu) finished, %d of %d, %.1f s\n", names[k].c_str(),
                     static_cast<unsigned long long>(seeds[k]), finished, runs,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count());
    } else if (!stopping) {
      failures.push_back(fmt::format("run {} (seed {}) failed with {}; the end of {}:\n{}", names[k], seeds[k],
                                     describeExit(status), (dir / names[k] / "console.log").string(),
                                     tail(dir / names[k] / "console.log")));
      stopping = true;  // the runs still going stop with a checkpoint; no new ones start
      if (!forwarded) stopAll();
    }
  }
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
