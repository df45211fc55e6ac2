// The pair loop's eight-lane Hertz-Mindlin law (hertz_mindlin_lanes.hpp)
// against the contact law one contact at a time: the geometry of each pair
// is built here from its positions and velocities by the textbook formulas
// (normal from j to i, overlap, contact-point velocity with arms r - d/2,
// R* and m* as harmonic means), and evaluateContact, whose forces
// test_contact_kernel checks against the closed forms of seed 002 eq. (1),
// (2), (6), (8), the constant-torque rolling spring and the EPSD spring and
// dashpot, gives the expected force, torques and springs, without rolling
// resistance and with either rolling model. Thirteen
// contacts (one full group of eight and a tail of five), two materials with
// their own moduli, damping, friction, clipping, rolling lever arm and
// rolling damping, springs empty, loaded and sliding, rolling springs below
// and on their cap (EPSD's dashpot acts only below it),
// and first members that own two contacts each.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "grist/contact/contact_kernel.hpp"
#include "grist/sim/hertz_mindlin_lanes.hpp"

using namespace grist;

namespace {

constexpr int kContacts = 13;
constexpr int kFirsts = 7;  // contact k's first member is k / 2
constexpr double kDt = 2e-5;

template <class List, class M>
auto& slotOf(PairParams& p) {
  if constexpr (std::is_same_v<List, NormalModels>) return std::get<IndexIn<List, M>::value>(p.normal);
  else if constexpr (std::is_same_v<List, RollingModels>) return std::get<IndexIn<List, M>::value>(p.rolling);
  else return std::get<IndexIn<List, M>::value>(p.tangential);
}

PairParams params(double eStar, double gStar, double beta, double muS, double muD, bool clip, double muR,
                  bool minimumRadius, double etaR) {
  PairParams p;
  slotOf<NormalModels, HertzMindlinNormal>(p) = {eStar, beta, std::sqrt(2 * eStar), clip};
  slotOf<TangentialModels, MindlinTangential>(p) = {{muS, muD}, std::sqrt(8 * gStar), 8 * gStar};
  slotOf<RollingModels, ConstantTorqueRolling>(p) = {muR, minimumRadius};
  slotOf<RollingModels, EpsdRolling>(p) = {muR, etaR, minimumRadius};
  return p;
}

struct Bed {
  std::vector<Vec3> pos, vel, omg;
  std::vector<double> rad, mass, inertia;
  std::vector<int> material;
  std::vector<std::uint32_t> partner, slot, nearP, nearI, contactsOf;
  std::vector<PairHistory> hist;
  std::vector<PairHistoryExtra> histExtra;
  std::vector<ForceTorque> onSecond;
  std::vector<PairParams> pairs;
  int materials = 2;
};

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const Vec3 v{g(rng), g(rng), g(rng)};
  return v * (1.0 / norm(v));
}

