#include "grist/core/parallel.hpp"
#include "grist/sim/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "grist/core/constants.hpp"
#include "grist/integrate/timestep.hpp"
#include "grist/integrate/velocity_verlet.hpp"
#include "grist/measure/measurement_set.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/inserter.hpp"
#include "grist/sim/output_writer.hpp"

namespace grist {

namespace {
constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
constexpr double kManySteps = 1e9;  // planned steps above which `check` and `run` warn

/// Deterministic parallel sum: fixed blocks summed in parallel, blocks added in order.
template <class F>
double blockedSum(std::size_t n, F&& term) {
  const std::size_t nb = reductionBlocks(n);
  std::vector<double> partial(nb, 0.0);
#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
  for (std::size_t b = 0; b < nb; ++b) {
    double s = 0;
    const std::size_t e = std::min(n, (b + 1) * kReductionBlock);
    for (std::size_t i = b * kReductionBlock; i < e; ++i) s += term(i);
    partial[b] = s;
  }
  double total = 0;
  for (double p : partial) total += p;
  return total;
}

void expand(Vec3& lo, Vec3& hi, const Vec3& p) {
  lo = cwiseMin(lo, p);
  hi = cwiseMax(hi, p);
}
}  // namespace

Simulation::Simulation(Scenario scenario, RunOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)) {
  if (options_.threads > 0) omp_set_num_threads(options_.threads);
  if (options_.parallelThreshold >= 0) parallelThreshold() = static_cast<std::size_t>(options_.parallelThreshold);
  phases_.enable(options_.profile);
}

Simulation::~Simulation() = default;

