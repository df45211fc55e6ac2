#include "grist/sim/stage_runner.hpp"
#include "grist/sim/run_estimate.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "grist/measure/measurement_set.hpp"
#include "grist/sim/inserter.hpp"
#include "grist/sim/output_scheduler.hpp"
#include "grist/sim/output_writer.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {
using Clock = std::chrono::steady_clock;

}  // namespace

void StageRunner::stop() {
  // SIGINT/SIGTERM: the step is complete; keep everything so far.
  Simulation& s = sim_;
  if (OutputWriter* out = output_.writer()) {
    const std::string ck = s.writeCheckpoint();
    out->flush(true);
    out->releaseLock();
    throw Interrupted(fmt::format(
        "interrupted at t = {:.6g} s (step {}); checkpoint {}. Resume with: grist run {} --resume{}", s.time_,
        s.steps_, ck, s.scenario_.file,
        s.options_.outputDirectory.empty() ? "" : " --out " + s.outputDirectory()));
  }
  throw Interrupted(
      fmt::format("interrupted at t = {:.6g} s (step {}); no output folder, nothing saved", s.time_, s.steps_));
}

void StageRunner::runAll() {
  Simulation& s = sim_;
  RunState& rs = s.runState_;
  auto lastProgress = Clock::now();
  long long lastSteps = s.steps_;
  nlohmann::json stagesJson = rs.stagesDone.empty() ? nlohmann::json::array() : nlohmann::json::parse(rs.stagesDone);
  for (; rs.stage < s.scenario_.stages.size(); ++rs.stage) {
    const StageSpec& st = s.scenario_.stages[rs.stage];
    if (!rs.stageBegun) {
      rs.stageStart = s.time_;
      rs.armed = false;
      rs.stageBegun = true;
      s.beginStage(st.name);
    }
    std::string reason;
    for (;;) {
      s.step();
      s.measurements_->afterStep();
      output_.afterStep();
      const double elapsed = s.time_ - rs.stageStart;
      if (st.kineticEnergyBelow > 0) {
        // Armed once the bed has moved: particles inserted at rest start
        // below any threshold and must not end the stage at once. A rate
        // insertion still behind its schedule (no room yet) means the fill is
        // not over: a bed that is quiet only because the region is blocked
        // has not settled.
        if (s.kinetic_ > st.kineticEnergyBelow) rs.armed = true;
        if (rs.armed && elapsed >= st.minTime && s.kinetic_ < st.kineticEnergyBelow && s.inserter_->pending() == 0) {
          reason = "kinetic_energy_below";
          break;
        }
      }
      if (st.duration > 0 && elapsed >= st.duration - 0.5 * s.dt_) { reason = "duration"; break; }
      if (st.maxTime > 0 && elapsed >= st.maxTime - 0.5 * s.dt_) { reason = "max_time"; break; }
      output_.maybeCheckpoint();
      s.phases_.end(Phase::Output);
      if (stopRequested()) stop();
      if (progress_) {
        const auto now = Clock::now();
        const double since = std::chrono::duration<double>(now - lastProgress).count();
        if (since >= 2.0) {
          const double sps = static_cast<double>(s.steps_ - lastSteps) / since;
          // Stages that ended early count as ended (run_estimate.hpp).
          const double eta = sps > 0 ? remainingPlannedTime(s.scenario_, rs.stage, elapsed) / (sps * s.dt_) : 0.0;
          std::fprintf(stderr, "[%s] t = %.4f s  %.0f steps/s  %zu particles  %zu contacts  ETA %.0f s\n",
                       st.name.c_str(), s.time_, sps, s.particles_.size(), s.particleContacts() + s.wallContacts(),
                       eta);
          lastProgress = now;
          lastSteps = s.steps_;
        }
      }
    }
    s.measurements_->stageEnded(st.name);
    stagesJson.push_back({{"name", st.name}, {"end_time", s.time_}, {"ended_by", reason}, {"steps", s.steps_}});
    rs.stagesDone = stagesJson.dump();
    rs.stageBegun = false;
  }
}

}  // namespace grist
