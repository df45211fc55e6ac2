// Checkpoint and restart: a run stopped and restarted gives bit-identical
// results to an uninterrupted one (spheres with rate insertion; multi-sphere
// grains; a moving and a force-driven wall); a crash between write and rename
// leaves the previous checkpoint valid; corrupt, truncated and wrong-version
// files are refused with a clear error.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <cstdint>
#include <string>

#include "grist/io/atomic_file.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

namespace {

const std::string kSpheres = R"(
simulation: {name: ck, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5, dynamic_friction: 0.4, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  bead: {material: glass, shape: sphere, diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.04], material: glass}
  paddle: {type: disc, centre: [0.01, 0.01, 0.012], normal: [1, 0, 0], radius: 0.004, material: glass,
           motion: {type: rotate, axis: [0, 0, 1], point: [0.01, 0.01, 0], rpm: 60, ramp: 0.01}}
insert:
  - {particles: bead, count: 400, region: {type: box, min: [0, 0, 0.0], max: [0.02, 0.02, 0.04]}}
  - {particles: bead, rate: {particles_per_second: 4000}, start: 0.005, stop: 0.04, region: {type: box, min: [0, 0, 0.03], max: [0.02, 0.02, 0.04]}}
stages:
  - {name: a, duration: 1.0}
)";

const std::string kClumps = R"(
simulation: {name: ckc, seed: 8, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  grain: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [grain, grain], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
contact_model: {rolling: constant_torque}
particles:
  tri: {material: grain, shape: multisphere, spheres: [[0, 0, 0, 1.0e-3], [1.2e-3, 0, 0, 0.8e-3], [0, 1.1e-3, 0, 0.7e-3]]}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.05], material: grain}
  lid: {type: plane, point: [0, 0, 0.045], normal: [0, 0, -1], material: grain,
        driven: {axis: [0, 0, -1], mass: 0.01}}
insert:
  - {particles: tri, count: 150, velocity: [0, 0, -0.3], region: {type: box, min: [0, 0, 0.0], max: [0.02, 0.02, 0.04]}}
stages:
  - {name: a, duration: 1.0}
)";

grist::Simulation make(const std::string& yaml) {
  return grist::Simulation(grist::parseScenario(yaml, "ck.yaml"), {"", 1, false, false});
}

// Every particle's position, velocity and angular velocity (and bodies'
// orientation and momentum), bit for bit, in memory order.
std::string fingerprint(const grist::Simulation& s) {
  std::string f;
  auto add = [&](const auto& v) { f.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0])); };
  const auto& P = s.particles();
  add(P.id);
  add(P.position);
  add(P.velocity);
  add(P.omega);
  add(P.force);
  const auto& B = s.bodies();
  add(B.position);
  add(B.orientation);
  add(B.angularMomentum);
  for (std::size_t w = 0; w < s.scenario().walls.size(); ++w) {
    const auto& ws = s.wallState(static_cast<int>(w));
    f.append(reinterpret_cast<const char*>(&ws.travel), sizeof(double));
    f.append(reinterpret_cast<const char*>(&ws.work), sizeof(double));
  }
  return f;
}

void expectBitIdenticalRestart(const std::string& yaml) {
  auto full = make(yaml);
  full.setup();
  for (int k = 0; k < 2000; ++k) full.step();

  auto first = make(yaml);
  first.setup();
  for (int k = 0; k < 1000; ++k) first.step();
  const std::string bytes = first.checkpointBytes();

  auto second = make(yaml);
  second.restoreCheckpointBytes(bytes, "memory");
  ASSERT_EQ(second.steps(), 1000);
  for (int k = 0; k < 1000; ++k) second.step();
  ASSERT_EQ(second.steps(), full.steps());
  EXPECT_EQ(fingerprint(second), fingerprint(full));
  EXPECT_GT(full.particleContacts() + full.wallContacts(), 0u);  // an eventful run
  // Contact histories too: the next checkpoint of both is the same, byte for byte.
  EXPECT_EQ(second.checkpointBytes(), full.checkpointBytes());
}

}  // namespace