DerivedNumbers Simulation::derive(const Scenario& s) {
  DerivedNumbers d;
  // Rayleigh step of the smallest particle of each template.
  double tr = std::numeric_limits<double>::infinity();
  double smallestMass = std::numeric_limits<double>::infinity(), smallestRadius = 0, eStar = 0;
  for (const auto& t : s.templates) {
    const Material& m = s.materials[t.material];
    const double r = 0.5 * t.minElementDiameter();
    tr = std::min(tr, rayleighTimestep(r, m.density, m.shearModulus, m.poissonRatio));
    const double mass = m.density * sphereVolume(r);
    if (mass < smallestMass) {
      smallestMass = mass;
      smallestRadius = r;
      eStar = equivalentYoungs(m, m);
    }
  }
  d.rayleighTime = tr;
  // Bonds: the period of the stiffest bond on the lightest bonded sphere.
  // The shear spring acting at the sphere's surface turns it 2.5 times as
  // stiffly as it pushes it (I = 0.4 m r^2), hence 2.5 k_s.
  for (const auto& t : s.templates) {
    if (!t.isBonded()) continue;
    const Material& m = s.materials[t.material];
    const double r = 0.5 * t.minElementDiameter(), rb = t.bonds->radiusFraction * 0.5 * t.maxElementDiameter();
    const double k = kPi * rb * rb * std::max(t.bonds->params.normalStiffness, 2.5 * t.bonds->params.shearStiffness);
    const double tb = std::sqrt(t.density(m) * sphereVolume(r) / k);
    d.bondTime = d.bondTime > 0 ? std::min(d.bondTime, tb) : tb;
  }
  // Highest expected impact speed: the largest insertion speed plus free fall
  // across the domain height along gravity.
  double vIns = 0, height = 0;
  const double g = norm(s.gravity);
  for (const auto& in : s.inserts) {
    vIns = std::max(vIns, norm(in.velocity));
    for (const auto& v : in.velocities) vIns = std::max(vIns, norm(v));
  }
  {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& in : s.inserts) {
      if (in.region) { expand(lo, hi, in.region->min); expand(lo, hi, in.region->max); }
      for (const auto& p : in.positions) expand(lo, hi, p);
    }
    for (const auto& w : s.walls) { expand(lo, hi, w.boundsMin); expand(lo, hi, w.boundsMax); }
    if (s.domain) { lo = s.domain->min; hi = s.domain->max; }
    if (g > 0 && hi.x >= lo.x) height = std::abs(dot(hi - lo, s.gravity / g));
  }
  d.expectedSpeed = std::max(vIns + std::sqrt(2 * g * height), 1e-3);
  if (smallestRadius > 0)
    d.collisionTime = hertzCollisionTime(0.5 * smallestMass, 0.5 * smallestRadius, eStar, d.expectedSpeed);
  if (s.timestep.automatic) {
    d.timestep = s.timestep.value * tr;
    if (d.bondTime > 0) d.timestep = std::min(d.timestep, s.timestep.value * d.bondTime);
    if (smallestRadius > 0) {
      // Pairs with a linear spring: also resolve their contact.
      const double tcl = s.shortestLinearContactTime(0.5 * smallestMass);
      if (tcl > 0) d.timestep = std::min(d.timestep, s.timestep.value * tcl);
    }
  } else {
    d.timestep = s.timestep.value;
    if (d.timestep > 0.3 * tr)
      d.warnings.push_back(fmt::format("time step {:.3g} s is above 0.3 of the Rayleigh time step ({:.3g} s)",
                                       d.timestep, tr));
    if (d.bondTime > 0 && d.timestep > 0.3 * d.bondTime)
      d.warnings.push_back(fmt::format("time step {:.3g} s is above 0.3 of the bond period ({:.3g} s)", d.timestep,
                                       d.bondTime));
  }
  if (!s.timestep.automatic && !modelInfo(ContactSlot::Normal, s.contactModel.model[0]).linearStiffness &&
      d.collisionTime > 0 &&
      d.timestep > d.collisionTime / 20)
    d.warnings.push_back(fmt::format(
        "time step {:.3g} s is above 1/20 of the Hertz collision time {:.3g} s at {:.3g} m/s", d.timestep,
        d.collisionTime, d.expectedSpeed));
  d.estimate = estimateRun(s, d.timestep);
  d.expectedSpheres = d.estimate.spheres;
  // A plan of billions of steps is more often a typo (a stage of 1000 s
  // instead of 1 s, a step of 1e-9 s) than meant.
  if (d.estimate.steps >= kManySteps)
    d.warnings.push_back(fmt::format(
        "the stages plan {:.3g} steps ({:.4g} s at {:.3g} s per step): about {} on one thread at {:.2g} s per "
        "particle-step",
        d.estimate.steps, d.estimate.steps * d.timestep, d.timestep, humanDuration(d.estimate.wallSeconds),
        kSecondsPerParticleStep));
  d.estimatedMemory = d.expectedSpheres * (kBytesPerSphere + pairsPerSphere(s.skinFraction) * kBytesPerPair);
  for (const auto& in : s.inserts) {
    const Material& m = s.materials[s.templates[in.particleTemplate].material];
    const ParticleTemplate& tpl = s.templates[in.particleTemplate];
    const double meanMass = tpl.density(m) * tpl.meanVolume();
    switch (in.mode) {
      case InsertSpec::Mode::Count:
        d.plannedParticles += in.count;
        d.plannedMass += in.count * meanMass;
        break;
      case InsertSpec::Mode::Explicit:
        d.plannedParticles += static_cast<long long>(in.positions.size());
        d.plannedMass += static_cast<double>(in.positions.size()) * meanMass;
        break;
      case InsertSpec::Mode::Mass:
        d.plannedParticles += static_cast<long long>(std::ceil(in.mass / meanMass));
        d.plannedMass += in.mass;
        break;
      case InsertSpec::Mode::Rate: break;
    }
  }
  return d;
}

void Simulation::setup() {
  if (setupDone_) return;
  prepare();
  inserter_->insertDue(0.0);
  rebuild();
  recordInitialOverlaps();
  computeForces(false);
  accountWalls();
  for (auto& w : walls_) w.work = 0;  // no work before the first step
  if (rigid_) reduceToBodies();  // the first kick needs body forces too
  driveWallsSecondHalf();        // force on driven walls for their first kick
  setupDone_ = true;
}

