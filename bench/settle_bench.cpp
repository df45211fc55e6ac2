// The "settle" benchmark driver: times the step loop of a scenario after
// insertion and reports particle-steps/s overall and over the last 3/4 of the
// steps (bed mostly settled), peak memory and the final state, as JSON.
// "particles" are spheres; with multi-sphere grains the body figures follow.
// Usage: grist_settle_bench SCENARIO [--steps N] [--threads T] [--profile]
//                           [--from CHECKPOINT] [--skip-apart 0|1]
// --from starts the timed steps from a checkpoint of SCENARIO (a settled bed,
// say) instead of its insertion. --skip-apart forces the pair loop to pass
// over apart pairs that hold nothing (1) or not (0) instead of choosing at
// each rebuild (NeighborList::skipApart).
#include <fmt/format.h>
#include <malloc.h>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <string>
#include <nlohmann/json.hpp>

#include "grist/analysis/bulk_measures.hpp"
#include "grist/core/memory_policy.hpp"
#include "grist/core/thread_policy.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

namespace {
/// The process's resident memory now (MiB), from /proc/self/statm.
double residentMib() {
  std::ifstream statm("/proc/self/statm");
  long long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}
}  // namespace

int main(int argc, char** argv) {
  grist::ensurePassiveWaiting(argv);  // as grist run does; OMP_WAIT_POLICY=active measures spinning
  grist::returnLargeBlocksToTheSystem();
  if (argc < 2) {
    fmt::print(stderr,
               "usage: {} SCENARIO [--steps N] [--threads T] [--profile] [--from CHECKPOINT] [--skip-apart 0|1]\n",
               argv[0]);
    return 2;
  }
  long long steps = 20000;
  int threads = 1;
  std::string from;
  bool profile = false;
  int skipApart = -1;  // RunOptions::skipApart: chosen at each rebuild unless forced
  for (int k = 2; k < argc; ++k) {
    const bool hasValue = k + 1 < argc;
    if (!std::strcmp(argv[k], "--profile")) profile = true;
    else if (hasValue && !std::strcmp(argv[k], "--steps")) steps = std::atoll(argv[++k]);
    else if (hasValue && !std::strcmp(argv[k], "--threads")) threads = std::atoi(argv[++k]);
    else if (hasValue && !std::strcmp(argv[k], "--from")) from = argv[++k];
    else if (hasValue && !std::strcmp(argv[k], "--skip-apart") &&
             (!std::strcmp(argv[k + 1], "0") || !std::strcmp(argv[k + 1], "1")))
      skipApart = std::atoi(argv[++k]);
    else {
      fmt::print(stderr, "error: unknown or incomplete argument '{}'\n", argv[k]);
      return 2;
    }
  }
  try {
    grist::Scenario s = grist::loadScenario(argv[1]);
    grist::RunOptions o;
    o.threads = threads;
    o.progress = false;
    o.writeOutput = false;
    o.profile = profile;
    o.skipApart = skipApart;
    grist::Simulation sim(std::move(s), o);
    if (from.empty()) sim.setup();
    else sim.restoreCheckpoint(from);
    // A scenario of explicit positions (bench/settle_scaling.py --settled)
    // parses into far more memory than the run keeps: hand it back so that
    // the resident size at the end is the run's own.
    malloc_trim(0);
    using Clock = std::chrono::steady_clock;
    const long long split = steps / 4;
    const auto t0 = Clock::now();
    for (long long k = 0; k < split; ++k) sim.step();
    const auto t1 = Clock::now();
    const long long rebuildsAtSplit = sim.rebuilds();
    for (long long k = split; k < steps; ++k) sim.step();
    const auto t2 = Clock::now();
    const double all = std::chrono::duration<double>(t2 - t0).count();
    const double late = std::chrono::duration<double>(t2 - t1).count();
    const auto& P = sim.particles();
    const double n = static_cast<double>(P.size());
    double zc = 0, mass = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      zc += P.mass[i] * P.position[i].z;
      mass += P.mass[i];
    }
    nlohmann::json r;
    r["scenario"] = argv[1];
    if (!from.empty()) r["from_checkpoint"] = from;
    r["threads"] = omp_get_max_threads();
    r["particles"] = P.size();
    r["steps"] = steps;
    r["wall_seconds"] = all;
    r["particle_steps_per_second"] = n * static_cast<double>(steps) / all;
    r["particle_steps_per_second_last_3_4"] = n * static_cast<double>(steps - split) / late;
    r["contacts_per_second"] = static_cast<double>(sim.particleContacts()) * static_cast<double>(steps) / all;
    r["neighbor_rebuilds"] = sim.rebuilds();
    r["neighbor_rebuilds_last_3_4"] = sim.rebuilds() - rebuildsAtSplit;
    r["neighbor_pairs"] = sim.pairCandidates();
    r["contacts_per_particle"] = 2.0 * static_cast<double>(sim.particleContacts()) / n;
    r["wall_contacts"] = sim.wallContacts();
    r["centre_of_mass_height"] = zc / mass;
    if (profile) {
      const grist::PhaseTimer& ph = sim.phases();
      for (std::size_t k = 0; k < grist::kPhaseNames.size(); ++k)
        r["phase_seconds"][grist::kPhaseNames[k]] = ph.seconds(static_cast<grist::Phase>(k));
    }
    if (sim.rigidBodies()) {
      // Clumps: body-steps and sphere-steps, contacts per body, mean sphere height.
      const auto& B = sim.bodies();
      const double nb = static_cast<double>(B.size());
      double zs = 0;
      for (std::size_t i = 0; i < P.size(); ++i) zs += P.position[i].z;
      r["bodies"] = B.size();
      r["body_mass"] = B.size() ? B.mass[0] : 0.0;
      r["body_steps_per_second"] = nb * static_cast<double>(steps) / all;
      r["body_steps_per_second_last_3_4"] = nb * static_cast<double>(steps - split) / late;
      r["sphere_sphere_contacts_per_body"] = 2.0 * static_cast<double>(sim.particleContacts()) / nb;
      r["mean_sphere_height"] = zs / n;
      double zb = 0, mb = 0;
      for (std::size_t b = 0; b < B.size(); ++b) {
        zb += B.mass[b] * B.position[b].z;
        mb += B.mass[b];
      }
      r["centre_of_mass_height"] = zb / mb;
    }
    for (const auto& m : sim.scenario().measures)
      if (m.type == "packing_fraction") r["packing_fraction_" + m.name] = grist::packingFraction(P, *m.region);
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    r["peak_memory_mib"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
    r["resident_memory_mib"] = residentMib();
    fmt::print("{}\n", r.dump(2));
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  return 0;
}
