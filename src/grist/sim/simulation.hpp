// The Simulation owns the state of one run and advances it by the step loop
// of DESIGN.md: kick-drift, neighbour rebuild when needed, contact forces per
// pair, gather per particle with wall contacts and gravity, kick.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grist/contact/model_registry.hpp"
#include "grist/geometry/surface.hpp"
#include "grist/neighbor/cell_grid.hpp"
#include "grist/neighbor/neighbor_list.hpp"
#include "grist/particles/body_store.hpp"
#include "grist/particles/particle_store.hpp"
#include "grist/sim/bond_store.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/sim/force_loops.hpp"
#include "grist/sim/phase_timer.hpp"
#include "grist/sim/run_estimate.hpp"
#include "grist/sim/wall_state.hpp"

namespace grist {

class BinaryReader;
struct ScenarioDigest;

/// Checkpoint header (docs/checkpoint.md): magic 8, version 4, reserved 4,
/// scenario hash 8, payload length 8, payload checksum 8 bytes.
inline constexpr std::size_t kCheckpointHeaderBytes = 8 + 4 + 4 + 8 + 8 + 8;
/// The checkpoint format this grist writes and reads (docs/checkpoint.md).
inline constexpr std::uint32_t kCheckpointVersion = 4;  // 4: bonds (sim/bond_store.hpp), breakage (sim/breakage_process.hpp)


class BreakageProcess;
class Inserter;
class MeasurementSet;
class OutputWriter;
struct OutputProgress;
class StageRunner;
class OutputScheduler;

/// Candidate (particle, surface) contacts, CSR by particle, rebuilt with the
/// neighbour list and whenever a moving wall has moved by half the skin.
/// For a mesh wall each candidate is one triangle.
struct WallContactList {
  static constexpr std::uint32_t kNoTriangle = 0xffffffffu;
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> surface;
  std::vector<std::uint32_t> triangle;
  std::vector<ContactHistory> history;
  std::vector<Vec3> force;  ///< on the particle, this step
  std::vector<Vec3> point;  ///< contact point, this step (world frame)
  // The wall narrow phase's output, consumed by the force pass.
  std::vector<Vec3> normal;         ///< unit, from the wall towards the centre (world frame)
  std::vector<double> distance;     ///< centre to contact point along `normal`, m
  std::vector<std::uint8_t> active; ///< 1: in contact (or within adhesive reach) this step
  void resize(std::size_t n) {
    history.assign(n, ContactHistory{});
    force.assign(n, Vec3{});
    point.assign(n, Vec3{});
    normal.assign(n, Vec3{});
    distance.assign(n, 0.0);
    active.assign(n, 0);
  }
};

/// One contact of this step, for contact-force statistics and force-chain
/// pictures: the force on the first member (a sphere), the normal pointing
/// at it, and the two ends of its force line (sphere centres, or centre and
/// wall contact point).
struct ContactRecord {
  Vec3 point, normal, force;
  Vec3 from, to;
  bool wall = false;
};

struct RunOptions {
  std::string outputDirectory;  ///< overrides output.directory when not empty
  int threads = 0;              ///< 0 = OpenMP default
  bool progress = true;
  bool writeOutput = true;
  /// Fewest items for which a loop forks threads (grist/core/parallel.hpp); < 0 keeps the default.
  long long parallelThreshold = -1;
  bool profile = false;  ///< time the phases of the step loop (sim/phase_timer.hpp)
  /// Whether the pair loop passes over apart pairs that hold nothing
  /// (NeighborList::skipApart): -1 chosen at each rebuild, 0 never, 1
  /// always. It changes the speed only; tests hold it fixed to show that.
  int skipApart = -1;
};

/// Where a run stands between steps: which stage, since when, output and
/// checkpoint counters. Part of the checkpoint.
struct RunState {
  std::size_t stage = 0;
  bool stageBegun = false;
  double stageStart = 0;
  bool armed = false;
  long long nextFrame = 0;
  long long lastFrameStep = -1;
  double nextCheckpoint = 0;
  std::string stagesDone;  ///< JSON of the finished stages
  /// output.interval and output.checkpoint.interval the counters above were
  /// set for: a resumed scenario may change them (docs/checkpoint.md).
  double frameInterval = 0, checkpointInterval = 0;
};

/// A run stopped by SIGINT/SIGTERM after writing a checkpoint.
class Interrupted : public RunError {
 public:
  using RunError::RunError;
};

/// Install SIGINT/SIGTERM handlers that ask running simulations to stop after the current step.
void installStopHandlers();
bool stopRequested();

struct Energies {
  double translational = 0, rotational = 0, potential = 0;
  Vec3 rotationalByAxis;  ///< multi-sphere: rotational energy about principal axes 1, 2, 3 (ascending moment)
  double kinetic() const { return translational + rotational; }
};

/// Derived numbers `grist check` prints and the run uses.
struct DerivedNumbers {
  double rayleighTime = 0;   ///< s, smallest particle
  double bondTime = 0;       ///< s, sqrt(m / (A max(k_n, 2.5 k_s))) of the stiffest bond on the lightest sphere (0: no bonds)
  double timestep = 0;       ///< s, used
  double collisionTime = 0;  ///< s, Hertz, two smallest particles at the highest expected speed
  double expectedSpeed = 0;  ///< m/s, used for the collision time
  long long plannedParticles = 0;  ///< count known before the run (-1 contributions from mass/rate ignored)
  double plannedMass = 0;          ///< kg of the count/explicit insertions (mass targets added as given)
  double expectedSpheres = 0;       ///< spheres expected over the run (rate insertions included)
  double estimatedMemory = 0;       ///< bytes, from the per-sphere and per-pair figures of docs/performance.md
  RunEstimate estimate;             ///< bodies per insertion over the run, steps, wall time (run_estimate.hpp)
  std::vector<std::string> warnings;
};

/// Resident bytes per sphere and per candidate pair, state and the rebuild's
/// kept work arrays together, and the candidate pairs expected per sphere in
/// a dense bed (half list, skin 0.1 d). Fitted to the settle bed resident at
/// 2,000,000 spheres, falling (0.25 pairs a sphere, 534 bytes) and settled
/// (3.64, 1,235 bytes): 483 + 207 a pair; a pair rounded up for the rolling
/// spring and its copy at a rebuild (docs/performance.md, "Memory").
inline constexpr double kBytesPerSphere = 480, kBytesPerPair = 250, kPairsPerSphere = 4, kPairsSkin = 0.1;
/// Candidate pairs per sphere with the Verlet skin a fraction s of the
/// diameter: the neighbours within a centre distance d (1 + s) grow with
/// its cube from kPairsPerSphere at kPairsSkin (the 5,000-grain hopper's
/// skin 0.3 holds 6.0 a sphere; this gives 6.6).
inline double pairsPerSphere(double skinFraction) {
  const double reach = (1.0 + skinFraction) / (1.0 + kPairsSkin);
  return kPairsPerSphere * reach * reach * reach;
}

class Simulation {
 public:
  explicit Simulation(Scenario scenario, RunOptions options = {});
  ~Simulation();

