#include "plot_command.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

extern char** environ;

namespace grist {

namespace {

namespace fs = std::filesystem;

bool holdsPackage(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "grist_plot" / "__main__.py", ec);
}

// The interpreter: $GRIST_PYTHON, else the one CMake chose (Debian's
// /usr/bin/python3, where python3-matplotlib installs, when it exists: a
// python3 earlier on PATH, such as a pyenv shim, often lacks matplotlib).
std::string interpreter() {
  if (const char* p = std::getenv("GRIST_PYTHON"); p && *p) return p;
  return GRIST_PLOT_PYTHON;
}

// This process's environment with `dir` put first on PYTHONPATH.
std::vector<std::string> environmentWith(const std::string& dir) {
  std::vector<std::string> env;
  std::string path = "PYTHONPATH=" + dir;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "PYTHONPATH=", 11) == 0) {
      if ((*e)[11] != '\0') path += std::string(":") + (*e + 11);
      continue;
    }
    env.emplace_back(*e);
  }
  env.push_back(path);
  return env;
}

}  // namespace

std::string plotPackagePath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / GRIST_PLOT_INSTALLED_FROM_BIN).lexically_normal();
    if (holdsPackage(installed)) return installed.string();
  }
  return GRIST_PLOT_SOURCE_DIR;
}

int runPlotCommand(const std::string& folder) {
  const std::string python = interpreter();
  const std::vector<std::string> args = {python, "-m", "grist_plot", folder};
  const std::vector<std::string> env = environmentWith(plotPackagePath());
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  std::fflush(stdout);  // our lines before the child's, also when both go to one file
  std::fflush(stderr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), envp.data());
  if (rc != 0) {
    std::fprintf(stderr,
                 "error: grist plot needs python3 with matplotlib and numpy: cannot start '%s' (%s); install "
                 "them with scripts/setup.sh (Debian: python3-matplotlib python3-numpy) or set GRIST_PYTHON to "
                 "an interpreter that has them\n",
                 python.c_str(), std::strerror(rc));
    return 2;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 2;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 2;
}

void plotAfterRun(const std::string& folder) {
  const int rc = runPlotCommand(folder);
  if (rc != 0)
    std::fprintf(stderr,
                 "warning: the plots of %s failed (exit code %d); the results are written. Retry with: "
                 "grist plot %s\n",
                 folder.c_str(), rc, folder.c_str());
}

}  // namespace grist
