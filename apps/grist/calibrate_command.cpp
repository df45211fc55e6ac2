#include "calibrate_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "grist/calibrate/mpi_executor.hpp"
#include "grist/calibrate/run_executor.hpp"
#include "grist/calibrate/study_analysis.hpp"
#include "grist/calibrate/study_methods.hpp"
#include "grist/calibrate/study_runner.hpp"
#include "grist/calibrate/study_spec.hpp"
#include "grist/calibrate/study_store.hpp"
#include "grist/core/error.hpp"
#include "grist/core/thread_policy.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/simulation.hpp"
#include "plot_command.hpp"
#include "repeat_command.hpp"

namespace grist {

namespace fs = std::filesystem;

namespace {

/// `--check`: what `grist check` does to one scenario, done to every point's
/// scenario the study will run (a design's points; an optimiser's or
/// sampler's two corners, every parameter at its minimum and every one at
/// its maximum, since its points are chosen as the runs come back). loadStudy
/// has parsed them already; the derived numbers (time step, domain, cells)
/// are what a `grist run` computes next, so a point refused there is refused
/// here too. Writes no folder, starts no run.
int checkStudy(const calibrate::StudySpec& spec) {
  using namespace grist::calibrate;
  const bool design = spec.method.isDesign();
  std::vector<UnitPoint> check = design ? spec.designPoints() : std::vector<UnitPoint>{};
  if (!design) {
    check.emplace_back(spec.parameters.size(), 0.0);
    check.emplace_back(spec.parameters.size(), 1.0);
  }
  for (std::size_t p = 0; p < check.size(); ++p) {
    const std::vector<double> v = spec.values(check[p]);
    try {
      (void)Simulation::derive(parseScenario(spec.scenarioText(v), spec.baseFile));
    } catch (const Error& e) {
      std::string at;
      for (std::size_t i = 0; i < v.size(); ++i) at += fmt::format("{}{} = {}", i ? ", " : "", spec.parameters[i].path, v[i]);
      throw Error(SourceLocation{spec.file, 0, "parameters"}, "parameter ranges the base scenario accepts",
                  fmt::format("at point {} ({}) the scenario is refused: {}", p, at, e.what()));
    }
  }
  if (design) {
    std::printf("study ok: %s, %zu points x %d repeats = %zu runs\n", spec.method.type.c_str(), check.size(), spec.repeats,
                check.size() * static_cast<std::size_t>(spec.repeats));
  } else {
    // optimise: max_runs counts evaluations, each of `repeats` runs
    // (docs/calibrate_methods.md); bayesian: max_points likewise.
    const int evaluations = spec.method.type == "optimise" ? spec.method.maxRuns : spec.method.maxPoints;
    std::printf("study ok: %s, at most %d points x %d repeats = %d runs (scenarios checked at the corners of the box)\n",
                spec.method.type.c_str(), evaluations, spec.repeats, evaluations * spec.repeats);
  }
  return 0;
}

}  // namespace

int runCalibrate(const CalibrateRequest& r) {
  using namespace grist::calibrate;
  // Under mpirun every rank but 0 only runs what rank 0 sends; it reads no
  // study (its machine may not have the file). MPI_Init comes first, so a
  // bad option on rank 0 still lets the workers go (~MpiSession).
#if GRIST_HAVE_MPI
  std::optional<MpiSession> mpi;
  if (launchedByMpirun()) {
    mpi.emplace();
    if (mpi->rank() != 0) return runMpiWorker(r.argv0);
  }
#else
  if (const char* n = std::getenv("OMPI_COMM_WORLD_SIZE"); n && std::atoi(n) > 1)
    throw Error(SourceLocation{"command line", 0, "mpirun"}, "a grist built with MPI (libopenmpi-dev, scripts/setup.sh)",
                fmt::format("this grist has no MPI and mpirun started {} of it", n));
#endif
  int jobs = 1;
  if (r.jobs) jobs = static_cast<int>(parseWhole(*r.jobs, "--jobs", 1, 1000000, "a whole number of processes, 1 or more"));
  const std::string threads = r.threads ? std::to_string(parseThreadCount(*r.threads)) : std::string("1");
  const StudySpec spec = loadStudy(r.file);
  if (r.check) return checkStudy(spec);
  const fs::path dir = !r.out.empty()          ? fs::path(r.out)
                       : !spec.output.empty()  ? fs::path(spec.output)
                                               : fs::path("out") / fs::path(spec.file).stem();
  StudyStore store(dir, spec, r.resume);
  fs::remove(dir / "calibration.json");  // an old analysis must not outlive an unfinished study
  fs::remove(dir / "response_surfaces.csv");
  fs::remove_all(dir / "plots");  // nor its figures
  std::unique_ptr<RunExecutor> executor;
#if GRIST_HAVE_MPI
  if (mpi && mpi->size() > 1) executor = std::make_unique<MpiRunExecutor>(*mpi, threads);
#endif
  if (!executor) executor = std::make_unique<LocalRunExecutor>(jobs, threads, r.argv0);
  StudyRunner runner(spec, store, *executor, r.quiet);
  std::vector<UnitPoint> points;
  std::vector<std::vector<double>> measured;
  nlohmann::json section;
  if (spec.method.isDesign()) {
    points = spec.designPoints();
    if (!r.quiet)
      std::fprintf(stderr, "calibrate: %s, %zu points x %d repeats = %zu runs, %d at a time, into %s\n",
                   spec.method.type.c_str(), points.size(), spec.repeats, points.size() * spec.repeats, executor->parallel(),
                   dir.string().c_str());
    measured = runner.measure(points);
  } else {
    if (!r.quiet)
      std::fprintf(stderr, "calibrate: %s, %d repeats a point, %d at a time, into %s\n", spec.method.type.c_str(),
                   spec.repeats, executor->parallel(), dir.string().c_str());
    MethodOutcome m = spec.method.type == "optimise" ? runOptimiseMethod(spec, runner) : runBayesianMethod(spec, runner);
    points = std::move(m.points);
    measured = std::move(m.measured);
    section = std::move(m.section);
  }
  StudyResults res = analyseStudy(spec, points, measured);
  if (!section.is_null()) res.calibration[spec.method.type] = section;
  writeFileAtomic(dir / "response_surfaces.csv", res.surfacesCsv);
  writeFileAtomic(dir / "calibration.json", res.calibration.dump(2) + "\n");
  std::printf("finished: %d runs (%d from an earlier call), %zu points; results in %s\n",
              runner.runsStarted() + runner.runsReused(), runner.runsReused(), points.size(),
              (dir / "calibration.json").string().c_str());
  const auto& best = res.calibration["best_point"];
  if (best.is_object()) std::printf("best point: %d, objective %s\n", best["point"].get<int>(), best["objective"].dump().c_str());
  if (spec.plots) plotAfterRun(dir.string());  // a failure warns; the study's results stand, exit 0
  return 0;
}

}  // namespace grist