  /// Derive parameters, insert the initial particles and compute initial forces.
  void setup();
  /// Run every stage, then measurements and results. Returns the output folder.
  std::string run();
  /// One time step.
  void step();

  const Scenario& scenario() const { return scenario_; }
  const DerivedNumbers& derived() const { return derived_; }
  ParticleStore& particles() { return particles_; }
  const ParticleStore& particles() const { return particles_; }
  /// Rigid bodies: empty unless some template is a multi-sphere. Then
  /// particles() holds their spheres (id = body id).
  const BodyStore& bodies() const { return bodies_; }
  bool rigidBodies() const { return rigid_; }
  /// The bonds of bonded-sphere grains (empty without them).
  const BondStore& bonds() const { return bonds_; }
  /// Index of the body with this id, or -1.
  long long bodyIndexOf(std::int64_t id) const;
  double time() const { return time_; }
  double dt() const { return dt_; }
  long long steps() const { return steps_; }
  long long rebuilds() const { return rebuilds_; }
  std::size_t pairCandidates() const { return neighbors_.pairs(); }
  /// Particle-particle contacts with overlap (each counted once).
  std::size_t particleContacts() const;
  std::size_t wallContacts() const;
  Energies energies() const;
  /// The contacts with a force this step (sim/contact_records.cpp).
  std::vector<ContactRecord> contactRecords() const;
  double kineticEnergy() const { return kinetic_; }
  /// Total force the particles exert on wall w (N).
  Vec3 wallForce(int w) const { return walls_[w].force; }
  const WallState& wallState(int w) const { return walls_[w]; }
  /// Unit axis of the wall's motion (rotation axis, or the driven axis); zero for a static wall.
  Vec3 wallAxis(int w) const;
  /// Travel of wall w from its reference pose (walls.csv): a driven wall's
  /// signed travel along its axis (m), a rotated wall's angle (rad), else
  /// the distance its reference origin has moved (m).
  double wallTravel(int w) const;
  /// Whether a sphere (c, r) overlaps any wall in its current pose.
  bool touchesWall(const Vec3& c, double r) const;
  /// Start of stage k (called by the stage runner): motions tied to it begin.
  void beginStage(const std::string& name);
  long long removedParticles() const { return removed_; }
  /// Mass of the particles that left the domain, kg.
  double removedMass() const { return removedMass_; }
  /// Breakage by replacement (sim/breakage_process.hpp), or nullptr when no template breaks.
  const BreakageProcess* breakage() const { return breakage_.get(); }
  /// Wall time per phase of the step loop, with RunOptions::profile.
  const PhaseTimer& phases() const { return phases_; }
  /// Index of the particle with this id, or -1.
  long long indexOf(std::int64_t id) const;
  const Vec3& domainMin() const { return domainLo_; }
  const Vec3& domainMax() const { return domainHi_; }
  const std::vector<SurfaceRef>& surfaces() const { return surfaces_; }
  const PairParams& pairParams(int a, int b) const { return pairs_[a * materialCount_ + b]; }

