#include "grist/sim/breakage_process.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "grist/breakage/fragment_sizes.hpp"
#include "grist/core/constants.hpp"
#include "grist/core/random.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/sim/inserter.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {
// Stream salts: each particle's fracture energy (or Ab-T10 draw) and each
// breakage's fragments come from a stream of their own, keyed by the
// particle id, so the draws do not depend on the order of events.
constexpr std::uint64_t kUnitSalt = 0x6272'6b75'6e69'7400ull;      // "brkunit"
constexpr std::uint64_t kFragmentSalt = 0x6272'6b66'7261'6700ull;  // "brkfrag"
// Fragments grow into place slowly enough that pushing each other apart
// gives them at most this fraction of the breaking event's energy as
// kinetic energy (docs/physics.md "Breakage").
constexpr double kRelaxationEnergyFraction = 2e-4;
constexpr int kMinRelaxationSteps = 20, kMaxRelaxationSteps = 200000;
constexpr int kPlacementRounds = 4, kPlacementTries = 200;
// A fragment pressed by something outside its breakage waits to grow (growing
// against a loaded contact would pump energy in), at most this many times
// its relaxation steps.
constexpr int kMaxWaitFactor = 4;
constexpr double kFreeGrowth = 0.005;
// The energy replacement may put in, as a fraction of the breaking event's:
// once the work against an event's growth reaches it, its fragments grow
// only while they touch nothing (which costs nothing) and otherwise stay at
// the radius they reached, with their full mass. Half the 1 % the engine
// promises, for the step of growth booked after the check.
constexpr double kRelaxationBudget = 0.005;
}  // namespace

bool BreakageProcess::budgetSpent(const Event& ev) {
  return ev.relaxationWork + ev.externalWork >= kRelaxationBudget * ev.energy * ev.mass;
}

bool BreakageProcess::wanted(const Scenario& s) {
  return s.anyBreakage();
}

BreakageProcess::BreakageProcess(Simulation& sim) : sim_(sim) {
  // seed 000 eq. (4)'s k_p / k_st split of the energy between grain and
  // steel generalised to any pair: two bodies pressed together store the
  // contact's elastic energy in proportion to their compliances
  // (1 - nu^2) / E (Hertz: each body's share of the approach), so each
  // takes that share of the loading work (Tavares 2009; Rocky DEM's
  // Tavares model splits it by the two stiffnesses the same way).
  for (const auto& m : sim.scenario().materials)
    compliance_.push_back((1 - m.poissonRatio * m.poissonRatio) / m.youngsModulus);
}

void BreakageProcess::sampleUnit(std::int64_t id, Unit& u) const {
  const BreakageSpec& b = *sim_.scenario().templates[static_cast<std::size_t>(u.templ)].breakage;
  RandomStream rng(streamSeed(sim_.scenario().seed ^ kUnitSalt, static_cast<std::uint64_t>(id)));
  if (b.model == BreakageSpec::Model::Tavares) u.fractureEnergy = sampleFractureEnergy(b.tavares, u.size, rng);
  else u.threshold = rng.open01();
}

void BreakageProcess::refreshIndex() {
  const ParticleStore& P = sim_.particles_;
  if (indexedAtRebuild_ == sim_.rebuilds_ && indexedSize_ == P.size()) return;
  const Scenario& s = sim_.scenario();
  unitOf_.assign(P.size(), nullptr);
  std::vector<std::int64_t> seen;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const ParticleTemplate& t = s.templates[static_cast<std::size_t>(P.templateId[i])];
    if (!t.breakage) continue;
    const std::int64_t id = P.id[i];
    auto [it, fresh] = units_.try_emplace(id);
    Unit& u = it->second;
    const std::size_t index = sim_.rigid_ ? P.body[i] : i;
    if (fresh) {
      u.templ = P.templateId[i];
      u.mass = sim_.rigid_ ? sim_.bodies_.mass[index] : P.mass[i];
      // Volume-equivalent diameter from the mass: a relaxing fragment's
      // radius is not yet its own.
      u.size = std::cbrt(6.0 * u.mass / (kPi * t.density(s.materials[static_cast<std::size_t>(t.material)])));
      sampleUnit(id, u);
      ++perTemplate_[u.templ].particles;
    }
    u.index = index;
    unitOf_[i] = &u;
    seen.push_back(id);
  }
  // Particles that left the domain leave their state behind.
  std::sort(seen.begin(), seen.end());
  for (auto it = units_.begin(); it != units_.end();)
    it = std::binary_search(seen.begin(), seen.end(), it->first) ? std::next(it) : units_.erase(it);
  indexedAtRebuild_ = sim_.rebuilds_;
  indexedSize_ = P.size();
}