void Simulation::prepare() {
  derived_ = derive(scenario_);
  dt_ = derived_.timestep;
  {
    // Refuse up front what cannot fit in this machine's memory.
    const double physical = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    if (physical > 0 && derived_.estimatedMemory > 0.8 * physical)
      throw Error(SourceLocation{scenario_.file, 0, "insert"},
                  fmt::format("a run that fits in 80 % of this machine's {:.1f} GiB", physical / 1073741824.0),
                  fmt::format("an estimated {:.1f} GiB for {:.3g} spheres", derived_.estimatedMemory / 1073741824.0,
                              derived_.expectedSpheres));
  }
  materialCount_ = static_cast<int>(scenario_.materials.size());
  pairs_.assign(static_cast<std::size_t>(materialCount_) * materialCount_, PairParams{});
  for (int a = 0; a < materialCount_; ++a)
    for (int b = 0; b < materialCount_; ++b)
      if (const Interaction* in = scenario_.interaction(a, b))
        pairs_[a * materialCount_ + b] =
            derivePairParams(pairPropertiesOf(scenario_.materials[a], scenario_.materials[b], *in),
                             scenario_.interactionModel(a, b), scenario_.contactModel);

  // Interaction range and domain.
  double dmax = 0;
  for (const auto& t : scenario_.templates) {
    dmax = std::max(dmax, t.maxElementDiameter());
    if (t.isRigidClump()) rigid_ = true;
  }
  skin_ = scenario_.skinFraction * dmax;
  maxDiameter_ = dmax;
  // Adhesion that pulls across a gap: candidates must reach that far too.
  adhesionReach_ = 0;
  for (const PairParams& pp : pairs_)
    if (pp.active) adhesionReach_ = std::max(adhesionReach_, adhesionReach(pp, 0.5 * dmax));
  listSkin_ = skin_ + adhesionReach_;
  walls_.assign(scenario_.walls.size(), WallState{});
  surfaces_.clear();
  meshes_.clear();
  particles_ = ParticleStore{};
  bodies_ = BodyStore{};
  bonds_ = BondStore{};
  positionAtBuild_.clear();
  nextId_ = 0;
  for (int w = 0; w < static_cast<int>(scenario_.walls.size()); ++w) {
    const Wall& wall = scenario_.walls[w];
    if (wall.mesh) {
      // Triangles binned in cells of a few particle diameters.
      meshes_.push_back(std::make_unique<MeshIndex>(*wall.mesh, 4 * dmax));
      surfaces_.push_back({PlaneSurface{}, w, wall.material, meshes_.back().get()});
    }
    for (const auto& s : wall.surfaces) surfaces_.push_back({s, w, wall.material, nullptr});
    // A conveyor leaves the pose alone but its belt velocity follows its
    // start, stop and motion_stage, so it needs the per-step wall update too.
    if (wall.isMoving() || wall.motion.hasConveyor()) movingWalls_ = true;
    walls_[w].moving = wall.isMoving();
    if (wall.motionStage.empty()) walls_[w].stageStart = 0;
  }
  moveWalls(0.0);
  if (scenario_.domain) {
    domainLo_ = scenario_.domain->min;
    domainHi_ = scenario_.domain->max;
  } else {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& w : scenario_.walls) { expand(lo, hi, w.boundsMin); expand(lo, hi, w.boundsMax); }
    for (const auto& in : scenario_.inserts) {
      if (in.region) { expand(lo, hi, in.region->min); expand(lo, hi, in.region->max); }
      for (const auto& p : in.positions) expand(lo, hi, p);
    }
    const Vec3 margin{2 * dmax, 2 * dmax, 2 * dmax};
    domainLo_ = lo - margin;
    domainHi_ = hi + margin;
  }
  // Cells: at least one interaction range wide, and not many more than the
  // particles need (each rebuild touches every cell): a few cells per sphere
  // expected, so a vast, sparsely filled domain gets coarser cells.
  const double expectedSpheres = derived_.expectedSpheres;
  const double maxCells = std::clamp(8.0 * expectedSpheres, 32768.0, 16777216.0);
  grid_ = CellGrid(domainLo_, domainHi_, dmax + listSkin_, static_cast<std::size_t>(maxCells));
  forceKernel_ = selectForceKernel(pairs_);
  neighbors_.keepsExtra = keepsExtraHistory(pairs_);

  inserter_ = std::make_unique<Inserter>(*this);
  measurements_ = std::make_unique<MeasurementSet>(*this);
  breakage_.reset();
  brokenIds_.clear();
  removedMass_ = 0;
  if (BreakageProcess::wanted(scenario_)) breakage_ = std::make_unique<BreakageProcess>(*this);
}