  /// Write a checkpoint of the complete state into <output>/checkpoints/
  /// (atomically; keeps the newest output.checkpoint.keep). Returns its path.
  std::string writeCheckpoint();
  /// Continue from a checkpoint of this scenario (instead of setup()). The
  /// scenario may differ from the checkpoint's in what shaped nothing
  /// computed yet (later stages, output, measurements); anything else is a
  /// grist::Error naming what changed (docs/checkpoint.md).
  void restoreCheckpoint(const std::string& path);
  /// Every stage has ended (after a restore: nothing left to run).
  bool finished() const { return runState_.stage >= scenario_.stages.size(); }
  const RunState& runState() const { return runState_; }
  /// The checkpoint this run was restored from ("" for a fresh run).
  const std::string& resumedFrom() const { return resumedFrom_; }
  /// The command line that started the run, for run.json (docs/output.md).
  void setCommandLine(std::string command) { commandLine_ = std::move(command); }
  const std::string& commandLine() const { return commandLine_; }
  /// The newest checkpoint in the output folder, or "" if none.
  std::string newestCheckpoint() const;
  std::string outputDirectory() const;
  /// The checkpoint as bytes (without writing a file), for tests.
  std::string checkpointBytes() const;
  void restoreCheckpointBytes(const std::string& bytes, const std::string& what);

 private:
  /// Refuse a checkpoint whose particles, bodies or clock grist could not
  /// have written (checkpoint.cpp): a crafted or buggy file must not crash
  /// the run or leave it silently wrong.
  void checkRestoredBodies(const BinaryReader& r) const;
  /// After the run state is read: finished stages unchanged, the current one
  /// still there; reopen the last stage of a finished run that was
  /// lengthened (scenario_changes.cpp).
  void reconcileStages(const BinaryReader& r, const ScenarioDigest& stored);
  /// setup() without the initial insertion and forces: what a restore needs.
  void prepare();

 public:

  /// The scenario's measurements (after setup() or a restore).
  MeasurementSet* measurements() { return measurements_.get(); }
  /// results.json of the last run(), as text.
  const std::string& lastResults() const { return lastResults_; }

  /// Compute the derived numbers only (no particles): for `grist check`.
  static DerivedNumbers derive(const Scenario& s);

 private:
  friend class Inserter;
  friend class BreakageProcess;
  friend struct ForceLoops;
  friend class StageRunner;
  friend class OutputScheduler;
  void rebuild();
  /// Wall candidates for the current particle order; keeps the histories of
  /// contacts that persist (keyed by particle, surface and triangle).
  void buildWallCandidates(const std::vector<std::uint32_t>* oldToNew);
  /// Poses of kinematic walls at time t; force-driven walls advance by half steps.
  void moveWalls(double t);
  void driveWallsFirstHalf();
  void driveWallsSecondHalf();
  /// Force, torque, power, work and processed mass per wall, from this step's contacts.
  void accountWalls();
  /// One block's share (kReductionBlock particles) of a wall's force,
  /// torque, power and processed mass: blocks are added in order, so the
  /// totals do not depend on the thread count.
  struct WallTally {
    Vec3 force, torque;
    double power = 0, massProcessed = 0;
  };
  void clearWallTally();
  /// The wall contacts of particles [i0, i1) into their block's tallies (perWall[wall]).
  void tallyWallContacts(std::size_t i0, std::size_t i1, WallTally* perWall);
  /// The walls' totals from the block tallies, and the step's work.
  void finishWallAccounting();
  /// Contact forces, then (unless at setup, where every bond is at rest at
  /// its reference length) the bonds' (bond_store.hpp). With `finishStep`
  /// (spheres without bonds: nothing else adds to a particle's force) the
  /// force pass also takes each particle's wall narrow phase, its wall
  /// accounting and its second half kick in the same visit
  /// (ForceLoops::run), one pass over the particles instead of four.
  void computeForces(bool advanceBonds = true, bool finishStep = false);
  /// The bond store's particle indices and the bonded pairs left out of the
  /// neighbour list just built (before its histories are restored).
  void indexBonds();
  /// Wall narrow phase: which wall candidates touch (or are within adhesive
  /// reach) this step, with their normal, point and distance, and the one
  /// hand-over rule of mesh contact histories (handOverMeshHistory).
  void wallNarrowPhase();
  void wallNarrowPhase(std::size_t i0, std::size_t i1);  ///< particles [i0, i1) only
  void firstHalf();
  void secondHalf();
  void checkBlowUp();
  void recordInitialOverlaps();
  /// The likely causes of a blow-up of particle i that can be checked.
  std::string blowUpCauses(std::size_t i) const;
  // Multi-sphere bodies (sim/rigid_motion.cpp).
  void firstHalfRigid();
  void reduceToBodies();
  void secondHalfRigid();
  void placeElements(std::size_t firstElement);
  void indexBodyElements();
  Energies bodyEnergies() const;