void BreakageProcess::beforeStep() {
  for (std::int64_t id : finished_) {
    --events_[relaxing_.at(id).event].growing;
    relaxing_.erase(id);
  }
  finished_.clear();
  if (relaxing_.empty()) return;
  ParticleStore& P = sim_.particles_;
  if (sim_.rebuilds_ != grownAtRebuild_) {
    grownSinceBuild_ = 0;
    grownAtRebuild_ = sim_.rebuilds_;
  }
  // Each relaxing fragment's clearance: the smallest surface gap to a
  // neighbour-list partner or a wall it is near, from the end of the last
  // step. A fragment that touches nothing grows fast, but by at most half
  // its clearance a step, so that it never grows into a contact faster than
  // the base rate (growing into one is energy put in).
  // Per-sphere scratch kept between steps (not part of the state).
  std::vector<Relaxing*>& relaxOf = relaxOfScratch_;
  std::vector<double>& clearance = clearanceScratch_;
  relaxOf.assign(P.size(), nullptr);
  clearance.assign(P.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto it = relaxing_.find(P.id[i]);
    if (it != relaxing_.end()) relaxOf[i] = &it->second;
  }
  const NeighborList& L = sim_.neighbors_;
  const WallContactList& W = sim_.wallContacts_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (std::uint32_t p = L.start[i]; p < L.start[i + 1]; ++p) {
      const std::uint32_t j = L.partner[p];
      if (!relaxOf[i] && !relaxOf[j]) continue;
      const double gap = norm(P.position[i] - P.position[j]) - P.radius[i] - P.radius[j];
      clearance[i] = std::min(clearance[i], gap);
      clearance[j] = std::min(clearance[j], gap);
    }
    if (!relaxOf[i]) continue;
    for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k)
      clearance[i] = std::min(clearance[i], W.distance[k] - P.radius[i]);
  }
  double growth = 0;
  std::vector<std::int64_t> grown;
  for (std::size_t i = 0; i < P.size(); ++i) {
    Relaxing* gp = relaxOf[i];
    if (!gp) continue;
    Relaxing& g = *gp;
    g.grown = 0;
    if (g.pressed && g.waited < kMaxWaitFactor * g.steps) {
      ++g.waited;
      continue;
    }
    if (g.touched && budgetSpent(events_[g.event])) continue;  // held small: confined
    // Grow at the base rate while touching anything; a fragment that touches
    // nothing doubles its rate each step, up to kFreeGrowth of its radius
    // per step and half its clearance: growing costs energy only against a
    // contact.
    const double base = (g.fullRadius - g.placedRadius) / g.steps;
    g.rate = g.touched ? base : std::min(2 * g.rate, std::max(base, kFreeGrowth * g.fullRadius));
    const double step = g.touched ? g.rate : std::min(g.rate, std::max(base, 0.5 * clearance[i]));
    const double r = std::min(g.fullRadius, P.radius[i] + step);
    g.grown = r - P.radius[i];
    growth = std::max(growth, g.grown);
    P.radius[i] = r;
    if (r >= g.fullRadius) grown.push_back(P.id[i]);
  }
  // A neighbour list built with a skin stays valid while no two spheres
  // close in by more than the skin: growth counts as motion.
  grownSinceBuild_ += growth;
  if (grownSinceBuild_ > 0.25 * sim_.skin_) sim_.needRebuild_ = true;
  // The last step's growth still counts (accumulate); they leave the list after it.
  finished_ = std::move(grown);
}