TEST(CheckpointRestart, SpheresWithRateInsertionAndMovingWall) { expectBitIdenticalRestart(kSpheres); }

TEST(CheckpointRestart, MultiSphereGrainsAndDrivenWall) { expectBitIdenticalRestart(kClumps); }

// Without a rolling model the pair list keeps only the tangential spring and
// its flags (NeighborList::keepsExtra); the restart is still exact.
TEST(CheckpointRestart, SpheresWithoutRollingResistance) {
  std::string yaml = kSpheres;
  for (const std::string cut : {", rolling_friction: 0.05", ", rolling: epsd"}) {
    const auto at = yaml.find(cut);
    ASSERT_NE(at, std::string::npos);
    yaml.erase(at, cut.size());
  }
  expectBitIdenticalRestart(yaml);
}

TEST(CheckpointRestart, FlippedByteIsDetected) {
  auto sim = make(kSpheres);
  sim.setup();
  for (int k = 0; k < 50; ++k) sim.step();
  const std::string good = sim.checkpointBytes();
  for (std::size_t at : {std::size_t{9}, std::size_t{20}, good.size() / 2, good.size() - 1}) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    auto fresh = make(kSpheres);
    EXPECT_THROW(fresh.restoreCheckpointBytes(bad, "flipped"), grist::Error) << "byte " << at;
  }
}

TEST(CheckpointRestart, TruncatedWrongVersionAndOtherScenarioAreRefused) {
  auto sim = make(kSpheres);
  sim.setup();
  const std::string good = sim.checkpointBytes();
  auto expectRefused = [&](const std::string& bytes, const std::string& yaml, const std::string& words) {
    auto fresh = make(yaml);
    try {
      fresh.restoreCheckpointBytes(bytes, "ck.grist");
      ADD_FAILURE() << "accepted: " << words;
    } catch (const grist::Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("ck.grist"), std::string::npos) << e.what();
    }
  };
  expectRefused(good.substr(0, good.size() - 7), kSpheres, "truncated");
  expectRefused(good.substr(0, 10), kSpheres, "shorter than the header");
  std::string version = good;
  version[8] = 99;
  expectRefused(version, kSpheres, "version 99");
  expectRefused(good, kClumps, "different scenario");
  expectRefused("not a checkpoint at all, just text that is long enough", kSpheres, "bad magic");
}

TEST(CheckpointRestart, CrashBeforeRenameKeepsThePreviousCheckpoint) {
  const std::string dir = ::testing::TempDir() + "grist_ck_crash";
  grist::Simulation sim(grist::parseScenario(kSpheres, "ck.yaml"), {dir, 1, false, true});
  sim.setup();
  for (int k = 0; k < 20; ++k) sim.step();
  const std::string first = sim.writeCheckpoint();
  for (int k = 0; k < 20; ++k) sim.step();
  grist::atomicWriteCrashHook() = true;
  EXPECT_THROW(sim.writeCheckpoint(), grist::Error);
  grist::atomicWriteCrashHook() = false;
  // The newest valid checkpoint is still the first, and it loads.
  EXPECT_EQ(sim.newestCheckpoint(), first);
  grist::Simulation again(grist::parseScenario(kSpheres, "ck.yaml"), {dir, 1, false, false});
  again.restoreCheckpoint(first);
  EXPECT_EQ(again.steps(), 20);
}

TEST(CheckpointRestart, OlderFormatVersionIsRefusedNamingBothVersions) {
  auto sim = make(kSpheres);
  sim.setup();
  std::string older = sim.checkpointBytes();
  const std::uint32_t one = 1;  // version 1: raw struct copies, text-hash match (before explicit fields)
  std::memcpy(older.data() + 8, &one, 4);
  auto fresh = make(kSpheres);
  try {
    fresh.restoreCheckpointBytes(older, "old.grist");
    ADD_FAILURE() << "a version 1 checkpoint was accepted";
  } catch (const grist::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("format version 1"), std::string::npos) << m;
    EXPECT_NE(m.find(fmt::format("version {}", grist::kCheckpointVersion)), std::string::npos) << m;
    EXPECT_NE(m.find("old.grist"), std::string::npos) << m;
  }
}