  Scenario scenario_;
  RunOptions options_;
  PhaseTimer phases_;
  DerivedNumbers derived_;
  ParticleStore particles_;
  BodyStore bodies_;
  BondStore bonds_;
  bool rigid_ = false;  ///< some template is a multi-sphere: integrate bodies, not spheres
  std::vector<PairParams> pairs_;
  int materialCount_ = 0;
  std::vector<SurfaceRef> surfaces_;
  std::vector<WallState> walls_;
  std::vector<std::unique_ptr<MeshIndex>> meshes_;
  bool movingWalls_ = false;
  CellGrid grid_;
  std::vector<std::uint32_t> cellStart_, cellOfParticle_;
  NeighborList neighbors_;
  WallContactList wallContacts_;
  std::vector<Vec3> positionAtBuild_;
  /// Radii at the last neighbour build, kept only where fragments grow
  /// (breakage): a restore must rebuild the list the run had.
  std::vector<double> radiusAtBuild_;
  std::vector<std::uint32_t> pairContactsOf_, wallContactsOf_;
  // rebuild()'s work arrays, kept between rebuilds so they are not
  // allocated and page-faulted in again every few tens of steps (a fifth of
  // a settling run's time; docs/performance.md). Not part of the state.
  struct RebuildScratch {
    std::vector<std::uint32_t> kept, cells, sortOrder, order, oldToNew;
    SavedHistory saved;
  } rebuildScratch_;
  std::unique_ptr<Inserter> inserter_;
  std::unique_ptr<MeasurementSet> measurements_;  ///< the scenario's `measure:` entries (measure/)
  std::unique_ptr<BreakageProcess> breakage_;     ///< templates with `breakage:`, else null
  std::vector<std::int64_t> brokenIds_;           ///< broken parents the next rebuild drops (sorted)
  ForceKernel forceKernel_ = nullptr;
  std::vector<WallTally> wallTally_;    ///< blocks x walls (accountWalls)
  std::vector<double> kineticOfBlock_;  ///< the fused second half kick's energy per block

  Vec3 domainLo_, domainHi_;
  double skin_ = 0;
  double adhesionReach_ = 0;  ///< furthest gap at which any pair still pulls, m
  double listSkin_ = 0;       ///< skin_ + adhesionReach_: the neighbour and wall candidate margin
  double maxDiameter_ = 0;  ///< largest sphere (element) diameter of the templates, m
  double dt_ = 0;
  double time_ = 0;
  double kinetic_ = 0;
  long long steps_ = 0;
  long long rebuilds_ = 0;
  long long removed_ = 0;
  double removedMass_ = 0;
  bool needRebuild_ = true;
  std::int64_t nextId_ = 0;
  long long blowUpIndex_ = -1;
  double initialOverlap_ = 0;         ///< deepest overlap at setup / smaller radius (not checkpointed)
  std::int64_t initialOverlapId_ = -1;
  bool initialOverlapWall_ = false;
  bool blowUpNaN_ = false;
  bool setupDone_ = false;
  RunState runState_;
  std::unique_ptr<OutputWriter> output_;
  /// Restored output counters and series lengths, until run() opens the folder.
  std::unique_ptr<OutputProgress> resumeOutput_;
  std::string resumedFrom_;
  std::string commandLine_;
  std::string lastResults_;
};

}  // namespace grist
