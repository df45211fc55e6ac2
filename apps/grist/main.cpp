// grist command line: run a scenario, or check it and print derived numbers.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"
#include "grist/core/memory_policy.hpp"
#include "grist/core/thread_policy.hpp"
#include "grist/scenario/plausibility.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/run_record.hpp"
#include "grist/sim/simulation.hpp"
#include "repeat_command.hpp"
#include "plot_command.hpp"
#include "fit_command.hpp"
#include "calibrate_command.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitRunFailed = 3;
constexpr int kExitInterrupted = 130;

/// A breakable template's model and the energies at its smallest and largest
/// particle (docs/physics.md, "Breakage by replacement"), so a user sees
/// what breaks a grain before the run.
void printBreakage(const grist::ParticleTemplate& t) {
  if (!t.breakage || t.fragment) return;
  const grist::BreakageSpec& b = *t.breakage;
  const double lo = t.minEquivalentDiameter(), hi = t.maxEquivalentDiameter();
  if (b.model == grist::BreakageSpec::Model::Tavares)
    fmt::print("                breakage: Tavares, e50 {:.4g} J/kg at {:.4g} m to {:.4g} J/kg at {:.4g} m, sigma {}\n",
               grist::medianFractureEnergy(b.tavares, lo), lo, grist::medianFractureEnergy(b.tavares, hi), hi,
               b.tavares.sigma);
  else
    fmt::print("                breakage: Ab-T10, minimum specific energy {:.4g} J/kg at {:.4g} m to {:.4g} J/kg at "
               "{:.4g} m\n",
               grist::minimumSpecificEnergy(b.abT10, lo), lo, grist::minimumSpecificEnergy(b.abT10, hi), hi);
  fmt::print("                fragments: {} down to {:.4g} m (template {}), t10 at most {:.3g}\n",
             b.distribution == grist::BreakageSpec::Distribution::GaudinSchumann ? "Gaudin-Schumann" : "incomplete beta",
             b.minimumSize, t.name + ".fragments", b.abT10.t10_max);
}

