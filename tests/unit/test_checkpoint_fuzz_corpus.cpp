// The checkpoint reader under fuzzing (fuzz/fuzz_checkpoint.cpp,
// docs/fuzzing.md): every kept fuzzer input (tests/fuzz_corpus_checkpoint/)
// either restores a state that runs, or is refused with a grist::Error naming
// the checkpoint; and payloads with a valid checksum but values grist cannot
// have written are refused with what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "checkpoint_case.hpp"

namespace fs = std::filesystem;
using namespace grist::fuzz;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A valid payload of the spheres scenario after some steps.
std::string validPayload(grist::Simulation& sim) {
  sim.setup();
  for (int n = 0; n < 7; ++n) sim.step();
  return sim.checkpointBytes().substr(kHeader);
}

template <class T>
void put(std::string& payload, std::size_t offset, T v) {
  std::memcpy(payload.data() + offset, &v, sizeof(T));
}

// The payload (with a matching header) must be refused, naming every fragment.
void expectRefused(const std::string& payload, const std::vector<std::string>& fragments) {
  grist::Simulation sim(scenario(0), quiet());
  try {
    sim.restoreCheckpointBytes(withHeader(scenario(0), payload), "fuzz.grist");
    FAIL() << "accepted";
  } catch (const grist::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("fuzz.grist"), std::string::npos) << m;
    for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "no '" << f << "' in: " << m;
  }
}

}  // namespace

TEST(CheckpointFuzzCorpus, EveryInputRestoresOrIsRefusedWithAGristError) {
  fs::current_path(GRIST_SOURCE_DIR);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator("tests/fuzz_corpus_checkpoint"))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 10u);
  std::size_t restored = 0, refused = 0;
  for (const auto& f : files) {
    const std::string bytes = readFile(f);
    try {
      restoreAndRun(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++restored;
    } catch (const grist::Error& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("fuzz.grist"), std::string::npos) << f << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": an exception other than grist::Error: " << e.what();
    }
  }
  EXPECT_GT(restored, 0u);
  EXPECT_GT(refused, 0u);
  std::cout << files.size() << " inputs: " << restored << " restored and ran, " << refused << " refused\n";
}

TEST(CheckpointFuzzCorpus, ValidChecksumButImpossibleValuesAreRefused) {
  fs::current_path(GRIST_SOURCE_DIR);
  grist::Simulation sim(scenario(0), quiet());
  const std::string good = validPayload(sim);
  const std::size_t n = sim.particles().size();
  ASSERT_GT(n, 0u);
  {  // the unchanged payload restores
    grist::Simulation again(scenario(0), quiet());
    EXPECT_NO_THROW(again.restoreCheckpointBytes(withHeader(scenario(0), good), "fuzz.grist"));
  }
  // Payload layout (docs/checkpoint.md): the scenario description (u64
  // length + bytes), then time, steps, dt, rebuilds, removed, next id,
  // removed mass, kinetic energy (8 x 8 bytes), then the particle arrays, each as a u64
  // count and its values: id (8 B), template (4 B), material (4 B), radius.
  std::uint64_t described = 0;
  std::memcpy(&described, good.data(), 8);
  const std::size_t state = 8 + described;
  std::string p = good;
  put(p, state, std::numeric_limits<double>::quiet_NaN());
  expectRefused(p, {"a clock or counter out of range"});
  p = good;
  put(p, state + 16, 2 * sim.dt());
  expectRefused(p, {"a time step of", "where the scenario gives"});
  const std::size_t radius0 = state + 64 + (8 + 8 * n) + (8 + 4 * n) + (8 + 4 * n) + 8;
  p = good;
  put(p, radius0, 1.0);
  expectRefused(p, {"sphere 0: radius 1 m outside"});
  p = good;
  put(p, radius0, -1.0e-3);
  expectRefused(p, {"sphere 0: radius"});
}

