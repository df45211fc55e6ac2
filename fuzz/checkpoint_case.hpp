// The case the checkpoint fuzzer (fuzz/fuzz_checkpoint.cpp) runs, shared with
// the corpus test (tests/unit/test_checkpoint_fuzz_corpus.cpp): fixed scenarios, a
// payload wrapped in a valid header, restored and stepped. Paths are relative
// to the source root (the mesh wall's STL).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "grist/core/error.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

namespace grist::fuzz {

inline const char* const kSpheres = R"(simulation: {name: fs, seed: 3, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  s: {density: 7800, youngs_modulus: 2.0e8, poisson_ratio: 0.25}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
  - {between: [g, s], restitution: 0.6, static_friction: 0.3}
contact_model: {rolling: epsd}
particles:
  b: {material: g, shape: sphere, diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: s,
          motion: {type: oscillate, amplitude: 1.0e-4, frequency: 20, direction: [0, 0, 1]}}
  side: {type: cylinder, radius: 0.02, length: 0.05, material: s, motion: {type: rotate, axis: [0, 0, 1], point: [0, 0, 0], rpm: 30}}
  lid: {type: disc, centre: [0, 0, 0.04], normal: [0, 0, -1], radius: 0.02, material: s,
        driven: {axis: [0, 0, -1], mass: 0.01, gravity: true, max_speed: 0.5}}
  belt: {type: box, min: [-0.05, -0.05, -0.001], max: [0.05, 0.05, 0.06], material: s, motion: {type: conveyor, velocity: [0.01, 0, 0]}}
  m: {type: mesh, file: fuzz/data/tetra_mm.stl, scale: 2.0e-3, translate: [0, 0, 0.002], material: s}
insert:
  - {particles: b, count: 20, region: {type: box, min: [-0.01, -0.01, 0.005], max: [0.01, 0.01, 0.02]}}
  - {particles: b, rate: {particles_per_second: 2000}, count: 20, region: {type: box, min: [-0.01, -0.01, 0.02], max: [0.01, 0.01, 0.03]}}
stages:
  - {name: fill, duration: 0.02}
  - {name: rest, until: {kinetic_energy_below: 1.0e-9, min_time: 0.001, max_time: 0.02}}
output: {interval: 0.001, series: [energy, contacts, walls]}
)";

inline const char* const kClumps = R"(simulation: {name: fc, seed: 5, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  g: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
particles:
  rice: {material: g, shape: multisphere, axisymmetric: {length: 6.0e-3, aspect_ratio: 2.5, spheres: 5}}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: g}
  piston: {type: disc, centre: [0, 0, 0.03], normal: [0, 0, -1], radius: 0.03, material: g,
           driven: {axis: [0, 0, -1], mass: 0.02, gravity: true, max_speed: 0.2}}
insert:
  - {particles: rice, count: 15, region: {type: box, min: [-0.01, -0.01, 0.004], max: [0.01, 0.01, 0.02]}}
stages:
  - {name: s, duration: 0.05}
)";

// Bonded-sphere grains (sim/bond_store.hpp) dropped on a floor hard enough
// to break bonds: the reader's bond list, flags and pending rebuild.
inline const char* const kBonded = R"(simulation: {name: fb, seed: 9, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  g: {density: 1300, youngs_modulus: 1.0e7, poisson_ratio: 0.5}
interactions:
  - {between: [g, g], restitution: 0.4, static_friction: 0.3}
particles:
  k: {material: g, shape: multisphere,
      spheres: [[0, 0, 0, 5.0e-4], [1.0e-3, 0, 0, 5.0e-4], [0, 1.0e-3, 0, 5.0e-4], [1.0e-3, 1.0e-3, 0, 5.0e-4]],
      bonds: {normal_stiffness: 1.0e13, shear_stiffness: 5.0e12, tensile_strength: 3.0e5, shear_strength: 3.0e5}}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: g}
insert:
  - {particles: k, at: [[0, 0, 6.0e-4], [0, 0, 3.0e-3]], velocities: [[0, 0, -3], [0, 0, -3]]}
stages:
  - {name: s, duration: 0.05}
output: {interval: 0.001, series: [bonds]}
)";

// Tavares grains that break on a floor within the first 40 steps: the
// reader's breakage state (fracture energies, events, relaxing fragments)
// and the build radii of growing fragments.
inline const char* const kBreaking = R"(simulation: {name: fk, seed: 5, gravity: [0, 0, -9.81], timestep: 1.0e-6}
materials:
  g: {density: 1300, youngs_modulus: 1.0e7, poisson_ratio: 0.4}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.3}
particles:
  c: {material: g, shape: sphere, diameter: 8.0e-3,
      breakage: {tavares: {e_inf: 1.0, d0: 5.0e-3, phi: 2, sigma: 0.5, gamma: 5}, t10: {max: 0.2},
                 fragments: {minimum_size: 2.0e-3}}}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: g}
insert:
  - {particles: c, at: [[0, 0, 4.05e-3], [0.01, 0, 4.05e-3]], velocities: [[0, 0, -10], [0, 0, -12]]}
stages:
  - {name: s, duration: 0.05}
)";

inline constexpr int kScenarios = 4;
inline const char* const kTexts[kScenarios] = {kSpheres, kClumps, kBonded, kBreaking};

inline const grist::Scenario& scenario(int k) {
  static const grist::Scenario s[kScenarios] = {grist::parseScenario(kTexts[0], "fuzz_spheres.yaml"),
                                                grist::parseScenario(kTexts[1], "fuzz_clumps.yaml"),
                                                grist::parseScenario(kTexts[2], "fuzz_bonded.yaml"),
                                                grist::parseScenario(kTexts[3], "fuzz_breaking.yaml")};
  return s[k];
}

inline constexpr std::size_t kHeader = grist::kCheckpointHeaderBytes;

// The payload with the header a writer would have put in front of it.
inline std::string withHeader(const grist::Scenario& s, const std::string& payload) {
  grist::BinaryWriter h;
  for (char c : std::string("GRISTCKP")) h.pod(c);
  h.pod<std::uint32_t>(grist::kCheckpointVersion);
  h.pod<std::uint32_t>(0);
  h.pod(grist::fnv1a64(s.source.data(), s.source.size()));
  h.pod<std::uint64_t>(payload.size());
  h.pod(grist::fnv1a64(payload.data(), payload.size(), grist::fnv1a64(h.bytes().data(), h.bytes().size())));
  return h.bytes() + payload;
}

inline grist::RunOptions quiet() {
  grist::RunOptions o;
  o.threads = 1;
  o.progress = false;
  o.writeOutput = false;
  return o;
}

/// Input: byte 0 picks the scenario (modulo 3), the rest is the payload. Restores it
/// (throws grist::Error if refused) and runs three steps (a blow-up's
/// grist::RunError is caught: wild but finite velocities are not corruption).
inline void restoreAndRun(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  const int k = data[0] % kScenarios;
  const std::string payload(reinterpret_cast<const char*>(data) + 1, size - 1);
  grist::Simulation sim(scenario(k), quiet());
  sim.restoreCheckpointBytes(withHeader(scenario(k), payload), "fuzz.grist");
  try {
    for (int n = 0; n < 3; ++n) sim.step();
  } catch (const grist::RunError&) {
  }
}

}  // namespace grist::fuzz
