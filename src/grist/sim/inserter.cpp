#include "grist/sim/inserter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grist/core/constants.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

// kMaxRandomFill (scenario.hpp): the parser refuses over-full regions; the
// check below repeats it for scenarios built in code.

Inserter::Inserter(Simulation& sim) : sim_(sim) {
  const Scenario& s = sim.scenario();
  double dmax = 0;
  for (const auto& t : s.templates) dmax = std::max(dmax, t.maxElementDiameter());
  cell_ = dmax > 0 ? dmax : 1.0;
  for (std::size_t k = 0; k < s.inserts.size(); ++k) {
    State st;
    st.rng = RandomStream(streamSeed(s.seed, k));
    states_.push_back(st);
    const InsertSpec& in = s.inserts[k];
    if (in.region && (in.mode == InsertSpec::Mode::Count || in.mode == InsertSpec::Mode::Mass)) {
      const double meanV = s.templates[in.particleTemplate].meanVolume();
      const double solid = in.mode == InsertSpec::Mode::Count
                               ? static_cast<double>(in.count) * meanV
                               : in.mass / s.templates[in.particleTemplate].density(
                                             s.materials[s.templates[in.particleTemplate].material]);
      const double fill = solid / in.region->volume();
      if (fill > kMaxRandomFill)
        throw Error(in.where, fmt::format("a region that random placement can fill (solid fraction <= {})",
                                          kMaxRandomFill),
                    fmt::format("a request for solid fraction {:.3f} ({:.4g} m3 of particles in {:.4g} m3)", fill,
                                solid, in.region->volume()),
                    "enlarge the region, insert fewer particles, or insert by rate");
    }
  }
}

std::uint64_t Inserter::key(int x, int y, int z) const {
  const auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20))); };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

void Inserter::addToHash(std::uint32_t i) {
  const Vec3& p = sim_.particles().position[i];
  hash_[key(static_cast<int>(std::floor(p.x / cell_)), static_cast<int>(std::floor(p.y / cell_)),
            static_cast<int>(std::floor(p.z / cell_)))]
      .push_back(i);
}

void Inserter::buildHash() {
  hash_.clear();
  for (std::uint32_t i = 0; i < sim_.particles().size(); ++i) addToHash(i);
}

bool Inserter::overlapsAnything(const Vec3& c, double r) const {
  const ParticleStore& P = sim_.particles();
  const int cx = static_cast<int>(std::floor(c.x / cell_)), cy = static_cast<int>(std::floor(c.y / cell_)),
            cz = static_cast<int>(std::floor(c.z / cell_));
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = hash_.find(key(cx + dx, cy + dy, cz + dz));
        if (it == hash_.end()) continue;
        for (std::uint32_t j : it->second) {
          const double rr = r + P.radius[j];
          if (norm2(c - P.position[j]) < rr * rr) return true;
        }
      }
  return sim_.touchesWall(c, r);
}

Quat Inserter::orientationFor(const InsertSpec& in, State& st) {
  if (in.orientation) return *in.orientation;
  // Uniform random rotation (Shoemake 1992, "Uniform random rotations").
  const double u1 = st.rng.uniform(), u2 = 2 * kPi * st.rng.uniform(), u3 = 2 * kPi * st.rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Quat{a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)}.normalized();
}

bool Inserter::fits(const BodyGeometry& g, const Vec3& c, const Quat& q) const {
  for (std::size_t k = 0; k < g.radii.size(); ++k)
    if (overlapsAnything(c + q.rotate(g.offsets[k]), g.radii[k])) return false;
  return true;
}