int check(const std::string& file) {
  const grist::Scenario s = grist::loadScenario(file);
  const grist::DerivedNumbers d = grist::Simulation::derive(s);
  fmt::print("scenario        {} ({})\n", s.name, file);
  fmt::print("materials       {}\n", s.materials.size());
  fmt::print("contact model   {}\n", grist::describeContactModel(s.contactModel));
  for (std::size_t k = 0; k < s.interactions.size(); ++k)
    if (k < s.interactionModels.size() && !s.interactionModels[k].empty())
      fmt::print("  pair [{}, {}]  {}\n", s.materials[s.interactions[k].a].name, s.materials[s.interactions[k].b].name,
                 grist::describeContactModel(s.interactionModels[k]));
  for (const auto& t : s.templates) {
    const grist::Material& m = s.materials[t.material];
    if (!t.isClump()) {
      fmt::print("template        {}: sphere, diameter {}, material {}\n", t.name, t.diameter.describe(), m.name);
      printBreakage(t);
      continue;
    }
    const auto& c = *t.clump;
    fmt::print("template        {}: multisphere, {} spheres ({}), size {}, material {}\n", t.name,
               c.shape.spheres.size(), c.shape.description, c.size.describe(), m.name);
    fmt::print("                mean grain volume {:.4g} m3, density {:.4g} kg/m3, mean mass {:.4g} kg\n",
               t.meanVolume(), t.density(m), t.meanVolume() * t.density(m));
    printBreakage(t);
    if (t.isBonded()) {
      // The bonds of one grain at its mean size (bond_layout.hpp).
      const double f = c.size.meanDiameter() / c.shape.referenceSize;
      std::vector<grist::Vec3> centres;
      std::vector<double> radii;
      for (const auto& e : c.shape.spheres) centres.push_back(e.centre * f), radii.push_back(e.radius * f);
      const auto& b = *t.bonds;
      fmt::print("                bonded: {} bonds per grain (gap {} m), bond radius {} x the smaller sphere, "
                 "k_n {:.4g} Pa/m, k_s {:.4g} Pa/m, strengths {:.4g} / {:.4g} Pa\n",
                 grist::bondPairs(centres, radii, b.radiusFraction, b.gap).size(), b.gap, b.radiusFraction,
                 b.params.normalStiffness, b.params.shearStiffness, b.params.tensileStrength, b.params.shearStrength);
    }
  }
  fmt::print("walls           {}\n", s.walls.size());
  for (const auto& m : s.measures)
    fmt::print("measure         {}: {}, taken at the end of {}{}\n", m.name, m.type,
               m.at.empty() ? std::string("the run") : "stage '" + m.at + "'",
               m.interval > 0 ? fmt::format(", every {} s into measurements/{}.csv", m.interval, m.name) : "");
  fmt::print("particles       {} planned ({:.4g} kg) at start, about {:.4g} over the run\n", d.plannedParticles,
             d.plannedMass, d.estimate.totalBodies);
  for (std::size_t k = 0; k < s.inserts.size(); ++k) {
    const grist::InsertSpec& in = s.inserts[k];
    const char* how = in.mode == grist::InsertSpec::Mode::Count      ? "count"
                      : in.mode == grist::InsertSpec::Mode::Mass     ? "mass"
                      : in.mode == grist::InsertSpec::Mode::Explicit ? "explicit"
                                                                     : "rate";
    fmt::print("  insert[{}]     {} of {}, from t = {:.4g} s: about {:.4g} particles\n", k, how,
               s.templates[in.particleTemplate].name, in.start, d.estimate.bodies[k]);
  }
  fmt::print("memory          about {:.0f} MiB estimated for {:.3g} spheres\n", d.estimatedMemory / 1048576.0,
             d.expectedSpheres);
  fmt::print("rayleigh step   {:.4g} s\n", d.rayleighTime);
  const bool byBond = d.bondTime > 0 && d.bondTime < d.rayleighTime;
  if (d.bondTime > 0) fmt::print("bond period     {:.4g} s (sqrt(m / (A max(k_n, 2.5 k_s))), lightest sphere)\n", d.bondTime);
  fmt::print("time step       {:.4g} s ({})\n", d.timestep,
             s.timestep.automatic
                 ? fmt::format("auto, {} x {}", s.timestep.value, byBond ? "bond period" : "Rayleigh")
                 : std::string("given"));
  fmt::print("collision time  {:.4g} s (Hertz, smallest pair at {:.3g} m/s) = {:.0f} steps\n", d.collisionTime,
             d.expectedSpeed, d.collisionTime / d.timestep);
  const double total = grist::plannedDuration(s);
  fmt::print("simulated time  up to {:.4g} s = {:.0f} steps\n", total, total / d.timestep);
  fmt::print("wall time       about {} on one thread ({:.3g} particle-steps at {:.2g} s each, measured by the "
             "settle benchmark, docs/performance.md)\n",
             grist::humanDuration(d.estimate.wallSeconds), d.estimate.sphereSteps, grist::kSecondsPerParticleStep);
  for (const auto& w : d.warnings) fmt::print("warning: {}\n", w);
  return 0;
}

/// The --profile table: seconds and share per phase, largest first.
void printPhases(const grist::PhaseTimer& ph) {
  std::vector<std::pair<double, const char*>> rows;
  for (std::size_t k = 0; k < grist::kPhaseNames.size(); ++k)
    rows.emplace_back(ph.seconds(static_cast<grist::Phase>(k)), grist::kPhaseNames[k]);
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const double total = ph.total();
  fmt::print("profile: {:.3f} s in the step loop\n", total);
  for (const auto& [t, name] : rows)
    if (t > 0) fmt::print("  {:<16} {:9.3f} s  {:5.1f} %\n", name, t, total > 0 ? 100 * t / total : 0.0);
}

