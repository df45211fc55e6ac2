// libFuzzer target over the scenario front end: YAML text -> parseScenario ->
// Simulation::derive (what `grist check` does, without printing).
//
// Any input must either give a scenario or throw grist::Error. Everything else
// is a finding: a crash or sanitizer report, a timeout or unbounded memory, an
// exception of another type (it escapes, so libFuzzer reports it), or a
// grist::Error whose message lacks the scenario file name and the "key '...'"
// part of the error format (docs/fuzzing.md).
//
// Build and run: docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "grist/core/error.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const grist::Scenario scenario = grist::parseScenario(text, "fuzz.yaml");
    (void)grist::Simulation::derive(scenario);
  } catch (const grist::Error& e) {
    const std::string msg = e.what();
    if (msg.find("fuzz.yaml") == std::string::npos || msg.find("key") == std::string::npos) {
      std::fprintf(stderr, "grist::Error without the file name or key: %s\n", msg.c_str());
      std::abort();
    }
  }
  return 0;
}