void BreakageProcess::accumulate() {
  refreshIndex();
  if (units_.empty()) return;
  for (auto& kv : units_) kv.second.loading = false;
  const ParticleStore& P = sim_.particles_;
  const NeighborList& L = sim_.neighbors_;
  const WallContactList& W = sim_.wallContacts_;
  const double dt = sim_.dt_;
  auto relaxing = [&](std::size_t i) -> Relaxing* {
    if (relaxing_.empty()) return nullptr;
    const auto it = relaxing_.find(P.id[i]);
    return it == relaxing_.end() ? nullptr : &it->second;
  };
  // Growing fragments push on what they touch: F_n dr is the energy that
  // replacement puts in (docs/physics.md), booked to the fragment's event.
  for (auto& kv : relaxing_) kv.second.pressed = kv.second.touched = false;
  auto growthWork = [&](Relaxing* g, double fn, const Relaxing* other) {
    if (!g || !(fn > 0)) return;
    g->touched = true;
    Event& ev = events_[g->event];
    if (other && other->event == g->event) {
      ev.relaxationWork += fn * g->grown;
    } else {
      ev.externalWork += fn * g->grown;
      g->pressed = true;
    }
  };
  // The work of the normal force while the overlap grows, F_n d(delta),
  // shared by compliance (constructor), per unit mass. Force and velocity
  // are both of the end of the step: the power sampled at one instant
  // integrates a loading event (zero power at its start and at the deepest
  // overlap) to second order in the step.
  auto load = [&](Unit* u, double work, double share) {
    if (!u) return;
    u->event += work * share / u->mass;
    u->loading = true;
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    Unit* ui = unitOf_[i];
    for (std::uint32_t p = L.start[i]; p < L.start[i + 1]; ++p) {
      const std::uint32_t j = L.partner[p];
      Unit* uj = unitOf_[j];
      if (!ui && !uj) continue;
      const Vec3 d = P.position[i] - P.position[j];
      const double dist = norm(d);
      if (!(dist > 0) || dist >= P.radius[i] + P.radius[j]) continue;
      const Vec3 n = d / dist;
      const double fn = -dot(L.onSecond[L.reverseSlot[p]].force, n);  // on i, along n: > 0 pushes apart
      const double rate = -dot(P.velocity[i] - P.velocity[j], n);       // d(overlap)/dt
      Relaxing* gi = relaxing(i);
      Relaxing* gj = relaxing(j);
      growthWork(gi, fn, gj);
      growthWork(gj, fn, gi);
      if (!(fn > 0 && rate > 0)) continue;
      // The overlap rate is the centres' approach alone, not the growth.
      // A growing fragment takes no breakage energy until grown; what it
      // touches does.
      const double work = fn * rate * dt;
      const double ci = compliance_[static_cast<std::size_t>(P.material[i])];
      const double cj = compliance_[static_cast<std::size_t>(P.material[j])];
      if (!gi) load(ui, work, ci / (ci + cj));
      if (!gj) load(uj, work, cj / (ci + cj));
    }
    Relaxing* gi = relaxing(i);
    if (!ui) continue;
    for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k) {
      if (!W.active[k] || !(P.radius[i] > W.distance[k])) continue;
      const SurfaceRef& s = sim_.surfaces_[W.surface[k]];
      const Vec3& n = W.normal[k];
      const double fn = dot(W.force[k], n);
      if (gi) {
        growthWork(gi, fn, nullptr);
        continue;
      }
      const double rate = -dot(P.velocity[i] - wallVelocityAt(sim_.walls_[s.wall], W.point[k]), n);
      if (!(fn > 0 && rate > 0)) continue;
      const double ci = compliance_[static_cast<std::size_t>(P.material[i])];
      const double cw = compliance_[static_cast<std::size_t>(s.material)];
      load(ui, fn * rate * dt, ci / (ci + cw));
    }
  }
}

