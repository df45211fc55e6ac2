#include "grist/sim/inserter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grist/core/constants.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

// kMaxRandomFill (scenario.hpp): the parser refuses over-full regions; the
// check below repeats it for scenarios built in code.

Inserter::Inserter(Simulation& sim) : sim_(sim) {
  const Scenario& s = sim.scenario();
  double dmax = 0;
  for (const auto& t : s.templates) dmax = std::max(dmax, t.diameter.maxDiameter());
  cell_ = dmax > 0 ? dmax : 1.0;
  for (std::size_t k = 0; k < s.inserts.size(); ++k) {
    State st;
    st.rng = RandomStream(streamSeed(s.seed, k));
    states_.push_back(st);
    const InsertSpec& in = s.inserts[k];
    if (in.region && (in.mode == InsertSpec::Mode::Count || in.mode == InsertSpec::Mode::Mass)) {
      const double meanV = s.templates[in.particleTemplate].diameter.meanVolume();
      const double solid = in.mode == InsertSpec::Mode::Count
                               ? static_cast<double>(in.count) * meanV
                               : in.mass / s.materials[s.templates[in.particleTemplate].material].density;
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
  SurfaceHit hit;
  for (const auto& s : sim_.surfaces())
    if (closestPoint(s.surface, c, r, hit) && hit.distance < r) return true;
  return false;
}

bool Inserter::tryPlace(const InsertSpec& in, State& st, double d) {
  const Region& g = *in.region;
  const double r = 0.5 * d;
  for (int attempt = 0; attempt < in.maxAttempts; ++attempt) {
    Vec3 c;
    if (g.kind == Region::Kind::Box) {
      for (int a = 0; a < 3; ++a) {
        const double lo = g.min[a] + r, hi = g.max[a] - r;
        c[a] = lo < hi ? st.rng.uniform(lo, hi) : 0.5 * (g.min[a] + g.max[a]);
      }
    } else {
      const double rho = std::max(0.0, g.radius - r) * std::sqrt(st.rng.uniform());
      const double phi = 2 * kPi * st.rng.uniform();
      const double h = st.rng.uniform(std::min(r, 0.5 * g.length), std::max(g.length - r, 0.5 * g.length));
      const Vec3 e1 = anyPerpendicular(g.axis), e2 = cross(g.axis, e1);
      c = g.base + g.axis * h + e1 * (rho * std::cos(phi)) + e2 * (rho * std::sin(phi));
    }
    if (overlapsAnything(c, r)) continue;
    const ParticleTemplate& t = sim_.scenario().templates[in.particleTemplate];
    const Material& m = sim_.scenario().materials[t.material];
    const std::size_t idx = sim_.particles_.add(sim_.nextId_++, in.particleTemplate, t.material, r, m.density, c,
                                                in.velocity, in.angularVelocity);
    sim_.positionAtBuild_.push_back(c);
    addToHash(static_cast<std::uint32_t>(idx));
    ++st.done;
    st.massDone += m.density * sphereVolume(r);
    ++total_;
    return true;
  }
  return false;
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
        const double d = in.diameters.empty() ? tpl.diameter.sample(st.rng) : in.diameters[p];
        sim_.particles_.add(sim_.nextId_++, in.particleTemplate, tpl.material, 0.5 * d, mat.density,
                            in.positions[p], in.velocities[p], in.angularVelocities[p]);
        sim_.positionAtBuild_.push_back(in.positions[p]);
        ++total_;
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
        const double d = tpl.diameter.sample(st.rng);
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
    const double meanMass = mat.density * tpl.diameter.meanVolume();
    for (;;) {
      const bool countCapped = in.count > 0 && st.done >= in.count;
      const bool massCapped = in.mass > 0 && st.massDone >= in.mass;
      const bool behind = in.rateIsMass ? st.massDone + 0.5 * meanMass < in.rate * elapsed
                                        : static_cast<double>(st.done) < std::floor(in.rate * elapsed + 1e-9);
      if (countCapped || massCapped) { st.finished = true; break; }
      if (!behind) break;
      const double d = tpl.diameter.sample(st.rng);
      if (!place(d)) break;
      any = true;
    }
    const double target = in.rateIsMass ? in.rate * elapsed / meanMass : std::floor(in.rate * elapsed + 1e-9);
    st.deficit = std::max(0LL, static_cast<long long>(target) - st.done);
    if (in.stop > 0 && t >= in.stop) st.finished = true;
  }
  return any;
}

}  // namespace grist
