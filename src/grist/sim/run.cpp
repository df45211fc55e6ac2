// Simulation::run: open the output folder, then the stage runner with its
// output scheduler, then the results builder's results.json.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "grist/io/atomic_file.hpp"
#include "grist/measure/measurement_set.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/output_scheduler.hpp"
#include "grist/sim/output_writer.hpp"
#include "grist/sim/results_builder.hpp"
#include "grist/sim/run_record.hpp"
#include "grist/sim/simulation.hpp"
#include "grist/sim/stage_runner.hpp"

namespace grist {

std::string Simulation::run() {
  const auto wall0 = std::chrono::steady_clock::now();
  setup();
  const long long firstStep = steps_;
  for (const auto& w : derived_.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const std::string dir = outputDirectory();
  if (options_.writeOutput && !output_) {
    output_ = std::make_unique<OutputWriter>(*this, dir, resumeOutput_.get());
    resumeOutput_.reset();
    writeRunRecord(dir, *this, options_);
  }
  measurements_->attach(output_.get());
  if (steps_ == 0) measurements_->begin();  // a resume restored their record instead
  OutputScheduler output(*this, output_.get());
  output.start();
  StageRunner(*this, output, options_.progress).runAll();
  output.finish();

  RunSegment segment;
  segment.firstStep = firstStep;
  segment.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const nlohmann::json results = buildResults(*this, segment);
  measurements_->attach(nullptr);
  if (output_) {
    output_->flush(true);
    if (breakage_) writeFileAtomic(std::filesystem::path(dir) / "breakage_events.csv", breakage_->eventsCsv());
    writeFileAtomic(std::filesystem::path(dir) / "results.json", results.dump(2) + "\n");
    output_->releaseLock();
  }
  lastResults_ = results.dump();
  return dir;
}

}  // namespace grist
