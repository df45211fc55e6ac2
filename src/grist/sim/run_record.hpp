// run.json: which run wrote an output folder (docs/output.md). Written when
// the run opens the folder: the scenario file and the hash of its text, the
// start time, the grist version and commit, the thread count and the command
// line. A resume keeps the record and adds an entry to its "resumes" list.
#pragma once
#include <cstdint>
#include <filesystem>

namespace grist {

class Simulation;
struct RunOptions;

void writeRunRecord(const std::filesystem::path& folder, const Simulation& sim, const RunOptions& options);

/// Before a resume into `folder`: the seed of this invocation (`--seed`, or
/// simulation.seed when `fromCommandLine` is false) must be the one the run
/// started with, as its run.json records it; a checkpoint does not hold the
/// seed and the scenario check sees only the file, not `--seed`. Throws
/// grist::Error (key --seed) when they differ; nothing when there is no run.json.
void checkResumedSeed(const std::filesystem::path& folder, std::uint64_t seed, bool fromCommandLine);

}  // namespace grist