void Simulation::rebuild() {
  ParticleStore& P = particles_;
  const std::size_t n = P.size();
  // Drop particles that left the domain (counted, reported in results).
  RebuildScratch& sc = rebuildScratch_;
  std::vector<std::uint32_t>& kept = sc.kept;
  kept.clear();
  kept.reserve(n);
  auto broken = [&](std::int64_t id) {
    return !brokenIds_.empty() && std::binary_search(brokenIds_.begin(), brokenIds_.end(), id);
  };
  auto outside = [&](const Vec3& x) {
    return x.x < domainLo_.x || x.y < domainLo_.y || x.z < domainLo_.z || x.x > domainHi_.x ||
           x.y > domainHi_.y || x.z > domainHi_.z;
  };
  if (rigid_) {
    // A body leaves with all its spheres once its centre of mass is outside.
    std::vector<std::uint8_t> keepBody(bodies_.size(), 1);
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (outside(bodies_.position[b])) {
        keepBody[b] = 0;
        ++removed_;
        removedMass_ += bodies_.mass[b];
      } else if (broken(bodies_.id[b])) {
        keepBody[b] = 0;  // replaced by its fragments (sim/breakage_process.cpp)
      }
    const std::vector<std::uint32_t> bodyMap = bodies_.compact(keepBody);
    for (std::uint32_t i = 0; i < n; ++i)
      if (keepBody[P.body[i]]) {
        P.body[i] = bodyMap[P.body[i]];
        kept.push_back(i);
      }
  } else {
    for (std::uint32_t i = 0; i < n; ++i)
      if (outside(P.position[i])) {
        ++removed_;
        removedMass_ += P.mass[i];
      } else if (!broken(P.id[i])) {
        kept.push_back(i);
      }
  }
  std::vector<std::uint32_t>& cells = sc.cells;
  cells.resize(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) cells[k] = grid_.cellOf(P.position[kept[k]]);
  std::vector<std::uint32_t>& sortOrder = sc.sortOrder;
  grid_.sortByCell(cells, sortOrder, cellStart_);
  std::vector<std::uint32_t>& order = sc.order;
  order.resize(kept.size());
  cellOfParticle_.resize(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    order[k] = kept[sortOrder[k]];
    cellOfParticle_[k] = cells[sortOrder[k]];
  }
  std::vector<std::uint32_t>& oldToNew = sc.oldToNew;
  oldToNew.assign(n, kGone);
  for (std::uint32_t k = 0; k < order.size(); ++k) oldToNew[order[k]] = k;

  // The last step's contacts, before the reorder resets their counts.
  const std::size_t touching = particleContacts();
  // Detach contact histories, reorder the particles, rebuild, re-attach.
  SavedHistory& saved = sc.saved;
  collectHistory(neighbors_, saved);
  P.permute(order);
  const std::uint32_t m = static_cast<std::uint32_t>(P.size());
  buildNeighborList(grid_, cellStart_, cellOfParticle_, P.position, P.radius, listSkin_, neighbors_,
                    rigid_ ? P.body.data() : nullptr);
  if (rigid_) indexBodyElements();
  if (!bonds_.empty()) indexBonds();
  restoreHistory(saved, oldToNew, neighbors_);
  // Where the candidates apart outnumber the contacts three to one (a bed of
  // multi-sphere grains, a loose fall), the pair loop passes over the apart
  // pairs that hold nothing; in a dense bed of spheres writing their zeros
  // costs less than asking (docs/performance.md). Either way, the same forces.
  neighbors_.skipApart = options_.skipApart < 0 ? 4 * touching < neighbors_.pairs() : options_.skipApart > 0;

  buildWallCandidates(&oldToNew);

  positionAtBuild_ = P.position;
  if (breakage_) radiusAtBuild_ = P.radius;
  brokenIds_.clear();
  pairContactsOf_.assign(m, 0);
  wallContactsOf_.assign(m, 0);
  needRebuild_ = false;
  ++rebuilds_;
}

void Simulation::firstHalf() {
  ParticleStore& P = particles_;
  const long long n = static_cast<long long>(P.size());
  const double h = 0.5 * dt_;
  const double half2 = 0.25 * skin_ * skin_;
  long long firstBad = std::numeric_limits<long long>::max();
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(min : firstBad) reduction(|| : moved) if (worthThreads(static_cast<std::size_t>(n)))
  for (long long i = 0; i < n; ++i) {
    halfKick(P.velocity[i], P.omega[i], P.force[i], P.torque[i], h, P.invMass[i], P.invInertia[i]);
    const Vec3 dx = drift(P.position[i], P.velocity[i], dt_);
    const double r = P.radius[i];
    if (!(norm2(dx) < r * r)) firstBad = std::min(firstBad, i);  // also catches NaN
    if (norm2(P.position[i] - positionAtBuild_[i]) > half2) moved = true;
  }
  if (firstBad != std::numeric_limits<long long>::max()) {
    blowUpIndex_ = firstBad;
    checkBlowUp();
  }
  if (moved) needRebuild_ = true;
}

