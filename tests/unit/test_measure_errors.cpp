// Bad `measure:` entries (docs/scenario.md, "Errors and exit codes"): each
// case changes a valid scenario in one place and requires a grist::Error that
// names the file, the line of the offending key, its dotted path, and says
// what was expected and what was found (with a did-you-mean where a name is
// near a known one). The line is looked up in the changed text, not written
// down, so the test checks the parser's line bookkeeping.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/scenario/scenario.hpp"
#include "scenario_text.hpp"

using namespace grist;

namespace {

const std::string kFile = "bad_measure.yaml";

// Two stages (0.01 s each: the run's planned end is 0.02 s), a static box, a
// static cylinder (the drum) and a moving lid; 10 planned particles (ids 0-9).
const std::string kBase = R"(simulation: {name: measures, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.04], material: glass}
  drum: {type: cylinder, radius: 0.05, length: 0.06, base: [0.01, 0.01, -0.01], material: glass}
  lid: {type: plane, point: [0, 0, 0.04], normal: [0, 0, -1], material: glass,
        motion: {type: translate, velocity: [0, 0, -0.01]}}
insert:
  - {particles: bead, count: 10, region: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.03]}}
stages:
  - {name: settle, duration: 0.01}
  - {name: press, duration: 0.01}
measure:
  - {type: discharge, name: out, plane: {point: [0, 0, 0.001], normal: [0, 0, -1]}, from_stage: press,
     fractions: [0.2, 0.8]}
  - {type: force_displacement, name: fd, wall: lid, particles: [3]}
  - {type: sliding_angle, name: slide, wall: lid}
  - {type: repose_angle, name: heap, at: settle, fit_band: [0.3, 0.7]}
  - {type: dynamic_repose_angle, name: dyn, drum: drum, window: [0.005, 0.015]}
)";

// The base with the single occurrence of `from` replaced by `to`.
std::string mutate(const std::string& from, const std::string& to) { return test::replaceOnce(kBase, from, to); }
using test::lineOf;
using test::occurrences;

// Replace `from` by `to`; parseScenario must throw at the line of `to` (or of
// `at` when given), naming `key`, with every fragment in the message.
void expectError(const std::string& from, const std::string& to, const std::string& key,
                 const std::vector<std::string>& fragments, const std::string& at = "") {
  const std::string text = mutate(from, to);
  const int line = lineOf(text, at.empty() ? to : at);
  test::expectParseError(text, kFile, line, key, fragments, " for '" + to + "'");
}

}  // namespace

TEST(MeasureErrors, ValidBaseParses) {
  const Scenario s = parseScenario(kBase, kFile);
  ASSERT_EQ(s.measures.size(), 5u);
  EXPECT_EQ(s.measures[0].fromStage, "press");
  EXPECT_EQ(s.measures[1].particleIds, std::vector<long long>{3});
  EXPECT_EQ(s.measures[3].at, "settle");
  EXPECT_EQ(s.measures[4].drumWall, "drum");
}

TEST(MeasureErrors, AtNamesAMissingStage) {
  expectError("at: settle", "at: setle", "measure[3].at", {"'setle'", "'settle', 'press'", "did you mean 'settle'?"});
}

TEST(MeasureErrors, FromStageNamesAMissingStage) {
  expectError("from_stage: press", "from_stage: pres", "measure[0].from_stage", {"'pres'", "did you mean 'press'?"});
}

TEST(MeasureErrors, WallNamesAMissingWall) {
  expectError("wall: lid, particles", "wall: lud, particles", "measure[1].wall",
              {"the piston", "'bin', 'drum', 'lid'", "'lud'", "did you mean 'lid'?"});
}

TEST(MeasureErrors, LoadCellNamesAMissingWall) {
  expectError("wall: lid, particles", "wall: lid, load_cell: bn, particles", "measure[1].load_cell",
              {"the load cell", "'bin', 'drum', 'lid'", "'bn'", "did you mean 'bin'?"});
  // Where the key belongs: force_displacement only.
  expectError("name: slide, wall: lid", "name: slide, wall: lid, load_cell: bin", "measure[2].load_cell", {"load_cell"});
}