/// Particles 0..6 are first members, 7..19 the partners; pair index p and
/// reverse slot of contact k are permutations, so every gather and scatter
/// moves data.
Bed makeBed(int materials, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Bed b;
  b.materials = materials;
  const int n = kFirsts + kContacts;
  for (auto* v : {&b.pos, &b.vel, &b.omg}) v->resize(n);
  for (auto* v : {&b.rad, &b.mass, &b.inertia}) v->resize(n);
  b.material.resize(n);
  for (int a = 0; a < n; ++a) {
    b.rad[a] = 1e-3 * (0.8 + 0.4 * u(rng));
    b.mass[a] = 2500 * 4.18879 * std::pow(b.rad[a], 3);
    b.inertia[a] = 0.4 * b.mass[a] * b.rad[a] * b.rad[a];
    b.material[a] = materials == 1 ? 0 : static_cast<int>(rng() % 2);
    b.vel[a] = randomUnit(rng) * (0.2 * u(rng));
    b.omg[a] = randomUnit(rng) * (50 * u(rng));
  }
  for (int i = 0; i < kFirsts; ++i) b.pos[i] = {0.01 * i, 0.002 * i, 0.005};
  for (auto* v : {&b.partner, &b.slot, &b.nearP, &b.nearI}) v->resize(kContacts);
  b.hist.resize(kContacts);
  b.histExtra.resize(kContacts);
  for (int k = 0; k < kContacts; ++k) {
    const std::uint32_t p = static_cast<std::uint32_t>((5 * k + 3) % kContacts);
    const std::uint32_t i = static_cast<std::uint32_t>(k / 2), j = static_cast<std::uint32_t>(kFirsts + k);
    b.nearP[k] = p;
    b.nearI[k] = i;
    b.partner[p] = j;
    b.slot[p] = static_cast<std::uint32_t>((7 * k + 1) % kContacts);
    const Vec3 n = randomUnit(rng);
    const double overlap = 1e-6 + 3e-5 * u(rng);
    b.pos[j] = b.pos[i] - n * (b.rad[i] + b.rad[j] - overlap);
    // Springs: empty, loaded (partly out of the tangent plane, so it is
    // rotated back), or loaded and sliding; contact 4 adhesion-engaged, a
    // flag this law must leave as it was.
    PairHistory& h = b.hist[p];
    if (k % 3 != 0) h.shear = randomUnit(rng) * (2e-6 * u(rng));
    h.sliding = k % 3 == 2 ? 1u : 0u;
    h.engaged = k == 4 ? 1u : 0u;
    // Rolling springs: empty or holding a torque up to about 1e-7 N m (its
    // cap, mu_r F_n R*, is of that order here: some sit on it).
    if (k % 4 != 1) b.histExtra[p].roll = randomUnit(rng) * (2e-7 * u(rng));
    b.histExtra[p].maxOverlap = 1e-9 * k;  // not this law's: must stay as it was
  }
  // Contacts 9 and 10 slide fast: their springs pass the Coulomb cap this step.
  b.vel[kFirsts + 9] = b.vel[kFirsts + 9] + Vec3{3, -2, 1};
  b.vel[kFirsts + 10] = b.vel[kFirsts + 10] + Vec3{-2, 0, 3};
  b.pairs = {params(5e6, 2e6, 0.3, 0.5, 0.4, true, 0.05, false, 0.3),
             params(3e7, 1e7, 0.1, 0.3, 0.25, false, 0.2, true, 0.6),
             params(3e7, 1e7, 0.1, 0.3, 0.25, false, 0.2, true, 0.6),
             params(1e6, 4e5, 0.6, 0.8, 0.6, true, 0.01, false, 0.15)};
  if (materials == 1) b.pairs.resize(1);
  b.onSecond.assign(kContacts, ForceTorque{{7, 7, 7}, {7, 7, 7}});
  b.contactsOf.assign(kFirsts, 0);
  return b;
}

struct Expected {
  ForceTorque first, second;
  PairHistory hist;
  PairHistoryExtra extra;
};