std::size_t Inserter::place(int templ, const BodyGeometry& g, const Vec3& c, const Quat& q, const Vec3& v,
                            const Vec3& w, bool hash) {
  ParticleStore& P = sim_.particles_;
  const ParticleTemplate& t = sim_.scenario().templates[static_cast<std::size_t>(templ)];
  const std::int64_t id = sim_.nextId_++;
  if (sim_.rigid_) {
    BodyStore& B = sim_.bodies_;
    const auto b = static_cast<std::uint32_t>(B.add(id, templ, g.mass, g.principalInertia, c, q, v, w));
    // Elements carry the body's mass and smallest principal moment for the
    // contact law (m*, rolling limits).
    const double iMin = std::min({g.principalInertia.x, g.principalInertia.y, g.principalInertia.z});
    const std::size_t first = P.size();
    for (std::size_t k = 0; k < g.radii.size(); ++k) {
      const Vec3 x = c + q.rotate(g.offsets[k]);
      const std::size_t e = P.addElement(id, templ, t.material, g.radii[k], g.mass, iMin, b, g.offsets[k], x);
      sim_.positionAtBuild_.push_back(x);
      if (hash) addToHash(static_cast<std::uint32_t>(e));
    }
    sim_.placeElements(first);
    return first;
  }
  if (t.isBonded()) {
    // A bonded grain: each sphere a free body of its own mass and inertia,
    // moving with the grain's rigid motion; bonds between the spheres whose
    // surfaces are within the gap (bond_layout.hpp), at rest at this length.
    const double rho = t.density(sim_.scenario().materials[t.material]);
    std::vector<std::int64_t> ids(g.radii.size());
    const std::size_t first = P.size();
    for (std::size_t k = 0; k < g.radii.size(); ++k) {
      ids[k] = k == 0 ? id : sim_.nextId_++;
      const Vec3 arm = q.rotate(g.offsets[k]);
      const std::size_t e = P.add(ids[k], templ, t.material, g.radii[k], rho, c + arm, v + cross(w, arm), w);
      sim_.positionAtBuild_.push_back(c + arm);
      if (hash) addToHash(static_cast<std::uint32_t>(e));
    }
    for (const BondPair& bp : bondPairs(g.offsets, g.radii, t.bonds->radiusFraction, t.bonds->gap)) {
      Bond bond;
      bond.a = ids[bp.a];
      bond.b = ids[bp.b];
      bond.templateId = templ;
      bond.length0 = bp.length;
      bond.radius = bp.radius;
      sim_.bonds_.add(bond);
    }
    return first;
  }
  const std::size_t e =
      P.add(id, templ, t.material, g.radii[0], t.density(sim_.scenario().materials[t.material]), c, v, w);
  sim_.positionAtBuild_.push_back(c);
  if (hash) addToHash(static_cast<std::uint32_t>(e));
  return e;
}

void Inserter::commit(const InsertSpec& in, State& st, const BodyGeometry& g, const Vec3& c, const Quat& q,
                      const Vec3& v, const Vec3& w) {
  place(in.particleTemplate, g, c, q, v, w, true);
  ++st.done;
  st.massDone += g.mass;
  ++total_;
}

std::size_t Inserter::addSphere(int templ, double diameter, const Vec3& c, const Vec3& v, const Vec3& w) {
  const ParticleTemplate& t = sim_.scenario().templates[static_cast<std::size_t>(templ)];
  return place(templ, t.bodyAt(diameter, sim_.scenario().materials[t.material]), c, Quat{}, v, w, false);
}

double Inserter::insertedMass() const {
  double m = 0;
  for (const auto& s : states_) m += s.massDone;
  return m;
}

bool Inserter::tryPlace(const InsertSpec& in, State& st, double size) {
  const Region& reg = *in.region;
  const ParticleTemplate& t = sim_.scenario().templates[in.particleTemplate];
  const BodyGeometry g = t.bodyAt(size, sim_.scenario().materials[t.material]);
  const double r = g.boundingRadius;
  for (int attempt = 0; attempt < in.maxAttempts; ++attempt) {
    Vec3 c;
    if (reg.kind == Region::Kind::Box) {
      for (int a = 0; a < 3; ++a) {
        const double lo = reg.min[a] + r, hi = reg.max[a] - r;
        c[a] = lo < hi ? st.rng.uniform(lo, hi) : 0.5 * (reg.min[a] + reg.max[a]);
      }
    } else {
      const double rho = std::max(0.0, reg.radius - r) * std::sqrt(st.rng.uniform());
      const double phi = 2 * kPi * st.rng.uniform();
      const double h =
          st.rng.uniform(std::min(r, 0.5 * reg.length), std::max(reg.length - r, 0.5 * reg.length));
      const Vec3 e1 = anyPerpendicular(reg.axis), e2 = cross(reg.axis, e1);
      c = reg.base + reg.axis * h + e1 * (rho * std::cos(phi)) + e2 * (rho * std::sin(phi));
    }
    const Quat q = t.isClump() ? orientationFor(in, st) : Quat{};
    if (!fits(g, c, q)) continue;
    commit(in, st, g, c, q, in.velocity, in.angularVelocity);
    return true;
  }
  return false;
}

void Inserter::save(BinaryWriter& w) const {
  w.pod<std::int64_t>(total_);
  w.pod<std::uint64_t>(states_.size());
  for (const auto& s : states_) {
    w.str(s.rng.state());
    w.pod<std::int64_t>(s.done);
    w.pod(s.massDone);
    w.pod<std::uint8_t>(s.finished ? 1 : 0);
    w.pod(s.lastBatch);
    w.pod<std::int64_t>(s.deficit);
  }
}