TEST(MeasureErrors, WallThatDoesNotMove) {
  expectError("name: slide, wall: lid", "name: slide, wall: bin", "measure[2].wall", {"tilts", "'bin', which does not move"});
  expectError("wall: lid, particles", "wall: drum, particles", "measure[1].wall", {"moves", "'drum', which does not move"});
}

TEST(MeasureErrors, WindowAfterThePlannedEnd) {
  expectError("window: [0.005, 0.015]", "window: [0.03, 0.04]", "measure[4].window",
              {"planned end (0.02 s)", "a start at 0.03 s"});
}

TEST(MeasureErrors, WindowEndingAfterThePlannedEnd) {
  // Starts inside the run, ends after it: the mean would cover less than the window says.
  expectError("window: [0.005, 0.015]", "window: [0.005, 0.03]", "measure[4].window",
              {"ends by the run's planned end (0.02 s)", "an end at 0.03 s"});
}

TEST(MeasureErrors, IntervalLongerThanTheRunNamesItsKey) {
  expectError("name: heap, at: settle,", "name: heap, at: settle, interval: 0.5,", "measure[3].interval",
              {"no longer than the run (0.02 s)", "interval 0.5 s"});
}

TEST(MeasureErrors, FractionsOutOfOrder) {
  expectError("fractions: [0.2, 0.8]", "fractions: [0.8, 0.2]", "measure[0].fractions",
              {"0 <= lower < upper <= 1", "a list of 2"});
}

TEST(MeasureErrors, FitBandOutOfOrder) {
  expectError("fit_band: [0.3, 0.7]", "fit_band: [0.8, 0.2]", "measure[3].fit_band", {"0 <= lower < upper <= 1"});
}

TEST(MeasureErrors, ParticleIdBeyondThePlannedCount) {
  expectError("particles: [3]", "particles: [10]", "measure[1].particles", {"ids from 0 to 9", "found 10"});
}

TEST(MeasureErrors, ParticleIdBeyondARateInsertionsTotal) {
  // A second insertion, by rate with a total of 5: ids 0-14 are planned.
  const std::string withRate = test::replaceOnce(
      kBase, "stages:\n",
      "  - {particles: bead, rate: {particles_per_second: 1000}, count: 5,\n"
      "     region: {type: box, min: [0, 0, 0.03], max: [0.02, 0.02, 0.04]}}\nstages:\n");
  EXPECT_NO_THROW(parseScenario(test::replaceOnce(withRate, "particles: [3]", "particles: [14]"), kFile));
  const std::string text = test::replaceOnce(withRate, "particles: [3]", "particles: [15]");
  test::expectParseError(text, kFile, lineOf(text, "particles: [15]"), "measure[1].particles",
                         {"ids from 0 to 14", "found 15"}, " for a rate insertion's total");
  // Without a total the count is open: no id is refused.
  const std::string open = test::replaceOnce(withRate, "count: 5,", "");
  EXPECT_NO_THROW(parseScenario(test::replaceOnce(open, "particles: [3]", "particles: [100]"), kFile));
}

TEST(MeasureErrors, DrumThatIsNotACylinder) {
  expectError("drum: drum", "drum: bin", "measure[4].drum", {"a cylinder wall", "'bin', a box wall"});
  expectError("drum: drum", "drum: drums", "measure[4].drum", {"'drums'", "did you mean 'drum'?"});
}

TEST(MeasureErrors, KeyOfAnotherType) {
  // half_planes belongs to repose_angle: on a discharge it is an unknown key.
  expectError("from_stage: press,", "from_stage: press, half_planes: 8,", "measure[0].half_planes",
              {"unknown key 'half_planes'"});
  // wall belongs to sliding_angle and force_displacement, not to a repose angle.
  expectError("at: settle,", "at: settle, wall: lid,", "measure[3].wall", {"unknown key 'wall'"});
}
