#include "grist/calibrate/run_executor.hpp"

#include "grist/io/process_pool.hpp"

namespace grist::calibrate {

std::vector<std::string> runArguments(const std::string& argv0, const std::filesystem::path& out,
                                      std::uint64_t seed, const std::string& threads) {
  return {argv0,    "run", (out / "scenario.yaml").string(), "--out", out.string(), "--seed", std::to_string(seed),
          "--threads", threads, "--quiet"};
}

bool LocalRunExecutor::execute(const std::vector<RunRequest>& runs,
                               const std::function<bool(std::size_t, const RunOutcome&)>& onDone) {
  std::vector<ProcessJob> jobs;
  for (const RunRequest& r : runs) jobs.push_back({runArguments(argv0_, r.folder, r.seed, threads_), r.folder / "console.log"});
  const PoolOutcome outcome = runProcesses(jobs, jobs_, [&](std::size_t k, const ProcessExit& e) {
    return onDone(k, RunOutcome{e.ok, e.description, e.seconds, e.afterStop});
  });
  return outcome.interrupted;
}

}  // namespace grist::calibrate
