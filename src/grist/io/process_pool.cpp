#include "grist/io/process_pool.hpp"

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
#include <cstring>
#include <fstream>
#include <sstream>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/stop_signals.hpp"

extern char** environ;

namespace grist {

namespace fs = std::filesystem;

namespace {


pid_t spawnChild(const ProcessJob& job) {
  ensureDirectory(job.log.parent_path());
  const int fd = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(fmt::format("cannot open {}: {}", job.log.string(), std::strerror(errno)));
  std::vector<std::string> args = job.args;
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
  if (rc != 0) throw RunError(fmt::format("cannot start {}: {}", job.log.parent_path().string(), std::strerror(rc)));
  return pid;
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return fmt::format("exit code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "an unknown status";
}

struct Child {
  pid_t pid = 0;
  std::size_t k = 0;
  std::chrono::steady_clock::time_point start;
};

}  // namespace

std::string logTail(const fs::path& file) {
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

PoolOutcome runProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                         const std::function<bool(std::size_t, const ProcessExit&)>& onExit,
                         const std::function<bool()>& stopRequested) {
  const StopSignals signals;

  PoolOutcome out;
  out.finished.assign(jobs.size(), false);
  std::vector<Child> running;
  std::size_t next = 0;
  bool stopping = false, forwarded = false;
  const auto stopAll = [&] {
    for (const Child& c : running) ::kill(c.pid, SIGINT);  // each writes a checkpoint and stops
    forwarded = true;
  };
  for (;;) {
    // No new child once Ctrl-C came: it would get the forwarded signal before its handler is set.
    while (!StopSignals::requested() && !stopping && static_cast<int>(running.size()) < parallel && next < jobs.size()) {
      running.push_back({spawnChild(jobs[next]), next, std::chrono::steady_clock::now()});
      ++next;
    }
    if (StopSignals::requested()) stopping = out.interrupted = true;
    if (running.empty()) break;
    if (!stopping && stopRequested && stopRequested()) stopping = true;
    if (stopping && !forwarded) stopAll();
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
    ProcessExit e;
    e.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    e.description = describeExit(status);
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
    e.afterStop = stopping;
    out.finished[c.k] = e.ok;
    if (!onExit(c.k, e)) stopping = true;
  }
  return out;
}

}  // namespace grist