bool BreakageProcess::breaks(Unit& u, double& energy) const {
  const BreakageSpec& b = *sim_.scenario().templates[static_cast<std::size_t>(u.templ)].breakage;
  if (b.model == BreakageSpec::Model::Tavares) {
    // A stressing event breaks the particle once its specific energy
    // reaches the particle's (damaged) fracture energy (seed 000 eq. 3).
    if (u.event < u.fractureEnergy) return false;
    energy = u.event;
    return true;
  }
  // Ab-T10: events below e_min(L) cannot break it; above, seed 001 eq. (1)
  // with the cumulative energy against the particle's own draw.
  if (u.event < minimumSpecificEnergy(b.abT10, u.size)) return false;
  const double total = u.cumulative + u.event;
  if (breakageProbability(b.abT10, total, u.size) < u.threshold) return false;
  energy = total;
  return true;
}

void BreakageProcess::closeEvent(Unit& u) const {
  const BreakageSpec& b = *sim_.scenario().templates[static_cast<std::size_t>(u.templ)].breakage;
  if (b.model == BreakageSpec::Model::Tavares) {
    u.fractureEnergy = applyStressing(u.fractureEnergy, u.event, b.tavares.gamma).fractureEnergy;
  } else if (u.event >= minimumSpecificEnergy(b.abT10, u.size)) {
    u.cumulative += u.event;
  }
  u.event = 0;
  ++u.closedEvents;
}

void BreakageProcess::afterStep() {
  accumulate();
  std::vector<std::pair<std::int64_t, double>> broken;
  for (auto& [id, u] : units_) {
    if (relaxing_.count(id)) continue;
    double energy = 0;
    if (breaks(u, energy)) broken.emplace_back(id, energy);
    else if (!u.loading && u.event > 0) closeEvent(u);
  }
  if (broken.empty()) return;
  for (const auto& [id, energy] : broken) replace(id, units_.at(id), energy);
  std::sort(sim_.brokenIds_.begin(), sim_.brokenIds_.end());
  sim_.rebuild();  // drops the parents, lists the fragments
  for (const auto& kv : broken) units_.erase(kv.first);
  refreshIndex();
}