void Inserter::restore(BinaryReader& r, const std::vector<bool>& keep) {
  total_ = r.pod<std::int64_t>();
  const auto stored = r.pod<std::uint64_t>();
  if (stored != keep.size()) r.fail("a different number of insertions than the checkpoint's scenario description");
  for (std::uint64_t k = 0; k < stored; ++k) {
    State s;
    if (!s.rng.setState(r.str())) r.fail("an insertion's random stream that does not read back");
    s.done = r.pod<std::int64_t>();
    s.massDone = r.pod<double>();
    s.finished = r.pod<std::uint8_t>() != 0;
    s.lastBatch = r.pod<double>();
    s.deficit = r.pod<std::int64_t>();
    // Counts within the particle limit; the batch clock finite.
    if (s.done < 0 || s.deficit < 0 || s.done > kMaxParticles || s.deficit > kMaxParticles ||
        !(std::isfinite(s.massDone) && s.massDone >= 0) || !std::isfinite(s.lastBatch))
      r.fail("an insertion's progress out of range");
    if (keep[k] && k < states_.size()) states_[k] = s;
  }
  if (total_ < 0 || total_ > kMaxParticles) r.fail("an inserted-particle count out of range");
  hash_.clear();
}

bool Inserter::begun(std::size_t k, double t) const {
  const InsertSpec& in = sim_.scenario().inserts[k];
  const State& st = states_[k];
  return t + 1e-12 >= in.start || st.done > 0 || st.massDone > 0 || st.finished;
}

long long Inserter::pending() const {
  long long p = 0;
  for (const auto& s : states_) p += s.deficit;
  return p;
}

bool Inserter::insertDue(double t) {
  const Scenario& s = sim_.scenario();
  bool any = false;
  bool hashBuilt = false;
  for (std::size_t k = 0; k < s.inserts.size(); ++k) {
    const InsertSpec& in = s.inserts[k];
    State& st = states_[k];
    if (st.finished || t + 1e-12 < in.start) continue;
    const ParticleTemplate& tpl = s.templates[in.particleTemplate];
    const Material& mat = s.materials[tpl.material];
    if (in.mode == InsertSpec::Mode::Explicit) {
      for (std::size_t p = 0; p < in.positions.size(); ++p) {
        const double size = in.diameters.empty() ? tpl.sizes().sample(st.rng) : in.diameters[p];
        const Quat q = !in.orientations.empty() ? in.orientations[p]
                       : tpl.isClump()          ? orientationFor(in, st)
                                                : Quat{};
        commit(in, st, tpl.bodyAt(size, mat), in.positions[p], q, in.velocities[p], in.angularVelocities[p]);
      }
      st.finished = any = true;
      hashBuilt = false;
      continue;
    }
    if (in.mode == InsertSpec::Mode::Rate && st.lastBatch >= 0 && t - st.lastBatch < kRateBatchInterval - 1e-12)
      continue;
    if (!hashBuilt) {
      buildHash();
      hashBuilt = true;
    }
    auto place = [&](double d) { return tryPlace(in, st, d); };
    if (in.mode == InsertSpec::Mode::Count || in.mode == InsertSpec::Mode::Mass) {
      for (;;) {
        if (in.mode == InsertSpec::Mode::Count && st.done >= in.count) break;
        if (in.mode == InsertSpec::Mode::Mass && st.massDone >= in.mass) break;
        const double d = tpl.sizes().sample(st.rng);
        if (!place(d))
          throw Error(in.where, "room in the region for every particle",
                      fmt::format("no free spot for particle {} after {} random tries ({} placed)", st.done + 1,
                                  in.maxAttempts, st.done),
                      "enlarge the region, insert fewer particles, or insert by rate");
      }
      st.finished = true;
      any = true;
      continue;
    }
    // Rate: bring the inserted amount up to rate * elapsed time; what does not
    // fit now is retried at the next batch.
    st.lastBatch = t;
    const double elapsed = (in.stop > 0 ? std::min(t, in.stop) : t) - in.start;
    const double meanMass = tpl.density(mat) * tpl.meanVolume();
    for (;;) {
      const bool countCapped = in.count > 0 && st.done >= in.count;
      const bool massCapped = in.mass > 0 && st.massDone >= in.mass;
      const bool behind = in.rateIsMass ? st.massDone + 0.5 * meanMass < in.rate * elapsed
                                        : static_cast<double>(st.done) < std::floor(in.rate * elapsed + 1e-9);
      if (countCapped || massCapped) { st.finished = true; break; }
      if (!behind) break;
      const double d = tpl.sizes().sample(st.rng);
      if (!place(d)) break;
      any = true;
    }
    const double target = in.rateIsMass ? in.rate * elapsed / meanMass : std::floor(in.rate * elapsed + 1e-9);
    if (in.stop > 0 && t >= in.stop) st.finished = true;
    // A finished insertion (capped, or past its stop) owes nothing.
    st.deficit = st.finished ? 0 : std::max(0LL, static_cast<long long>(target) - st.done);
  }
  return any;
}

}  // namespace grist
