#include "grist/sim/bond_store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "grist/core/parallel.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/shape/particle_template.hpp"
#include "grist/sim/checkpoint_fields.hpp"

namespace grist {

namespace {
constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
}

void BondStore::index(const std::vector<std::int64_t>& ids, double t) {
  std::int64_t maxId = -1;
  for (const std::int64_t id : ids) maxId = std::max(maxId, id);
  for (const Bond& b : bonds) maxId = std::max({maxId, b.a, b.b});
  std::vector<std::uint32_t> at(static_cast<std::size_t>(maxId + 1), kGone);  // ids are dense: 0..nextId
  for (std::size_t i = 0; i < ids.size(); ++i) at[static_cast<std::size_t>(ids[i])] = static_cast<std::uint32_t>(i);
  const std::size_t nb = bonds.size(), n = ids.size();
  ia_.resize(nb);
  ib_.resize(nb);
  slot_.assign(nb, BondForces{});
  refStart_.assign(n + 1, 0);
  for (std::size_t k = 0; k < nb; ++k) {
    Bond& b = bonds[k];
    ia_[k] = at[static_cast<std::size_t>(b.a)];
    ib_[k] = at[static_cast<std::size_t>(b.b)];
    if (b.broken) continue;
    if (ia_[k] == kGone || ib_[k] == kGone) {  // a sphere left the domain: the bond goes with it
      b.broken = 1;
      b.brokenAt = t;
      ++broken;
      continue;
    }
    ++refStart_[ia_[k] + 1];
    ++refStart_[ib_[k] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) refStart_[i + 1] += refStart_[i];
  refs_.resize(refStart_[n]);
  std::vector<std::uint32_t> fill(refStart_.begin(), refStart_.end() - 1);
  for (std::size_t k = 0; k < nb; ++k) {
    if (bonds[k].broken) continue;
    refs_[fill[ia_[k]]++] = static_cast<std::uint32_t>(2 * k);
    refs_[fill[ib_[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
  }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> BondStore::exclusions(bool markIntact) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    Bond& b = bonds[k];
    if (markIntact) b.excluded = b.broken ? 0 : 1;
    if (!b.excluded || ia_[k] == kGone || ib_[k] == kGone) continue;
    out.emplace_back(std::min(ia_[k], ib_[k]), std::max(ia_[k], ib_[k]));
  }
  return out;
}

long long BondStore::apply(ParticleStore& P, const std::vector<ParticleTemplate>& templates, double dt, double t) {
  const long long nb = static_cast<long long>(bonds.size());
  long long failed = 0;
#pragma omp parallel for schedule(static) reduction(+ : failed) if (worthThreads(static_cast<std::size_t>(nb)))
  for (long long k = 0; k < nb; ++k) {
    Bond& b = bonds[k];
    BondForces& out = slot_[k];
    if (b.broken) {
      out = BondForces{};
      continue;
    }
    const std::uint32_t i = ia_[k], j = ib_[k];
    const Vec3 d = P.position[j] - P.position[i];
    BondMotion m;
    m.length = norm(d);
    m.normal = m.length > 0 ? d / m.length : Vec3{0, 0, 1};
    m.dt = dt;
    // The bond's centre sits in the middle of the gap (or overlap) between the surfaces.
    const double half = 0.5 * (m.length - P.radius[i] - P.radius[j]);
    const double armA = P.radius[i] + half, armB = P.radius[j] + half;
    const Vec3 va = P.velocity[i] + cross(P.omega[i], m.normal * armA);
    const Vec3 vb = P.velocity[j] + cross(P.omega[j], m.normal * (-armB));
    const Vec3 vrel = vb - va;
    m.shearVelocity = vrel - m.normal * dot(vrel, m.normal);
    m.relativeOmega = P.omega[j] - P.omega[i];
    const BondSection s = bondSection(b.radius);
    const BondParams& p = templates[static_cast<std::size_t>(b.templateId)].bonds->params;
    advanceBond(b.load, m, s, p, b.length0);
    if (bondFails(bondStress(b.load, s), p)) {  // instant failure: no force from this step on
      b.broken = 1;
      b.brokenAt = t;
      out = BondForces{};
      ++failed;
      continue;
    }
    out = bondForces(b.load, m.normal, armA, armB);
  }
  const long long n = static_cast<long long>(P.size());
#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
  for (long long i = 0; i < n; ++i) {
    Vec3 f, tq;
    for (std::uint32_t r = refStart_[i]; r < refStart_[i + 1]; ++r) {
      const BondForces& s = slot_[refs_[r] >> 1];
      if (refs_[r] & 1u) f += s.forceB, tq += s.torqueB;
      else f += s.forceA, tq += s.torqueA;
    }
    P.force[i] += f;
    P.torque[i] += tq;
  }
  broken += failed;
  if (failed > 0) pendingRebuild = true;
  return failed;
}

std::vector<BondedPiece> BondStore::fragments(const ParticleStore& P,
                                           const std::vector<ParticleTemplate>& templates) const {
  const std::size_t n = P.size();
  std::vector<std::uint32_t> root(n);
  for (std::uint32_t i = 0; i < n; ++i) root[i] = i;
  auto find = [&](std::uint32_t x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (bonds[k].broken || ia_[k] == kGone || ib_[k] == kGone) continue;
    const std::uint32_t a = find(ia_[k]), b = find(ib_[k]);
    if (a != b) root[std::max(a, b)] = std::min(a, b);
  }
  std::vector<BondedPiece> out;
  std::vector<std::int64_t> firstId;
  std::vector<std::uint32_t> slotOf(n, kGone);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!templates[static_cast<std::size_t>(P.templateId[i])].isBonded()) continue;
    const std::uint32_t r = find(i);
    if (slotOf[r] == kGone) {
      slotOf[r] = static_cast<std::uint32_t>(out.size());
      out.push_back({});
      firstId.push_back(P.id[i]);
    }
    BondedPiece& f = out[slotOf[r]];
    ++f.spheres;
    f.mass += P.mass[i];
    f.volume += 4.0 / 3.0 * 3.14159265358979323846 * P.radius[i] * P.radius[i] * P.radius[i];
    firstId[slotOf[r]] = std::min(firstId[slotOf[r]], P.id[i]);
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (out[a].mass != out[b].mass) return out[a].mass > out[b].mass;
    if (out[a].spheres != out[b].spheres) return out[a].spheres > out[b].spheres;
    return firstId[a] < firstId[b];
  });
  std::vector<BondedPiece> sorted;
  sorted.reserve(out.size());
  for (std::size_t k : order) {
    BondedPiece f = out[k];
    f.size = std::cbrt(6.0 * f.volume / 3.14159265358979323846);
    sorted.push_back(f);
  }
  return sorted;
}

void BondStore::save(BinaryWriter& w) const {
  w.pod<std::int64_t>(broken);
  w.pod<std::uint8_t>(pendingRebuild ? 1 : 0);
  w.pod<std::uint64_t>(bonds.size());
  for (const Bond& b : bonds) {  // field by field (checkpoint_fields.hpp)
    w.pod(b.a);
    w.pod(b.b);
    w.pod(b.templateId);
    w.pod(b.broken);
    w.pod(b.excluded);
    w.pod(b.length0);
    w.pod(b.radius);
    w.pod(b.brokenAt);
    w.pod(b.load.normalForce);
    writeField(w, b.load.shearForce);
    w.pod(b.load.twistMoment);
    writeField(w, b.load.bendingMoment);
  }
}

void BondStore::load(BinaryReader& r, const std::vector<ParticleTemplate>& templates, std::int64_t nextId) {
  broken = r.pod<std::int64_t>();
  const auto pending = r.pod<std::uint8_t>();
  if (pending > 1) r.fail("a pending-rebuild flag other than 0 or 1");
  pendingRebuild = pending == 1;
  const auto nb = r.pod<std::uint64_t>();
  constexpr std::size_t kBondBytes = 8 + 8 + 4 + 1 + 1 + 8 * 4 + 24 + 8 + 24;
  if (nb > r.remaining() / kBondBytes) r.fail("a bond list longer than the file");
  bonds.assign(nb, Bond{});
  long long brokenSeen = 0;
  for (Bond& b : bonds) {
    b.a = r.pod<std::int64_t>();
    b.b = r.pod<std::int64_t>();
    b.templateId = r.pod<std::int32_t>();
    b.broken = r.pod<std::uint8_t>();
    b.excluded = r.pod<std::uint8_t>();
    b.length0 = r.pod<double>();
    b.radius = r.pod<double>();
    b.brokenAt = r.pod<double>();
    b.load.normalForce = r.pod<double>();
    readField(r, b.load.shearForce);
    b.load.twistMoment = r.pod<double>();
    readField(r, b.load.bendingMoment);
    const bool finite = std::isfinite(b.length0) && std::isfinite(b.radius) && std::isfinite(b.brokenAt) &&
                        std::isfinite(b.load.normalForce) && isFinite(b.load.shearForce) &&
                        std::isfinite(b.load.twistMoment) && isFinite(b.load.bendingMoment);
    if (b.a < 0 || b.b < 0 || b.a >= nextId || b.b >= nextId || b.a == b.b || b.broken > 1 || b.excluded > 1 ||
        b.templateId < 0 || static_cast<std::size_t>(b.templateId) >= templates.size() ||
        !templates[static_cast<std::size_t>(b.templateId)].isBonded() || !finite || !(b.radius > 0) ||
        !(b.length0 > 0) || (b.excluded && b.broken && !pendingRebuild))
      r.fail("a bond out of range (ids, template, flags or loads)");
    brokenSeen += b.broken;
  }
  if (brokenSeen != broken) r.fail(fmt::format("{} broken bonds where the count says {}", brokenSeen, broken));
}

}  // namespace grist
