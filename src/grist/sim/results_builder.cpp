#include "grist/sim/results_builder.hpp"

#include <algorithm>

#include "grist/measure/measurement_set.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {


nlohmann::json bondResults(const Simulation& sim) {
  const BondStore& B = sim.bonds();
  const auto initial = static_cast<long long>(B.bonds.size());
  const std::vector<BondedPiece> fr = B.fragments(sim.particles(), sim.scenario().templates);
  nlohmann::json pieces = nlohmann::json::array();
  for (const BondedPiece& f : fr)
    pieces.push_back({{"spheres", f.spheres}, {"mass", f.mass}, {"size", f.size}});
  nlohmann::json j = {{"initial", initial}, {"broken", B.broken}, {"intact", initial - B.broken}};
  j["fragments"] = {{"count", fr.size()}, {"largest_mass", fr.empty() ? 0.0 : fr.front().mass},
                    {"largest_size", fr.empty() ? 0.0 : fr.front().size}, {"pieces", pieces}};
  return j;
}

nlohmann::json buildResults(Simulation& sim, const RunSegment& segment) {
  const Scenario& s = sim.scenario();
  const RunState& rs = sim.runState();
  nlohmann::json results;
  results["scenario"] = s.file;
  results["name"] = s.name;
  results["seed"] = s.seed;
  results["status"] = "completed";
  results["time"] = sim.time();
  results["steps"] = sim.steps();
  results["timestep"] = sim.dt();
  results["rayleigh_timestep"] = sim.derived().rayleighTime;
  results["particles"] = sim.rigidBodies() ? sim.bodies().size() : sim.particles().size();
  if (sim.rigidBodies()) results["spheres"] = sim.particles().size();
  results["particles_removed"] = sim.removedParticles();
  results["particle_particle_contacts"] = sim.particleContacts();
  results["particle_wall_contacts"] = sim.wallContacts();
  results["neighbor_rebuilds"] = sim.rebuilds();
  results["stages"] = rs.stagesDone.empty() ? nlohmann::json::array() : nlohmann::json::parse(rs.stagesDone);
  const Energies e = sim.energies();
  results["energy"] = {{"kinetic_translational", e.translational}, {"kinetic_rotational", e.rotational},
                       {"potential", e.potential}};
  if (sim.rigidBodies())
    results["energy"]["rotational_by_principal_axis"] = {e.rotationalByAxis.x, e.rotationalByAxis.y,
                                                         e.rotationalByAxis.z};
  if (!sim.bonds().empty()) results["bonds"] = bondResults(sim);
  results["measurements"] = sim.measurements()->results();
  if (sim.breakage()) results["breakage"] = sim.breakage()->results();
  nlohmann::json wallsJson = nlohmann::json::object();
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const WallState& ws = sim.wallState(static_cast<int>(w));
    const double tAxis = dot(ws.torque, sim.wallAxis(static_cast<int>(w)));
    nlohmann::json j = {{"force", {ws.force.x, ws.force.y, ws.force.z}},
                        {"torque_about_axis", tAxis},
                        {"power", ws.power},
                        {"work", ws.work},
                        {"mass_processed", ws.massProcessed}};
    // Specific energy, kWh per tonne: J/kg / 3600 (seed 002 reports 3.63-6.76 kWh/t).
    if (ws.massProcessed > 0) j["specific_energy_kwh_per_t"] = ws.work / ws.massProcessed / 3600.0;
    if (s.walls[w].isMoving()) j["travel"] = sim.wallTravel(static_cast<int>(w));
    if (s.walls[w].driven) j["speed"] = ws.speed;
    wallsJson[s.walls[w].name] = j;
  }
  results["walls"] = wallsJson;
  // This segment only: a resumed run did not compute the steps before its checkpoint.
  const long long segmentSteps = sim.steps() - segment.firstStep;
  const double w = segment.wallSeconds;
  results["performance"] = {
      {"wall_seconds", w},
      {"steps", segmentSteps},
      {"first_step", segment.firstStep},
      {"particle_steps_per_second",
       w > 0 ? static_cast<double>(sim.particles().size()) * static_cast<double>(segmentSteps) / w : 0.0}};
  if (sim.phases().enabled()) {
    // Seconds and share of the profiled time per phase (sim/phase_timer.hpp).
    const PhaseTimer& ph = sim.phases();
    const double total = ph.total();
    nlohmann::json phases = nlohmann::json::object();
    for (std::size_t k = 0; k < kPhaseNames.size(); ++k) {
      const double t = ph.seconds(static_cast<Phase>(k));
      phases[kPhaseNames[k]] = {{"seconds", t}, {"fraction", total > 0 ? t / total : 0.0}};
    }
    results["performance"]["phases"] = phases;
    results["performance"]["profiled_seconds"] = total;
  }
  if (!sim.derived().warnings.empty()) results["warnings"] = sim.derived().warnings;
  if (!sim.resumedFrom().empty()) results["resumed_from"] = sim.resumedFrom();
  return results;
}

}  // namespace grist
