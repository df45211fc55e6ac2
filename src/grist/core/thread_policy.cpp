#include "grist/core/thread_policy.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "grist/core/error.hpp"

namespace grist {

int parseThreadCount(const std::string& text) {
  const SourceLocation where{"command line", 0, "--threads"};
  // Digits only, so "2.5", "-1", "1e3", " 2" and "" are refused as typed
  // rather than read in part.
  const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) throw Error(where, "a whole number of threads, 1 or more", fmt::format("'{}'", text));
  errno = 0;
  const long long n = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || n > 4096)
    throw Error(where, "a whole number of threads from 1 to 4096", fmt::format("'{}'", text));
  if (n < 1) throw Error(where, "a whole number of threads, 1 or more", fmt::format("'{}'", text));
  return static_cast<int>(n);
}

ThreadChoice chooseThreads(int requested, int cores, double loadAverage) {
  ThreadChoice c;
  c.cores = std::max(1, cores);
  if (requested > 0) {
    c.threads = std::min(requested, c.cores);
    if (requested > c.cores)
      c.warning = fmt::format("--threads {} is more than the {} cores this run may use; using {}", requested,
                              c.cores, c.threads);
    return c;
  }
  // Cores left by the work already running (load average rounded to whole
  // processes); a loaded or unknown machine gets one thread.
  const double busy = std::isfinite(loadAverage) && loadAverage >= 0 ? std::round(loadAverage) : c.cores;
  c.threads = std::clamp(c.cores - static_cast<int>(std::min<double>(busy, c.cores)), 1, c.cores);
  c.note = fmt::format("{} thread{} ({} core{}, load average {:.1f}; set --threads to choose)", c.threads,
                       c.threads == 1 ? "" : "s", c.cores, c.cores == 1 ? "" : "s", loadAverage);
  return c;
}

ThreadChoice chooseThreads(int requested) {
  double load[1] = {-1};
  if (getloadavg(load, 1) != 1) load[0] = -1;
  return chooseThreads(requested, omp_get_num_procs(), load[0]);
}

void ensurePassiveWaiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  // Where the user asked for binding (OMP_PROC_BIND, OMP_PLACES), libgomp
  // has already pinned this thread to the first place, and exec keeps that
  // mask: the new image would see one place's cores and cap --threads to
  // them. Its places together are the cores it was given.
  if (omp_get_proc_bind() != omp_proc_bind_false) {
    cpu_set_t all;
    CPU_ZERO(&all);
    for (int place = 0; place < omp_get_num_places(); ++place) {
      std::vector<int> ids(static_cast<std::size_t>(omp_get_place_num_procs(place)));
      omp_get_place_proc_ids(place, ids.data());
      for (int id : ids)
        if (id >= 0 && id < CPU_SETSIZE) CPU_SET(id, &all);
    }
    if (CPU_COUNT(&all) > 0) sched_setaffinity(0, sizeof all, &all);
  }
  execv("/proc/self/exe", argv);
  // No /proc (or exec refused): carry on with libgomp's default spinning.
  unsetenv("OMP_WAIT_POLICY");
}

}  // namespace grist