int run(const std::string& file, const std::string& out, const std::optional<std::string>& threadsText, bool quiet,
        const std::string& restart, bool resume, const std::string& command,
        const std::optional<std::string>& seedText, bool profile) {
  const grist::ThreadChoice tc = grist::chooseThreads(threadsText ? grist::parseThreadCount(*threadsText) : 0);
  const std::optional<std::uint64_t> seed = seedText ? std::optional(grist::parseSeed(*seedText)) : std::nullopt;
  grist::Scenario s = grist::loadScenario(file);
  if (seed) s.seed = *seed;
  const bool plots = s.output.plots;
  if (!tc.warning.empty()) std::fprintf(stderr, "warning: %s\n", tc.warning.c_str());
  if (!quiet && !tc.note.empty()) std::fprintf(stderr, "threads: %s\n", tc.note.c_str());
  grist::RunOptions o;
  o.outputDirectory = out;
  o.threads = tc.threads;
  o.progress = !quiet;
  o.profile = profile;
  grist::Simulation sim(std::move(s), o);
  sim.setCommandLine(command);
  std::string from = restart;
  if (resume) {
    from = sim.newestCheckpoint();
    if (from.empty())
      throw grist::Error(grist::SourceLocation{file, 0, "--resume"},
                         "a checkpoint in " + sim.outputDirectory() + "/checkpoints", "none");
  }
  if (!from.empty()) {
    grist::checkResumedSeed(sim.outputDirectory(), sim.scenario().seed, seed.has_value());
    sim.restoreCheckpoint(from);
    const auto results = std::filesystem::path(sim.outputDirectory()) / "results.json";
    if (sim.finished() && std::filesystem::exists(results)) {
      // Every stage ended and the results are written: unless the scenario
      // was extended (a longer last stage, another stage), nothing to do.
      fmt::print("the run is finished (t = {:.6g} s, step {}); results in {}. Lengthen the last stage or add a "
                 "stage to continue it.\n",
                 sim.time(), sim.steps(), results.string());
      return 0;
    }
    fmt::print("restarting from {} at t = {:.6g} s (step {})\n", from, sim.time(), sim.steps());
    std::fflush(stdout);  // before the progress lines on stderr, also when both go to one file
  }
  grist::installStopHandlers();
  const std::string dir = sim.run();
  fmt::print("finished: t = {:.6g} s, {} steps, {} particles; results in {}\n", sim.time(), sim.steps(),
             sim.particles().size(), (std::filesystem::path(dir) / "results.json").string());
  if (profile) printPhases(sim.phases());
  if (plots) grist::plotAfterRun(dir);  // a failure warns; the results stand, exit 0
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  grist::ensurePassiveWaiting(argv);  // before libgomp's threads exist (grist/core/thread_policy.hpp)
  grist::returnLargeBlocksToTheSystem();
  CLI::App app{"grist: discrete element simulation of grains and bulk materials"};
  app.require_subcommand(1);
  std::string file, out, threads;
  bool quiet = false;
  CLI::App* runCmd = app.add_subcommand("run", "run a scenario");
  runCmd->add_option("file", file, "scenario YAML file")->required();
  runCmd->add_option("--out", out, "output folder (overrides output.directory)");
  // Checked by parseThreadCount (a plain message, exit 2), not by CLI11.
  runCmd->add_option("--threads", threads, "OpenMP threads (default: the cores not busy by the load average)");
  runCmd->add_flag("--quiet", quiet, "no progress line");
  bool profile = false;
  runCmd->add_flag("--profile", profile, "time the phases of the step loop (results.json performance.phases)");
  std::string restart;
  bool resume = false;
  auto* restartOpt = runCmd->add_option("--restart", restart, "continue from this checkpoint file");
  auto* resumeOpt = runCmd->add_flag("--resume", resume, "continue from the newest checkpoint in the output folder");
  resumeOpt->excludes(restartOpt);
  // Checked by runRepeats/parseSeed (plain messages, exit 2), not by CLI11.
  std::string seedText, repeatText, jobsText;
  runCmd->add_option("--seed", seedText, "random seed (overrides simulation.seed; --repeat derives the runs' from it)");
  auto* repeatOpt = runCmd->add_option("--repeat", repeatText, "run K times with derived seeds into DIR/repeat_kk");
  runCmd->add_option("--jobs", jobsText, "with --repeat: runs at a time, as processes (default 1)")->needs(repeatOpt);
  CLI::App* checkCmd = app.add_subcommand("check", "validate a scenario and print derived numbers");
  CLI::App* modelsCmd = app.add_subcommand("models", "list the contact models and their parameters");
  bool markdown = false;
  modelsCmd->add_flag("--markdown", markdown, "as the Markdown table of docs/physics.md");
  checkCmd->add_option("file", file, "scenario YAML file")->required();
  CLI::App* plotCmd = app.add_subcommand("plot", "draw PNG figures of an output folder into FOLDER/plots");
  plotCmd->add_option("folder", file, "output folder of a run (results.json) or of repeats (summary.json)")->required();
  CLI::App* fitCmd = app.add_subcommand("fit", "fit model parameters to lab tests (docs/fit.md)");
  fitCmd->require_subcommand(1);
  grist::FitBreakageRequest fb;
  double kp = 0, kst = 230e9, einf = 0, d0 = 0, phi = 0;
  CLI::App* fitBreak = fitCmd->add_subcommand("breakage", "compression tests to Tavares breakage parameters");
  fitBreak->add_option("tests", fb.file, "CSV: grain,mass,size[,moisture],energy|specific_energy|curve")->required();
  fitBreak->add_option("--out", fb.out, "output folder (default: <tests>_fit next to the CSV)");
  fitBreak->add_option("--drop-fraction", fb.dropFraction, "rupture: first drop below (1 - f) x the running peak")
      ->default_val(0.3);
  fitBreak->add_option("--classes", fb.classes, "size class edges in m, comma separated (default: one per size)");
  fitBreak->add_option("--k-p", kp, "particle stiffness k_p in Pa (default 0)");
  fitBreak->add_option("--k-st", kst, "steel stiffness k_st in Pa (default 230e9)");
  auto* einfOpt = fitBreak->add_option("--e-inf", einf, "fix e_inf (J/kg) in the e50 size model");
  auto* d0Opt = fitBreak->add_option("--d0", d0, "fix d0 (m) in the e50 size model");
  auto* phiOpt = fitBreak->add_option("--phi", phi, "fix phi in the e50 size model");
  std::string t10File, t10Out;
  CLI::App* fitT10 = fitCmd->add_subcommand("t10", "drop-weight t10 against specific energy: A and b");
  fitT10->add_option("tests", t10File, "CSV: energy,t10 (J/kg, fraction)")->required();
  fitT10->add_option("--out", t10Out, "output folder (default: <tests>_fit next to the CSV)");
  grist::CalibrateRequest cal;
  std::string calJobs, calThreads;
  CLI::App* calCmd = app.add_subcommand("calibrate", "run a calibration study over a base scenario (docs/calibrate.md)");
  calCmd->add_option("study", cal.file, "study YAML file")->required();
  calCmd->add_option("--out", cal.out, "study folder (overrides the study's output)");
  calCmd->add_option("--jobs", calJobs, "runs at a time, as processes (default 1)");
  calCmd->add_option("--threads", calThreads, "OpenMP threads of each run (default 1)");
  calCmd->add_flag("--resume", cal.resume, "continue the study in the folder, without redoing finished runs");
  calCmd->add_flag("--quiet", cal.quiet, "no progress lines");
  calCmd->add_flag("--check", cal.check, "validate the study and every point's scenario, print the number of runs, run nothing");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*checkCmd) return check(file);
    if (*calCmd) {
      if (calCmd->count("--out") > 0 && cal.out.empty())
        throw grist::Error(grist::SourceLocation{"command line", 0, "--out"}, "a folder name", "an empty string");
      if (calCmd->count("--jobs") > 0) cal.jobs = calJobs;
      if (calCmd->count("--threads") > 0) cal.threads = calThreads;
      cal.argv0 = argv[0];
      return grist::runCalibrate(cal);
    }
    if (*plotCmd) return grist::runPlotCommand(file);
    if (*fitT10) return grist::runFitT10(t10File, t10Out);
    if (*fitBreak) {
      fb.k_p = kp, fb.k_st = kst;
      if (*einfOpt) fb.e_inf = einf;
      if (*d0Opt) fb.d0 = d0;
      if (*phiOpt) fb.phi = phi;
      if (!(kp >= 0) || !(kst > 0))
        throw grist::Error(grist::SourceLocation{"command line", 0, "--k-p/--k-st"},
                           "stiffnesses k_p >= 0 and k_st > 0 in Pa", fmt::format("{} and {}", kp, kst));
      return grist::runFitBreakage(fb);
    }
    if (*modelsCmd) {
      fmt::print("{}", markdown ? grist::modelTableMarkdown() : grist::modelListText());
      return 0;
    }
    if (runCmd->count("--out") > 0 && out.empty())
      throw grist::Error(grist::SourceLocation{"command line", 0, "--out"}, "a folder name", "an empty string");
    const std::optional<std::string> threadsText =
        runCmd->count("--threads") > 0 ? std::optional<std::string>(threads) : std::nullopt;
    const auto given = [&](const char* name, const std::string& v) {
      return runCmd->count(name) > 0 ? std::optional<std::string>(v) : std::nullopt;
    };
    if (*repeatOpt)
      return grist::runRepeats({file, out, repeatText, given("--jobs", jobsText), given("--seed", seedText),
                                threadsText, quiet, *restartOpt || *resumeOpt, argv[0]});
    std::string command;
    for (int k = 0; k < argc; ++k) command += (k ? " " : "") + std::string(argv[k]);
    return run(file, out, threadsText, quiet, restart, resume, command, given("--seed", seedText), profile);
  } catch (const grist::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const grist::Interrupted& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitInterrupted;
  } catch (const grist::RunError& e) {
    std::fprintf(stderr, "run failed: %s\n", e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitRunFailed;
  }
}