void BreakageProcess::replace(std::int64_t id, Unit& u, double energy) {
  const Scenario& s = sim_.scenario();
  const ParticleTemplate& t = s.templates[static_cast<std::size_t>(u.templ)];
  const BreakageSpec& b = *t.breakage;
  ParticleStore& P = sim_.particles_;
  BodyStore& B = sim_.bodies_;
  // The parent: its spheres, centre of mass, motion and this step's force.
  std::vector<Vec3> centres;
  std::vector<double> radii;
  Vec3 X, V, omega, force;
  if (sim_.rigid_) {
    const std::size_t body = u.index;
    for (std::uint32_t k = B.elementStart[body]; k < B.elementStart[body + 1]; ++k) {
      centres.push_back(P.position[B.elements[k]]);
      radii.push_back(P.radius[B.elements[k]]);
    }
    X = B.position[body], V = B.velocity[body], omega = B.omega[body], force = B.force[body];
  } else {
    const std::size_t i = u.index;
    centres = {P.position[i]};
    radii = {P.radius[i]};
    X = P.position[i], V = P.velocity[i], omega = P.omega[i], force = P.force[i];
  }
  const double M = u.mass;
  RandomStream rng(streamSeed(s.seed ^ kFragmentSalt, static_cast<std::uint64_t>(id)));
  Event ev;
  ev.time = sim_.time_;
  ev.parent = id;
  ev.templ = u.templ;
  ev.size = u.size;
  ev.mass = M;
  ev.energy = energy;
  ev.t10 = b.t10(energy);
  ++perTemplate_[u.templ].broken;
  FragmentSet fs = sampleFragments(b.distributionFor(ev.t10), u.size, M, b.minimumSize, rng);
  std::stable_sort(fs.fragments.begin(), fs.fragments.end(),
                   [](const Fragment& a, const Fragment& c) { return a.size > c.size; });

  // Place the fragments, shrunk, inside the parent's spheres without
  // overlapping each other (largest first; shrunk further where they do not
  // fit), and, at full size, clear of the walls and of the particles the
  // parent touches: the parent's contact lenses are not room to grow in.
  std::vector<std::pair<Vec3, double>> around;  // the parent's neighbours: centre, radius
  {
    const NeighborList& L = sim_.neighbors_;
    std::vector<std::uint32_t> own;
    if (sim_.rigid_)
      for (std::uint32_t k = B.elementStart[u.index]; k < B.elementStart[u.index + 1]; ++k) own.push_back(B.elements[k]);
    else
      own.push_back(static_cast<std::uint32_t>(u.index));
    for (std::uint32_t i : own) {
      for (std::uint32_t p = L.start[i]; p < L.start[i + 1]; ++p)
        around.emplace_back(P.position[L.partner[p]], P.radius[L.partner[p]]);
      for (std::uint32_t k = L.reverseStart[i]; k < L.reverseStart[i + 1]; ++k) {
        const std::uint32_t pair = L.reversePair[k];
        const auto first = static_cast<std::uint32_t>(std::upper_bound(L.start.begin(), L.start.end(), pair) -
                                                      L.start.begin() - 1);
        around.emplace_back(P.position[first], P.radius[first]);
      }
    }
  }
  auto clear = [&](const Vec3& c, double r) {
    if (sim_.touchesWall(c, r)) return false;
    for (const auto& [xn, rn] : around)
      if (norm2(c - xn) < (r + rn) * (r + rn)) return false;
    return true;
  };
  std::vector<double> volume(radii.size());
  double totalVolume = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) totalVolume += volume[k] = radii[k] * radii[k] * radii[k];
  const std::size_t nf = fs.fragments.size();
  std::vector<Vec3> x(nf);
  double scale = b.placedScale;
  for (int round = 0; round < kPlacementRounds; ++round) {
    const bool last = round + 1 == kPlacementRounds;
    bool all = true;
    for (std::size_t f = 0; f < nf && all; ++f) {
      const double full = 0.5 * fs.fragments[f].size, rf = scale * full;
      bool placed = false;
      for (int attempt = 0; attempt < kPlacementTries && !placed; ++attempt) {
        // A parent sphere by volume, then a point uniform in the ball in
        // which the full-size fragment stays inside that sphere.
        double pick = rng.uniform() * totalVolume;
        std::size_t e = 0;
        while (e + 1 < volume.size() && pick >= volume[e]) pick -= volume[e++];
        const double reach = std::max(0.0, radii[e] - full);
        Vec3 dir;
        do dir = Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        while (norm2(dir) > 1);
        x[f] = centres[e] + dir * reach;
        placed = clear(x[f], last ? rf : full);
        for (std::size_t g = 0; g < f && placed; ++g) {
          const double rr = rf + scale * 0.5 * fs.fragments[g].size;
          if (norm2(x[f] - x[g]) < rr * rr) placed = false;
        }
        // The last round keeps its last try: those fragments start
        // overlapping, and relaxing pushes them apart.
        if (last && attempt + 1 == kPlacementTries) placed = true;
      }
      all = placed;
    }
    if (all) break;
    scale *= 0.8;
  }
  // Their mass centre on the parent's, so the rigid motion conserves momentum.
  Vec3 mx;
  double mf = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    mx += x[f] * fs.fragments[f].mass;
    mf += fs.fragments[f].mass;
  }
  if (mf > 0)
    for (auto& xf : x) xf += X - mx / mf;

  double maxRadius = 0;
  for (const auto& f : fs.fragments) maxRadius = std::max(maxRadius, 0.5 * f.size);
  // Relaxation steps: growing over n steps pushes fragments apart at about
  // (1 - scale) r / (n dt); its kinetic energy per unit mass, half that
  // squared, kept below kRelaxationEnergyFraction of the event's energy.
  int steps = b.relaxationSteps;
  if (steps <= 0) {
    const double v = std::sqrt(2 * kRelaxationEnergyFraction * std::max(energy, 1e-300));
    const double n = (1 - scale) * maxRadius / (sim_.dt_ * v);
    steps = static_cast<int>(std::clamp(std::ceil(n), double(kMinRelaxationSteps), double(kMaxRelaxationSteps)));
  }
  const std::size_t eventIndex = events_.size();
  Vec3 momentum;
  for (std::size_t f = 0; f < nf; ++f) {
    const Vec3 v = V + cross(omega, x[f] - X);
    const std::size_t e = sim_.inserter_->addSphere(t.fragmentTemplate, fs.fragments[f].size, x[f], v, omega);
    const double full = P.radius[e];
    P.radius[e] = scale * full;
    const double m = sim_.rigid_ ? B.mass[P.body[e]] : P.mass[e];
    // The parent's whole force shared by the fragments' masses (the fines
    // leave with the parent's velocity): the next half kick gives them the
    // momentum it would have given the parent, so the partners' reaction
    // stays balanced.
    if (sim_.rigid_) {
      B.force[P.body[e]] = force * (m / mf);
      B.torque[P.body[e]] = Vec3{};
    } else {
      P.force[e] = force * (m / mf);
      P.torque[e] = Vec3{};
    }
    momentum += v * m;
    relaxing_[P.id[e]] = Relaxing{.fullRadius = full,
                                  .placedRadius = scale * full,
                                  .rate = (1 - scale) * full / steps,
                                  .steps = steps,
                                  .event = eventIndex};
  }
  ev.fragments = static_cast<long long>(nf);
  ev.growing = static_cast<int>(nf);
  ev.finesMass = fs.finesMass;
  const double p0 = norm(V) * M;
  ev.momentumError = p0 > 0 ? norm(momentum + V * fs.finesMass - V * M) / p0 : norm(momentum + V * fs.finesMass);
  finesMass_ += fs.finesMass;
  finesMomentum_ += V * fs.finesMass;
  events_.push_back(std::move(ev));
  sim_.brokenIds_.push_back(id);
}

