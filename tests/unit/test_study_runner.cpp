// The study runner records every run it is given back (study_runner.hpp):
// a run that fails inside a study (a blow-up, a bad sample) is stored as
// `failed` with its reason (grist's last "error:" or "run failed:" line)
// and no values, and the study goes on with the others; a finished run
// gets its targets, the base scenario's other measurements and its wall
// time. The executor here is a stand-in that writes what `grist run` would,
// so the test needs no child processes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "grist/calibrate/run_executor.hpp"
#include "grist/calibrate/study_runner.hpp"
#include "grist/calibrate/study_spec.hpp"
#include "grist/calibrate/study_store.hpp"

using namespace grist;
using namespace grist::calibrate;
namespace fs = std::filesystem;

namespace {

/// Run k succeeds with bounce = 0.1 k + 0.3 unless k is odd: then it blows up.
class StandIn final : public RunExecutor {
 public:
  int parallel() const override { return 1; }
  bool execute(const std::vector<RunRequest>& runs,
               const std::function<bool(std::size_t, const RunOutcome&)>& onDone) override {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      RunOutcome o;
      o.seconds = 0.25 + k;
      if (k % 2 == 1) {
        std::ofstream(runs[k].folder / "console.log")
            << "[drop] t = 0.01 s\nrun failed: particle 0 moved 3 radii in one step at t = 0.012 s (blow-up)\n";
        o.description = "exit code 3";
      } else {
        std::ofstream(runs[k].folder / "results.json")
            << "{\"measurements\": {\"bounce\": {\"value\": " << 0.1 * static_cast<double>(k) + 0.3 << "}}}";
        o.ok = true;
      }
      if (!onDone(k, o)) break;
    }
    return false;
  }
};

}  // namespace

TEST(StudyRunner, FailedRunIsRecordedWithItsReasonAndTheStudyGoesOn) {
  const StudySpec spec = loadStudy(GRIST_SOURCE_DIR "/examples/studies/restitution_study.yaml");
  const fs::path dir = fs::temp_directory_path() / fs::path("grist_study_runner_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    StudyStore store(dir, spec, false);
    StandIn exec;
    StudyRunner runner(spec, store, exec, true);
    const auto m = runner.measure({{0.0}, {0.25}, {0.5}});
    ASSERT_EQ(m.size(), 3u);
    EXPECT_DOUBLE_EQ(m[0][0], 0.3);
    EXPECT_TRUE(std::isnan(m[1][0])) << "the failed point has no value";
    EXPECT_DOUBLE_EQ(m[2][0], 0.5);
    const auto recs = store.records();
    ASSERT_EQ(recs.size(), 3u);
    EXPECT_EQ(recs[0].status, "ok");
    EXPECT_EQ(recs[0].reason, "");
    EXPECT_DOUBLE_EQ(recs[0].wallSeconds, 0.25);
    EXPECT_EQ(recs[1].status, "failed");
    EXPECT_EQ(recs[1].reason, "exit code 3: run failed: particle 0 moved 3 radii in one step at t = 0.012 s (blow-up)");
    // runs.csv reads back the same records, reason and wall time included.
    std::ifstream in(dir / "runs.csv");
    std::stringstream ss;
    ss << in.rdbuf();
    const auto back = StudyStore::parseCsv(spec, ss.str(), "runs.csv");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[1].reason, recs[1].reason);
    EXPECT_EQ(back[1].status, "failed");
    EXPECT_DOUBLE_EQ(back[2].wallSeconds, 2.25);
    EXPECT_DOUBLE_EQ(back[2].measured[0], 0.5);
  }
  fs::remove_all(dir);
}
