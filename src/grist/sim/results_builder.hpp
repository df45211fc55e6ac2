// results.json of a completed run (docs/output.md): the run's totals, the
// stages, energies, measurements, walls and the performance of this run
// segment (a resumed run counts only the steps it computed itself).
#pragma once
#include <nlohmann/json.hpp>

namespace grist {

class Simulation;

/// What this process computed: from `firstStep` (0, or the checkpoint's step
/// on a resume) to now, in `wallSeconds` of wall-clock time.
struct RunSegment {
  long long firstStep = 0;
  double wallSeconds = 0;
};

nlohmann::json buildResults(Simulation& sim, const RunSegment& segment);

}  // namespace grist