nlohmann::json BreakageProcess::results() const {
  const ParticleStore& P = sim_.particles_;
  const BodyStore& B = sim_.bodies_;
  double present = 0;
  if (sim_.rigid_)
    for (double m : B.mass) present += m;
  else
    for (double m : P.mass) present += m;
  const double inserted = sim_.inserter_->insertedMass();
  const double left = sim_.removedMass_;
  double brokenMass = 0, eventEnergy = 0, relaxation = 0, external = 0, worstRelaxation = 0, worstMomentum = 0;
  long long fragments = 0, relaxed = 0;
  for (const auto& ev : events_) {
    brokenMass += ev.mass;
    fragments += ev.fragments;
    eventEnergy += ev.energy * ev.mass;
    worstMomentum = std::max(worstMomentum, ev.momentumError);
    if (ev.growing == 0) ++relaxed;
    // Work so far, relaxed or not: a confined event's fragments may never
    // reach full size, and what they put in counts all the same.
    relaxation += ev.relaxationWork;
    external += ev.externalWork;
    worstRelaxation = std::max(worstRelaxation, (ev.relaxationWork + ev.externalWork) / (ev.energy * ev.mass));
  }
  // Fragments held below full size because their event spent its budget.
  long long held = 0;
  double smallest = 1;
  for (std::size_t i = 0; i < P.size() && !relaxing_.empty(); ++i) {
    const auto it = relaxing_.find(P.id[i]);
    if (it == relaxing_.end() || !budgetSpent(events_[it->second.event])) continue;
    ++held;
    smallest = std::min(smallest, P.radius[i] / it->second.fullRadius);
  }
  long long damaged = 0;
  for (const auto& kv : units_) damaged += kv.second.closedEvents > 0 ? 1 : 0;
  nlohmann::json j;
  j["events"] = events_.size();
  j["broken_mass"] = brokenMass;
  j["fragments_created"] = fragments;
  j["fines_mass"] = finesMass_;
  j["fragments_relaxing"] = relaxing_.size();
  j["particles_with_damage"] = damaged;
  j["mass_balance"] = {{"inserted", inserted},
                       {"present", present},
                       {"fines", finesMass_},
                       {"left_domain", left},
                       {"relative_error", inserted > 0 ? std::abs(inserted - present - finesMass_ - left) / inserted
                                                       : 0.0}};
  j["momentum_max_relative_error"] = worstMomentum;
  j["fines_momentum"] = {finesMomentum_.x, finesMomentum_.y, finesMomentum_.z};
  // Per template: how many of its particles (fragments are their own
  // template, "<name>.fragments") were ever present, and how many broke.
  nlohmann::json by = nlohmann::json::object();
  for (const auto& [t, c] : perTemplate_)
    by[sim_.scenario().templates[static_cast<std::size_t>(t)].name] = {
        {"particles", c.particles},
        {"broken", c.broken},
        {"fraction_broken", c.particles > 0 ? double(c.broken) / double(c.particles) : 0.0}};
  j["by_template"] = by;
  j["relaxation"] = {{"events_relaxed", relaxed},
                     {"energy_added", relaxation},
                     {"work_against_other_contacts", external},
                     {"event_energy", eventEnergy},
                     {"max_fraction_of_event_energy", worstRelaxation},
                     {"budget_fraction", kRelaxationBudget},
                     {"fragments_held_small", held},
                     {"held_radius_fraction_min", held > 0 ? nlohmann::json(smallest) : nlohmann::json(nullptr)}};
  return j;
}