/// Contact k evaluated alone, its geometry by the textbook formulas.
template <class Rolling>
Expected alone(const Bed& b, int k) {
  const std::uint32_t p = b.nearP[k], i = b.nearI[k], j = b.partner[p];
  const Vec3 d = b.pos[i] - b.pos[j];
  const double dist = norm(d), ri = b.rad[i], rj = b.rad[j];
  ContactGeometry g;
  g.normal = d / dist;
  g.overlap = ri + rj - dist;
  const double ci = ri - g.overlap / 2, cj = rj - g.overlap / 2;
  const Vec3 vrel = b.vel[i] - b.vel[j] - cross(b.omg[i] * ci + b.omg[j] * cj, g.normal);
  const double vn = dot(vrel, g.normal);
  g.overlapRate = -vn;
  g.tangentialVelocity = vrel - g.normal * vn;
  g.relativeOmega = b.omg[i] - b.omg[j];
  g.radius = ri * rj / (ri + rj);
  g.mass = b.mass[i] * b.mass[j] / (b.mass[i] + b.mass[j]);
  g.minRadius = std::min(ri, rj);
  // EPSD's rolling inertia, Ai et al. (2011) eq. (21): each body's inertia
  // about the contact point, I + m r^2, in series.
  const double Ii = b.inertia[i] + b.mass[i] * ri * ri, Ij = b.inertia[j] + b.mass[j] * rj * rj;
  g.rollingInertia = Ii * Ij / (Ii + Ij);
  g.dt = kDt;
  ContactHistory h = joinHistory(b.hist[p], &b.histExtra[p]);
  const PairParams& pp = b.pairs[b.material[i] * b.materials + b.material[j]];
  const ContactResult r = evaluateContact<HertzMindlinNormal, MindlinTangential, Rolling, NoAdhesion>(g, pp, h);
  const Vec3 f = g.normal * r.normalForce + r.tangentialForce;
  const Vec3 nxft = cross(g.normal, r.tangentialForce);
  Expected e;
  e.first = {f, nxft * (-ci) + r.rollingTorque};
  e.second = {-f, nxft * (-cj) - r.rollingTorque};
  splitHistory(h, e.hist, &e.extra);
  return e;
}

void expectNear(const Vec3& got, const Vec3& want, double scale, const char* what, int k) {
  const double tol = 1e-10 * scale;
  EXPECT_NEAR(got.x, want.x, tol) << what << " of contact " << k;
  EXPECT_NEAR(got.y, want.y, tol) << what << " of contact " << k;
  EXPECT_NEAR(got.z, want.z, tol) << what << " of contact " << k;
}

