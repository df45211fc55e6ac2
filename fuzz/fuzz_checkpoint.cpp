// libFuzzer target over the checkpoint reader (docs/fuzzing.md). The input
// is a checkpoint payload: checkpoint_case.hpp wraps it in a header with the
// right magic, version, scenario hash, length and checksum, so the fuzzer
// reaches the payload parser past the checksum, which catches any random
// damage (a crafted or buggy writer's file is what this covers). The first
// byte picks one of four scenarios: spheres against every kind of wall (a
// mesh, moving, driven, conveyor) with rate insertion and output series;
// multi-sphere grains with a force-driven wall; bonded-sphere grains whose
// bonds break on a floor; or Tavares grains that break on a floor.
//
// Any input must either restore a state that then runs three steps (or stops
// them with the blow-up check's grist::RunError), or throw grist::Error
// naming the checkpoint. Anything else (a crash, a sanitizer report, a hang,
// unbounded memory, another exception type) is a finding.
//
// GRIST_FUZZ_WRITE_SEEDS=DIR: write valid payloads (every scenario, after
// 0, 7 and 40 steps) to DIR and exit, to seed the corpus.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "checkpoint_case.hpp"

namespace {

void writeSeeds(const std::string& dir) {
  using namespace grist::fuzz;
  int file = 0;
  for (int k = 0; k < kScenarios; ++k)
    for (int steps : {0, 7, 40}) {
      grist::Simulation sim(scenario(k), quiet());
      sim.setup();
      for (int n = 0; n < steps; ++n) sim.step();
      const std::string bytes = sim.checkpointBytes();
      std::ofstream out(dir + "/seed_" + std::to_string(file++), std::ios::binary);
      out.put(static_cast<char>(k));
      out.write(bytes.data() + kHeader, static_cast<std::streamsize>(bytes.size() - kHeader));
    }
  std::fprintf(stderr, "wrote %d seeds to %s\n", file, dir.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("GRIST_FUZZ_WRITE_SEEDS")) {
    writeSeeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    grist::fuzz::restoreAndRun(data, size);
  } catch (const grist::Error& e) {
    const std::string msg = e.what();
    if (msg.find("fuzz.grist") == std::string::npos) {
      std::fprintf(stderr, "grist::Error without the checkpoint's name: %s\n", msg.c_str());
      std::abort();
    }
  }
  return 0;
}
