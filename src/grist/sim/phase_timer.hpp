// Where a run's time goes (`grist run --profile`, docs/performance.md): the
// wall time of each phase of the step loop, summed over the run. A lap books
// the time since the previous lap to a phase; off (the default) a lap is one
// branch, so an unprofiled run pays nothing measurable.
#pragma once
#include <array>
#include <chrono>
#include <cstddef>

namespace grist {

enum class Phase : std::size_t {
  Integration,     ///< both half steps (and the reduction to rigid bodies)
  WallMotion,      ///< moving walls, and their candidates when they moved far
  Insertion,       ///< particles inserted this step
  NeighborBuild,   ///< rebuild: domain exits, reorder, cell grid, pair list, wall candidates
  WallContacts,    ///< wall narrow phase: which candidates touch
  ContactForces,   ///< pair loop, gather of the reverse slots, wall forces, gravity
  Bonds,           ///< bonded-sphere forces and failures
  WallAccounting,  ///< wall forces, torques and work
  Breakage,        ///< breakage energies, events and replacement
  Output,          ///< measurements, output frames and series, checkpoints
  Count
};

inline constexpr std::array<const char*, static_cast<std::size_t>(Phase::Count)> kPhaseNames = {
    "integration", "wall_motion", "insertion", "neighbor_build", "wall_contacts",
    "contact_forces", "bonds", "wall_accounting", "breakage", "output"};

class PhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;
  void enable(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }
  /// Start of a step: the next lap counts from now.
  void begin() {
    if (!enabled_) return;
    running_ = true;
    last_ = Clock::now();
  }
  /// Books the time since the last lap (or begin) to `p`.
  void lap(Phase p) {
    if (!running_) return;
    const Clock::time_point now = Clock::now();
    seconds_[static_cast<std::size_t>(p)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  /// End of the work of a step (after its output): laps stop until begin().
  void end(Phase p) {
    lap(p);
    running_ = false;
  }
  double seconds(Phase p) const { return seconds_[static_cast<std::size_t>(p)]; }
  double total() const {
    double t = 0;
    for (double s : seconds_) t += s;
    return t;
  }

 private:
  bool enabled_ = false, running_ = false;
  Clock::time_point last_;
  std::array<double, static_cast<std::size_t>(Phase::Count)> seconds_{};
};

}  // namespace grist