void Simulation::recordInitialOverlaps() {
  // The deepest overlap at the start, relative to the smaller radius: a
  // particle inserted into another or into a wall stores elastic energy
  // that a blow-up may come from (checked by blowUpCauses()).
  const ParticleStore& P = particles_;
  initialOverlap_ = 0;
  initialOverlapId_ = -1;
  initialOverlapWall_ = false;
  for (std::uint32_t i = 0; i + 1 < neighbors_.start.size(); ++i)
    for (std::uint32_t p = neighbors_.start[i]; p < neighbors_.start[i + 1]; ++p) {
      const std::uint32_t j = neighbors_.partner[p];
      const double overlap = P.radius[i] + P.radius[j] - norm(P.position[i] - P.position[j]);
      const double rel = overlap / std::min(P.radius[i], P.radius[j]);
      if (rel > initialOverlap_) initialOverlap_ = rel, initialOverlapId_ = P.id[i];
    }
  for (std::size_t i = 0; i < P.size(); ++i)
    for (double rel : {0.5, 0.1, 0.01})  // the deepest of these depths the wall reaches
      if (rel > initialOverlap_ && touchesWall(P.position[i], (1 - rel) * P.radius[i])) {
        initialOverlap_ = rel, initialOverlapId_ = P.id[i], initialOverlapWall_ = true;
        break;
      }
}

std::string Simulation::blowUpCauses(std::size_t i) const {
  const ParticleStore& P = particles_;
  const double r = P.radius[i];
  std::vector<std::string> causes;
  // 1. Particles that started in each other or in a wall (1 % of a radius
  //    releases enough elastic energy to throw a stiff bead off).
  if (initialOverlap_ > 0.01)
    causes.push_back(fmt::format("particles started overlapping: particle id {} began {:.0f} % of a radius deep in {}",
                                 initialOverlapId_, 100 * initialOverlap_,
                                 initialOverlapWall_ ? "a wall" : "another particle"));
  // 2. A step long against the motion rather than the stiffness: at the
  //    highest expected speed a step moves a particle a good part of its
  //    radius. The Rayleigh step grows as sqrt(rho / G), so a soft material
  //    makes the automatic step long.
  if (derived_.expectedSpeed * dt_ > 0.5 * r)
    causes.push_back(fmt::format(
        "the time step {:.3g} s is long for the motion: at the expected {:.3g} m/s a particle moves {:.3g} m per "
        "step, {:.0f} % of its radius ({}); the step must also satisfy v dt << r, e.g. timestep: {:.2g}",
        dt_, derived_.expectedSpeed, derived_.expectedSpeed * dt_, 100 * derived_.expectedSpeed * dt_ / r,
        scenario_.timestep.automatic ? "the material is so soft that the Rayleigh step is not the limit"
                                     : "a fixed step",
        0.1 * r / derived_.expectedSpeed));
  // 3. A moving wall fast enough to cross a good part of a radius per step.
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (!walls_[w].moving) continue;
    const double v = norm(wallVelocityAt(walls_[w], P.position[i]));
    if (v * dt_ > 0.25 * r)
      causes.push_back(fmt::format("wall '{}' moves at {:.3g} m/s at the particle, {:.3g} m per step ({:.0f} % of its "
                                   "radius)",
                                   scenario_.walls[w].name, v, v * dt_, 100 * v * dt_ / r));
  }
  if (causes.empty())
    causes.push_back("a time step too large for the contact stiffness (try a smaller timestep: {auto: ...} fraction)");
  std::string out;
  for (const auto& c : causes) out += (out.empty() ? "" : "; or ") + c;
  return out;
}

void Simulation::checkBlowUp() {
  const ParticleStore& P = particles_;
  const std::size_t i = static_cast<std::size_t>(blowUpIndex_);
  const Vec3 dx = P.velocity[i] * dt_;
  const bool nan = !isFinite(P.position[i]) || !isFinite(P.velocity[i]);
  throw RunError(fmt::format(
      "blow-up at step {} (t = {:.6g} s): particle id {} {}. Likely cause: {}. Time step {:.3g} s, Rayleigh "
      "step {:.3g} s.",
      steps_ + 1, time_ + dt_, P.id[i],
      nan ? std::string("has a non-finite position or velocity")
          : fmt::format("moved {:.3g} m in one step, more than its radius {:.3g} m (speed {:.3g} m/s)", norm(dx),
                        P.radius[i], norm(P.velocity[i])),
      blowUpCauses(i), dt_, derived_.rayleighTime));
}