/// Runs the lanes over the first `count` contacts and checks each of them,
/// and that the others' slots and springs are untouched.
template <class R>
void checkLanes(int materials, unsigned seed, int count) {
#if GRIST_HERTZ_LANES
  constexpr bool Rolling = !std::is_same_v<R, NoRolling>;
  Bed b = makeBed(materials, seed);
  std::vector<Expected> want;
  for (int k = 0; k < kContacts; ++k) want.push_back(alone<R>(b, k));
  const std::vector<PairHistory> before = b.hist;
  const std::vector<PairHistoryExtra> extraBefore = b.histExtra;
  std::vector<double> sums(6 * kContacts, -1);
  const LaneSums out{&sums[0], &sums[kContacts], &sums[2 * kContacts], &sums[3 * kContacts], &sums[4 * kContacts],
                     &sums[5 * kContacts]};
  hertzMindlinLanes<R>({b.pos.data(), b.vel.data(), b.omg.data(), b.rad.data(), b.mass.data(), b.inertia.data(),
                        b.material.data(), b.partner.data(), b.slot.data(), b.hist.data(), b.histExtra.data(),
                        b.onSecond.data(), b.contactsOf.data(), b.pairs.data(), b.materials, kDt},
                       b.nearP.data(), b.nearI.data(), static_cast<std::uint32_t>(count), out);
  int sliding = 0, capped = 0;
  for (int k = 0; k < kContacts; ++k) {
    const std::uint32_t p = b.nearP[k];
    const ForceTorque& second = b.onSecond[b.slot[p]];
    if (k >= count) {
      EXPECT_EQ(second.force, (Vec3{7, 7, 7})) << "slot of contact " << k << ", not evaluated, was written";
      EXPECT_EQ(b.hist[p].shear, before[p].shear) << "spring of contact " << k << ", not evaluated, was written";
      EXPECT_EQ(b.histExtra[p].roll, extraBefore[p].roll) << "rolling spring of contact " << k << " was written";
      EXPECT_EQ(sums[k], -1.0);
      continue;
    }
    // Scales for the tolerance (+1e-9: a clipped, unloaded contact has none).
    const double f = norm(want[k].first.force) + 1e-9;
    const double t = norm(want[k].first.torque) + norm(want[k].second.torque) + 1e-12;
    expectNear({sums[k], sums[kContacts + k], sums[2 * kContacts + k]}, want[k].first.force, f, "force on i", k);
    expectNear({sums[3 * kContacts + k], sums[4 * kContacts + k], sums[5 * kContacts + k]}, want[k].first.torque, t,
               "torque on i", k);
    expectNear(second.force, want[k].second.force, f, "force on j", k);
    expectNear(second.torque, want[k].second.torque, t, "torque on j", k);
    expectNear(b.hist[p].shear, want[k].hist.shear, norm(want[k].hist.shear) + 1e-12, "spring", k);
    EXPECT_EQ(b.hist[p].sliding, want[k].hist.sliding) << "sliding flag of contact " << k;
    EXPECT_EQ(b.hist[p].engaged, before[p].engaged) << "adhesion flag of contact " << k;
    EXPECT_EQ(b.histExtra[p].maxOverlap, extraBefore[p].maxOverlap) << "loading history of contact " << k;
    if (Rolling) {
      const Vec3 held = extraBefore[p].roll;
      const double scale = norm(want[k].extra.roll) + norm(held) + 1e-15;
      expectNear(b.histExtra[p].roll, want[k].extra.roll, scale, "rolling spring", k);
      // On the cap when the spring came out shorter than the held one plus its increment would be.
      const Vec3 n = (b.pos[b.nearI[k]] - b.pos[b.partner[p]]) * (1.0 / norm(b.pos[b.nearI[k]] - b.pos[b.partner[p]]));
      const Vec3 held2 = held - n * dot(held, n);
      capped += norm(want[k].extra.roll) < norm(held2) * (1 - 1e-6) ? 1 : 0;
    } else {
      EXPECT_EQ(b.histExtra[p].roll, extraBefore[p].roll) << "without rolling, the rolling spring was written";
    }
    sliding += want[k].hist.sliding;
  }
  if (count == kContacts) EXPECT_GE(sliding, 2) << "the fast contacts should slide";
  if (Rolling && count == kContacts) EXPECT_GE(capped, 1) << "some rolling spring should sit on its cap";
  for (int i = 0; i < kFirsts; ++i) {
    const int owned = std::max(0, std::min(count, 2 * i + 2) - 2 * i);
    EXPECT_EQ(b.contactsOf[i], static_cast<std::uint32_t>(owned)) << "contacts of particle " << i;
  }
#else
  (void)materials, (void)seed, (void)count;
  GTEST_SKIP() << "built without AVX-512: the pair loop evaluates one contact at a time";
#endif
}

}  // namespace

TEST(HertzLanes, TwoMaterialsGatherTheirPairsParameters) {
  for (unsigned seed : {1u, 2u, 3u}) checkLanes<NoRolling>(2, seed, kContacts);
}

TEST(HertzLanes, OneMaterialBroadcastsItsParameters) { checkLanes<NoRolling>(1, 4, kContacts); }

TEST(HertzLanes, ATailOfFewerThanEightWritesOnlyItsOwn) {
  checkLanes<NoRolling>(2, 5, 5);
  checkLanes<NoRolling>(1, 6, 11);
}

TEST(HertzLanes, ConstantTorqueRollingSpring) {
  for (unsigned seed : {7u, 8u, 9u}) checkLanes<ConstantTorqueRolling>(2, seed, kContacts);
  checkLanes<ConstantTorqueRolling>(1, 10, kContacts);
  checkLanes<ConstantTorqueRolling>(2, 11, 6);
}

TEST(HertzLanes, EpsdRollingSpringAndDashpot) {
  for (unsigned seed : {12u, 13u, 14u}) checkLanes<EpsdRolling>(2, seed, kContacts);
  checkLanes<EpsdRolling>(1, 15, kContacts);
  checkLanes<EpsdRolling>(2, 16, 7);
}