std::string BreakageProcess::eventsCsv() const {
  std::string out =
      "time,parent_id,template,size,mass,specific_energy,t10,fragments,fines_mass,momentum_error,relaxation_work,external_work\n";
  for (const auto& ev : events_)
    out += fmt::format("{:.9g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.9g},{:.3g},{:.6g},{:.6g}\n", ev.time, ev.parent,
                       sim_.scenario().templates[static_cast<std::size_t>(ev.templ)].name, ev.size, ev.mass,
                       ev.energy, ev.t10, ev.fragments, ev.finesMass, ev.momentumError, ev.relaxationWork, ev.externalWork);
  return out;
}

void BreakageProcess::save(BinaryWriter& w) const {
  // JSON numbers are written in shortest round-trip form: bit-identical on restore.
  nlohmann::json j;
  nlohmann::json units = nlohmann::json::array();
  for (const auto& [id, u] : units_)
    units.push_back({id, u.templ, u.size, u.mass, u.fractureEnergy, u.threshold, u.cumulative, u.event,
                     u.closedEvents});
  nlohmann::json relax = nlohmann::json::array();
  for (const auto& [id, g] : relaxing_)
    relax.push_back({id, g.fullRadius, g.placedRadius, g.rate, g.steps, g.event, g.grown, g.waited, g.pressed, g.touched});
  nlohmann::json events = nlohmann::json::array();
  for (const auto& ev : events_)
    events.push_back({ev.time, ev.parent, ev.templ, ev.size, ev.mass, ev.energy, ev.t10, ev.fragments, ev.finesMass,
                      ev.momentumError, ev.relaxationWork, ev.externalWork, ev.growing});
  j["units"] = units;
  j["relaxing"] = relax;
  j["events"] = events;
  j["fines_mass"] = finesMass_;
  j["fines_momentum"] = {finesMomentum_.x, finesMomentum_.y, finesMomentum_.z};
  j["grown"] = {grownSinceBuild_, grownAtRebuild_};
  j["finished"] = finished_;
  nlohmann::json counts = nlohmann::json::array();
  for (const auto& [t, c] : perTemplate_) counts.push_back({t, c.particles, c.broken});
  j["per_template"] = counts;
  w.str(j.dump());
}

