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
#include "plot_command.hpp"
#include "repeat_command.hpp"

namespace grist {

namespace fs = std::filesystem;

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