TEST(CheckpointFuzzCorpus, ImpossibleBondsAreRefused) {
  // The bonded scenario after some steps; its first bond's record
  // (sim/bond_store.cpp, BondStore::save: ids a, b, template, broken,
  // excluded, reference length, radius, ...) found by its bytes.
  fs::current_path(GRIST_SOURCE_DIR);
  const grist::Scenario& sc = scenario(2);
  grist::Simulation sim(sc, quiet());
  sim.setup();
  for (int n = 0; n < 7; ++n) sim.step();
  const std::string good = sim.checkpointBytes().substr(kHeader);
  ASSERT_FALSE(sim.bonds().empty());
  const grist::Bond& b0 = sim.bonds().bonds[0];
  grist::BinaryWriter w;
  w.pod(b0.a);
  w.pod(b0.b);
  w.pod(b0.templateId);
  w.pod(b0.broken);
  w.pod(b0.excluded);
  w.pod(b0.length0);
  w.pod(b0.radius);
  const std::size_t at = good.find(w.bytes());
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(good.find(w.bytes(), at + 1), std::string::npos);
  auto refused = [&](const std::string& payload, const std::string& fragment) {
    grist::Simulation again(sc, quiet());
    try {
      again.restoreCheckpointBytes(withHeader(sc, payload), "fuzz.grist");
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const grist::Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("fuzz.grist"), std::string::npos) << m;
      EXPECT_NE(m.find(fragment), std::string::npos) << m;
    }
  };
  {  // unchanged: restores
    grist::Simulation again(sc, quiet());
    EXPECT_NO_THROW(again.restoreCheckpointBytes(withHeader(sc, good), "fuzz.grist"));
  }
  std::string p = good;
  put<std::int64_t>(p, at + 8, 1000000);  // an id beyond the next particle id
  refused(p, "a bond out of range");
  p = good;
  put<std::int64_t>(p, at + 8, b0.a);  // a bond of a sphere to itself
  refused(p, "a bond out of range");
  p = good;
  put<std::uint8_t>(p, at + 20, 2);  // a broken flag other than 0 or 1
  refused(p, "a bond out of range");
  p = good;
  put<double>(p, at + 30, -1.0e-3);  // a negative bond radius
  refused(p, "a bond out of range");
  p = good;
  // Flags that are consistent but disagree with the broken count.
  put<std::uint8_t>(p, at + 20, b0.broken ? 0 : 1);
  put<std::uint8_t>(p, at + 21, 0);
  refused(p, "broken bonds where the count says");
}

TEST(CheckpointFuzzCorpus, ImpossibleBreakageStatesAreRefused) {
  // The breaking scenario after its grains broke (fragments relaxing); the
  // breakage state is one JSON text at the end of the payload
  // (sim/breakage_process.cpp, BreakageProcess::save), edited in place with
  // texts of the same length so the payload's lengths still hold.
  fs::current_path(GRIST_SOURCE_DIR);
  const grist::Scenario& sc = scenario(3);
  grist::Simulation sim(sc, quiet());
  sim.setup();
  for (int n = 0; n < 40; ++n) sim.step();
  const std::string good = sim.checkpointBytes().substr(kHeader);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& fragment) {
    ASSERT_EQ(from.size(), to.size());
    const std::size_t at = good.rfind(from);
    ASSERT_NE(at, std::string::npos) << from;
    std::string p = good;
    p.replace(at, from.size(), to);
    grist::Simulation fresh(sc, quiet());
    try {
      fresh.restoreCheckpointBytes(withHeader(sc, p), "fuzz.grist");
      ADD_FAILURE() << "accepted " << to;
    } catch (const grist::Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("fuzz.grist"), std::string::npos) << m;
      EXPECT_NE(m.find(fragment), std::string::npos) << "no '" << fragment << "' in: " << m;
    }
  };
  refused("\"units\"", "\"unitz\"", "a breakage state with missing or mistyped fields");
  refused("\"relaxing\":[[", "\"relaxing\":{[", "a breakage state that is not JSON");
  grist::Simulation again(sc, quiet());
  EXPECT_NO_THROW(again.restoreCheckpointBytes(withHeader(sc, good), "fuzz.grist")) << "the unchanged payload restores";
}