void BreakageProcess::load(BinaryReader& r) {
  const nlohmann::json j = nlohmann::json::parse(r.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) r.fail("a breakage state that is not JSON");
  try {
    units_.clear();
    relaxing_.clear();
    events_.clear();
    const auto nTemplates = static_cast<long long>(sim_.scenario().templates.size());
    for (const auto& u : j.at("units")) {
      Unit x;
      x.templ = u.at(1).get<int>();
      if (x.templ < 0 || x.templ >= nTemplates || !sim_.scenario().templates[static_cast<std::size_t>(x.templ)].breakage)
        r.fail("a breakage state for a template that cannot break");
      x.size = u.at(2), x.mass = u.at(3), x.fractureEnergy = u.at(4), x.threshold = u.at(5);
      x.cumulative = u.at(6), x.event = u.at(7), x.closedEvents = u.at(8);
      if (!(x.size > 0 && x.mass > 0)) r.fail("a breakable particle without size or mass");
      units_[u.at(0).get<std::int64_t>()] = x;
    }
    for (const auto& e : j.at("events")) {
      Event ev;
      ev.time = e.at(0), ev.parent = e.at(1), ev.templ = e.at(2), ev.size = e.at(3), ev.mass = e.at(4);
      ev.energy = e.at(5), ev.t10 = e.at(6), ev.fragments = e.at(7), ev.finesMass = e.at(8);
      ev.momentumError = e.at(9), ev.relaxationWork = e.at(10), ev.externalWork = e.at(11), ev.growing = e.at(12);
      if (ev.templ < 0 || ev.templ >= nTemplates) r.fail("a breakage event of an unknown template");
      events_.push_back(std::move(ev));
    }
    for (const auto& g : j.at("relaxing")) {
      Relaxing x;
      x.fullRadius = g.at(1), x.placedRadius = g.at(2), x.rate = g.at(3), x.steps = g.at(4), x.event = g.at(5);
      x.grown = g.at(6), x.waited = g.at(7), x.pressed = g.at(8), x.touched = g.at(9);
      if (x.event >= events_.size() || x.steps < 1) r.fail("a relaxing fragment of no breakage event");
      relaxing_[g.at(0).get<std::int64_t>()] = x;
    }
    finesMass_ = j.at("fines_mass");
    const auto& fm = j.at("fines_momentum");
    finesMomentum_ = Vec3{fm.at(0), fm.at(1), fm.at(2)};
    grownSinceBuild_ = j.at("grown").at(0);
    grownAtRebuild_ = j.at("grown").at(1);
    finished_ = j.at("finished").get<std::vector<std::int64_t>>();
    perTemplate_.clear();
    for (const auto& c : j.at("per_template")) {
      const int t = c.at(0);
      if (t < 0 || t >= nTemplates) r.fail("a breakage count of an unknown template");
      perTemplate_[t] = TemplateCount{c.at(1).get<long long>(), c.at(2).get<long long>()};
    }
    for (std::int64_t id : finished_)
      if (!relaxing_.count(id)) r.fail("a grown fragment that is not relaxing");
  } catch (const nlohmann::json::exception&) {
    r.fail("a breakage state with missing or mistyped fields");
  }
  indexedAtRebuild_ = -1;
}

}  // namespace grist