void Simulation::secondHalf() {
  ParticleStore& P = particles_;
  const std::size_t n = P.size();
  const double h = 0.5 * dt_;
  kinetic_ = blockedSum(n, [&](std::size_t i) {
    Vec3& v = P.velocity[i];
    Vec3& w = P.omega[i];
    halfKick(v, w, P.force[i], P.torque[i], h, P.invMass[i], P.invInertia[i]);
    return grist::kineticEnergy(v, w, P.mass[i], P.inertia[i]);
  });
}

void Simulation::computeForces(bool advanceBonds, bool finishStep) {
  if (finishStep) {
    clearWallTally();
    kineticOfBlock_.assign(reductionBlocks(particles_.size()), 0.0);
  } else {
    wallNarrowPhase();
    phases_.lap(Phase::WallContacts);
  }
  forceKernel_(*this, finishStep);
  phases_.lap(Phase::ContactForces);
  // After the pair pass, into the same per-particle sums; a failed bond's
  // pair joins the neighbour list at the next step's rebuild.
  if (advanceBonds && !bonds_.empty() && bonds_.apply(particles_, scenario_.templates, dt_, time_ + dt_) > 0)
    needRebuild_ = true;
  if (!bonds_.empty()) phases_.lap(Phase::Bonds);
}

void Simulation::indexBonds() {
  bonds_.index(particles_.id, time_);
  dropPairs(neighbors_, bonds_.exclusions(true));
  bonds_.pendingRebuild = false;
}

void Simulation::step() {
  if (!setupDone_) setup();
  phases_.begin();
  if (breakage_) {
    breakage_->beforeStep();
    phases_.lap(Phase::Breakage);
  }
  if (rigid_) firstHalfRigid();
  else firstHalf();
  phases_.lap(Phase::Integration);
  if (movingWalls_) {
    driveWallsFirstHalf();
    moveWalls(time_ + dt_);
    if (!needRebuild_) {
      // A wall that moved half the skin since its candidates were built
      // needs new ones; the particle list can stay.
      for (const auto& w : walls_)
        if (w.moving && wallDisplacementSinceBuild(w, domainLo_, domainHi_) > 0.5 * skin_) {
          buildWallCandidates(nullptr);
          break;
        }
    }
    phases_.lap(Phase::WallMotion);
  }
  if (inserter_->insertDue(time_ + dt_)) needRebuild_ = true;
  phases_.lap(Phase::Insertion);
  if (needRebuild_) {
    rebuild();
    phases_.lap(Phase::NeighborBuild);
  }
  // Spheres without bonds: the force pass ends the step for each particle.
  const bool finishInForcePass = !rigid_ && bonds_.empty();
  computeForces(true, finishInForcePass);
  if (finishInForcePass) {
    finishWallAccounting();
    kinetic_ = std::accumulate(kineticOfBlock_.begin(), kineticOfBlock_.end(), 0.0);  // in block order
    phases_.lap(Phase::WallAccounting);
  } else {
    accountWalls();
    phases_.lap(Phase::WallAccounting);
    if (rigid_) {
      reduceToBodies();
      secondHalfRigid();
    } else {
      secondHalf();
    }
    phases_.lap(Phase::Integration);
  }
  if (movingWalls_) {
    driveWallsSecondHalf();
    phases_.lap(Phase::WallMotion);
  }
  time_ += dt_;
  ++steps_;
  if (breakage_) {
    breakage_->afterStep();
    phases_.lap(Phase::Breakage);
  }
}

std::size_t Simulation::particleContacts() const {
  std::size_t c = 0;
  for (auto v : pairContactsOf_) c += v;
  return c;
}

std::size_t Simulation::wallContacts() const {
  std::size_t c = 0;
  for (auto v : wallContactsOf_) c += v;
  return c;
}

Energies Simulation::energies() const {
  if (rigid_) return bodyEnergies();
  const ParticleStore& P = particles_;
  Energies e;
  for (std::size_t i = 0; i < P.size(); ++i) {
    e.translational += 0.5 * P.mass[i] * norm2(P.velocity[i]);
    e.rotational += 0.5 * norm2(P.omega[i]) * P.inertia[i];
    e.potential -= P.mass[i] * dot(scenario_.gravity, P.position[i]);
  }
  return e;
}


long long Simulation::indexOf(std::int64_t id) const {
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.id[i] == id) return static_cast<long long>(i);
  return -1;
}

}  // namespace grist
