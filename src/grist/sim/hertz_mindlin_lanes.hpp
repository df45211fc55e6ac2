// The pair loop's contact law eight contacts at a time (AVX-512), for the
// runs whose every pair is Hertz-Mindlin with the Mindlin tangential spring,
// no adhesion, and no rolling resistance (the settle benchmark, the peers'
// decks), the constant-torque rolling spring (bench/settle.yaml, the lifted
// cylinder) or the EPSD spring and dashpot (the rice beds and hoppers,
// bench/rice_bed.yaml). The scalar loop (force_loops_impl.hpp) spends about 274
// instructions a contact and is bound by their count, not by memory
// (docs/performance.md, "Where the pair loop's time is not"); here each
// instruction serves eight contacts, their inputs fetched by hardware
// gathers straight from the particle arrays. The arithmetic is the scalar
// loop's, step for step: seed 002 eq. (1), (2), (6), (8) and the Coulomb
// spring of coulomb_spring.hpp, and the rolling spring of rolling_spring.hpp
// with k_r = k_n R*^2 (rolling_constant_torque.hpp) or k_r = 2.25 k_n mu_r^2
// R*^2 and its dashpot (rolling_epsd.hpp). Only the rounding of fused multiply-adds
// may differ from the scalar loop's, which is why this path is chosen for
// a whole run, never pair by pair.
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__AVX512BW__)
#include <immintrin.h>
#define GRIST_HERTZ_LANES 1
#else
#define GRIST_HERTZ_LANES 0
#endif

#include "grist/contact/model_registry.hpp"
#include "grist/core/vec3.hpp"
#include "grist/neighbor/neighbor_list.hpp"

namespace grist {

/// The rolling models the lanes evaluate.
template <class R>
inline constexpr bool kLaneRolling = std::is_same_v<R, NoRolling> || std::is_same_v<R, ConstantTorqueRolling> ||
                                     std::is_same_v<R, EpsdRolling>;

/// What the lane loop reads and writes; pointers into the particle store,
/// the pair list and the group's work arrays.
struct HertzLaneInputs {
  const Vec3* pos;
  const Vec3* vel;
  const Vec3* omg;
  const double* rad;
  const double* mass;
  const double* inertia;  ///< read only with the EPSD dashpot
  const int* material;
  const std::uint32_t* partner;
  const std::uint32_t* slot;
  PairHistory* hist;
  PairHistoryExtra* histExtra;  ///< the rolling springs (read only with a rolling model)
  ForceTorque* onSecond;
  std::uint32_t* contactsOf;
  const PairParams* pairs;
  int materials;
  double dt;
};

/// The group's forces and torques on each pair's first member, one array per
/// component (contiguous stores from the lanes), in the order of nearPair.
struct LaneSums {
  double* fx;
  double* fy;
  double* fz;
  double* tx;
  double* ty;
  double* tz;
};

#if GRIST_HERTZ_LANES
namespace lanes {
using V = __m512d;
using M = __mmask8;
using I = __m512i;

GRIST_ALWAYS_INLINE V splat(double x) { return _mm512_set1_pd(x); }
/// Component c of the Vec3 at each lane's index (indices in Vec3 units).
GRIST_ALWAYS_INLINE V gather3(const Vec3* base, I idx3, int c, M m) {
  return _mm512_mask_i64gather_pd(_mm512_setzero_pd(), m, idx3, reinterpret_cast<const double*>(base) + c, 8);
}
GRIST_ALWAYS_INLINE V gather1(const double* base, I idx, M m) {
  return _mm512_mask_i64gather_pd(_mm512_setzero_pd(), m, idx, base, 8);
}
/// A double at byte offset off of each lane's byte address.
GRIST_ALWAYS_INLINE V gatherAt(const void* base, I bytes, std::size_t off, M m) {
  return _mm512_mask_i64gather_pd(_mm512_setzero_pd(), m, bytes, static_cast<const char*>(base) + off, 1);
}
GRIST_ALWAYS_INLINE I widen(__m256i u32) { return _mm512_cvtepu32_epi64(u32); }
/// a . b, lane by lane, in the scalar dot's order (x x + (y y + z z)).
GRIST_ALWAYS_INLINE V dot3(V ax, V ay, V az, V bx, V by, V bz) {
  return _mm512_fmadd_pd(ax, bx, _mm512_fmadd_pd(ay, by, _mm512_mul_pd(az, bz)));
}
/// A Vec3-like triple written at base + 4 idx (a 32-byte history record).
GRIST_ALWAYS_INLINE void scatter3(double* base, M m, I idx4, V x, V y, V z) {
  _mm512_mask_i64scatter_pd(base, m, idx4, x, 8);
  _mm512_mask_i64scatter_pd(base + 1, m, idx4, y, 8);
  _mm512_mask_i64scatter_pd(base + 2, m, idx4, z, 8);
}
GRIST_ALWAYS_INLINE I gatherU32(const std::uint32_t* base, I idx, M m) {
  return widen(_mm512_mask_i64gather_epi32(_mm256_setzero_si256(), m, idx, base, 4));
}
}  // namespace lanes

/// Evaluates nNear contacts (the pair indices nearP, their first members
/// nearI), writing each first member's share into out and the second's into
/// its reverse slot, the springs into the histories, and counting contacts.
/// R: the rolling model, one of kLaneRolling's.
template <class R>
void hertzMindlinLanes(const HertzLaneInputs& in, const std::uint32_t* nearP, const std::uint32_t* nearI,
                       std::uint32_t nNear, const LaneSums& out) {
  using namespace lanes;
  static_assert(kLaneRolling<R>);
  constexpr bool Rolling = !std::is_same_v<R, NoRolling>;
  constexpr bool Epsd = std::is_same_v<R, EpsdRolling>;
  // Local copies: read through `in`, each would be reloaded after every
  // scatter (which may alias it).
  const Vec3* __restrict pos = in.pos;
  const Vec3* __restrict vel = in.vel;
  const Vec3* __restrict omg = in.omg;
  const double* __restrict rad = in.rad;
  const double* __restrict mass = in.mass;
  const double* __restrict inertia = in.inertia;
  const int* __restrict material = in.material;
  const std::uint32_t* __restrict partner = in.partner;
  const std::uint32_t* __restrict slot = in.slot;
  std::uint32_t* __restrict contactsOf = in.contactsOf;
  double* __restrict second = reinterpret_cast<double*>(in.onSecond);
  double* __restrict fxOut = out.fx;
  double* __restrict fyOut = out.fy;
  double* __restrict fzOut = out.fz;
  double* __restrict txOut = out.tx;
  double* __restrict tyOut = out.ty;
  double* __restrict tzOut = out.tz;
  const PairParams& p0 = in.pairs[0];
  const char* base = reinterpret_cast<const char*>(in.pairs);
  const auto offsetOf = [&](const void* field) {
    return static_cast<std::size_t>(static_cast<const char*>(field) - base);
  };
  const auto& hm0 = std::get<IndexIn<NormalModels, HertzMindlinNormal>::value>(p0.normal);
  const auto& mt0 = std::get<IndexIn<TangentialModels, MindlinTangential>::value>(p0.tangential);
  const std::size_t oE = offsetOf(&hm0.youngsStar), oBeta = offsetOf(&hm0.beta),
                    oSqrt2E = offsetOf(&hm0.sqrtTwoYoungsStar), oClip = offsetOf(&hm0.clip),
                    oMuS = offsetOf(&mt0.friction.muStatic), oMuD = offsetOf(&mt0.friction.muDynamic),
                    oSqrt8G = offsetOf(&mt0.sqrtEightShearStar), o8G = offsetOf(&mt0.eightShearStar);
  // The rolling model's fields (constant torque's where there is none; unread).
  using RollingParams = std::conditional_t<Rolling, R, ConstantTorqueRolling>;
  const auto& rp0 = std::get<IndexIn<RollingModels, RollingParams>::value>(p0.rolling);
  const std::size_t oMuR = offsetOf(&rp0.muRolling), oMinR = offsetOf(&rp0.minimumRadius);
  std::size_t oEtaR = 0;
  if constexpr (Epsd) oEtaR = offsetOf(&rp0.damping);
  double* __restrict rollD = reinterpret_cast<double*>(in.histExtra);
  static_assert(sizeof(PairHistoryExtra) == 32 && offsetof(PairHistoryExtra, roll) == 0);
  const bool onePair = in.materials == 1;
  const I nm = _mm512_set1_epi64(in.materials);
  const I pairBytes = _mm512_set1_epi64(static_cast<long long>(sizeof(PairParams)));
  const V zero = _mm512_setzero_pd(), one = splat(1.0), half = splat(0.5), vdt = splat(in.dt);
  const V twoThirds = splat(2.0 / 3.0), cBeta = splat(kTwoSqrtFiveSixths);
  const I three = _mm512_set1_epi64(3), four = _mm512_set1_epi64(4), six = _mm512_set1_epi64(6);
  double* __restrict histD = reinterpret_cast<double*>(in.hist);
  std::uint32_t* __restrict histU = reinterpret_cast<std::uint32_t*>(in.hist);
  static_assert(sizeof(PairHistory) == 32 && offsetof(PairHistory, sliding) == 24);
  static_assert(sizeof(ForceTorque) == 48);

  for (std::uint32_t k0 = 0; k0 < nNear; k0 += 8) {
    const std::uint32_t left = nNear - k0;
    const M m = left >= 8 ? M(0xFF) : M((1u << left) - 1);
    const I p = widen(_mm256_maskz_loadu_epi32(m, nearP + k0));
    const I i = widen(_mm256_maskz_loadu_epi32(m, nearI + k0));
    const I j = gatherU32(partner, p, m);
    const I i3 = _mm512_mullo_epi64(i, three), j3 = _mm512_mullo_epi64(j, three);

    const V dx = _mm512_sub_pd(gather3(pos, i3, 0, m), gather3(pos, j3, 0, m));
    const V dy = _mm512_sub_pd(gather3(pos, i3, 1, m), gather3(pos, j3, 1, m));
    const V dz = _mm512_sub_pd(gather3(pos, i3, 2, m), gather3(pos, j3, 2, m));
    const V ri = gather1(rad, i, m), rj = gather1(rad, j, m);
    const V mi = gather1(mass, i, m), mj = gather1(mass, j, m);
    const V rs = _mm512_add_pd(ri, rj);
    const V dist2 = dot3(dx, dy, dz, dx, dy, dz);
    const V dist = _mm512_sqrt_pd(dist2);
    // 1/dist, R* and m* from one division, as the scalar loop does.
    const V msum = _mm512_add_pd(mi, mj);
    const V rsm = _mm512_mul_pd(rs, msum);
    const M apart = _mm512_cmp_pd_mask(dist, zero, _CMP_GT_OQ);  // centres not coincident
    const V dd = _mm512_mask_blend_pd(apart, one, dist);
    const V r = _mm512_div_pd(one, _mm512_mul_pd(dd, rsm));
    const V q = _mm512_mul_pd(r, dd);
    const V rInv = _mm512_mul_pd(r, rsm);
    const V nx = _mm512_maskz_mul_pd(apart, dx, rInv), ny = _mm512_maskz_mul_pd(apart, dy, rInv);
    const V nz = _mm512_mask_blend_pd(apart, one, _mm512_mul_pd(dz, rInv));
    const V overlap = _mm512_sub_pd(rs, dist);
    const M touching = _mm512_mask_cmp_pd_mask(m, overlap, zero, _CMP_GT_OQ);
    const V ci = _mm512_fnmadd_pd(half, overlap, ri), cj = _mm512_fnmadd_pd(half, overlap, rj);

    // Velocity of i's contact point relative to j's (arms -ci n and +cj n).
    const V wix = gather3(omg, i3, 0, m), wiy = gather3(omg, i3, 1, m), wiz = gather3(omg, i3, 2, m);
    const V wjx = gather3(omg, j3, 0, m), wjy = gather3(omg, j3, 1, m), wjz = gather3(omg, j3, 2, m);
    const V ax = _mm512_fmadd_pd(wix, ci, _mm512_mul_pd(wjx, cj));
    const V ay = _mm512_fmadd_pd(wiy, ci, _mm512_mul_pd(wjy, cj));
    const V az = _mm512_fmadd_pd(wiz, ci, _mm512_mul_pd(wjz, cj));
    const V vx = _mm512_sub_pd(_mm512_sub_pd(gather3(vel, i3, 0, m), gather3(vel, j3, 0, m)),
                               _mm512_fmsub_pd(ay, nz, _mm512_mul_pd(az, ny)));
    const V vy = _mm512_sub_pd(_mm512_sub_pd(gather3(vel, i3, 1, m), gather3(vel, j3, 1, m)),
                               _mm512_fmsub_pd(az, nx, _mm512_mul_pd(ax, nz)));
    const V vz = _mm512_sub_pd(_mm512_sub_pd(gather3(vel, i3, 2, m), gather3(vel, j3, 2, m)),
                               _mm512_fmsub_pd(ax, ny, _mm512_mul_pd(ay, nx)));
    const V vn = dot3(vx, vy, vz, nx, ny, nz);
    const V vtx = _mm512_fnmadd_pd(nx, vn, vx), vty = _mm512_fnmadd_pd(ny, vn, vy), vtz = _mm512_fnmadd_pd(nz, vn, vz);
    const V rStar = _mm512_mul_pd(_mm512_mul_pd(ri, rj), _mm512_mul_pd(q, msum));
    const V mStar = _mm512_mul_pd(_mm512_mul_pd(mi, mj), _mm512_mul_pd(q, rs));

    // The pair's parameters: one material pair broadcast, else gathered.
    I pb = _mm512_setzero_si512();
    if (!onePair) {
      const I mati = _mm512_cvtepi32_epi64(_mm512_mask_i64gather_epi32(_mm256_setzero_si256(), m, i, material, 4));
      const I matj = _mm512_cvtepi32_epi64(_mm512_mask_i64gather_epi32(_mm256_setzero_si256(), m, j, material, 4));
      pb = _mm512_mullo_epi64(_mm512_add_epi64(_mm512_mullo_epi64(mati, nm), matj), pairBytes);
    }
    const auto param = [&](std::size_t off) {
      return onePair ? splat(*reinterpret_cast<const double*>(base + off)) : gatherAt(base, pb, off, m);
    };
    const V youngsStar = param(oE), beta = param(oBeta), sqrt2E = param(oSqrt2E);
    const V muS = param(oMuS), muD = param(oMuD), sqrt8G = param(oSqrt8G), eightG = param(o8G);
    // A bool of the pair's parameters as a lane mask.
    const auto flag = [&](std::size_t off) -> M {
      if (onePair) return *reinterpret_cast<const bool*>(base + off) ? M(0xFF) : M(0);
      const __m256i c = _mm512_mask_i64gather_epi32(_mm256_setzero_si256(), m, pb, base + off, 1);
      return _mm256_test_epi32_mask(c, _mm256_set1_epi32(0xFF));
    };
    const M clip = flag(oClip);

    // Hertz normal force with its dashpot, seed 002 eq. (1) and (6).
    const V sqrtRd = _mm512_sqrt_pd(_mm512_mul_pd(rStar, overlap));
    const V kn = _mm512_mul_pd(_mm512_add_pd(youngsStar, youngsStar), sqrtRd);
    const V rootKM = _mm512_sqrt_pd(_mm512_mul_pd(sqrtRd, mStar));
    const V tangentialDamping = _mm512_mul_pd(cBeta, beta);
    const V fnRaw = _mm512_fmadd_pd(_mm512_mul_pd(twoThirds, kn), overlap,
                                    _mm512_mul_pd(_mm512_mul_pd(tangentialDamping, _mm512_mul_pd(sqrt2E, rootKM)),
                                                  _mm512_sub_pd(zero, vn)));
    const M pulls = _mm512_mask_cmp_pd_mask(clip, fnRaw, zero, _CMP_LT_OQ);
    const V fn = _mm512_mask_blend_pd(pulls, fnRaw, zero);
    const V load = _mm512_max_pd(fn, zero);

    // Mindlin spring, seed 002 eq. (2) and (8), with its Coulomb cap.
    const V kt = _mm512_mul_pd(eightG, sqrtRd);
    const V gammaT = _mm512_mul_pd(_mm512_mul_pd(tangentialDamping, sqrt8G), rootKM);
    const I p4 = _mm512_mullo_epi64(p, four);
    V sx = gather1(histD, p4, m), sy = gather1(histD + 1, p4, m), sz = gather1(histD + 2, p4, m);
    const I p8 = _mm512_slli_epi64(p, 3);
    const __m256i slidingWas = _mm512_mask_i64gather_epi32(_mm256_setzero_si256(), m, p8, histU + 6, 4);
    {  // projectKeepLength: the spring rotated into the tangent plane, its length kept
      const V before = dot3(sx, sy, sz, sx, sy, sz);
      const V sn = dot3(sx, sy, sz, nx, ny, nz);
      const V px = _mm512_fnmadd_pd(nx, sn, sx), py = _mm512_fnmadd_pd(ny, sn, sy), pz = _mm512_fnmadd_pd(nz, sn, sz);
      const V after = dot3(px, py, pz, px, py, pz);
      const M held = _mm512_cmp_pd_mask(before, zero, _CMP_NEQ_OQ);
      const M rotates = _mm512_mask_cmp_pd_mask(held, after, zero, _CMP_NEQ_OQ);
      const V scale = _mm512_sqrt_pd(_mm512_div_pd(before, _mm512_mask_blend_pd(rotates, one, after)));
      // before == 0: the spring as it was (zero); after == 0: zero.
      sx = _mm512_mask_blend_pd(held, sx, _mm512_maskz_mul_pd(rotates, px, scale));
      sy = _mm512_mask_blend_pd(held, sy, _mm512_maskz_mul_pd(rotates, py, scale));
      sz = _mm512_mask_blend_pd(held, sz, _mm512_maskz_mul_pd(rotates, pz, scale));
    }
    sx = _mm512_fmadd_pd(vtx, vdt, sx);
    sy = _mm512_fmadd_pd(vty, vdt, sy);
    sz = _mm512_fmadd_pd(vtz, vdt, sz);
    V ftx = _mm512_sub_pd(_mm512_sub_pd(zero, _mm512_mul_pd(sx, kt)), _mm512_mul_pd(vtx, gammaT));
    V fty = _mm512_sub_pd(_mm512_sub_pd(zero, _mm512_mul_pd(sy, kt)), _mm512_mul_pd(vty, gammaT));
    V ftz = _mm512_sub_pd(_mm512_sub_pd(zero, _mm512_mul_pd(sz, kt)), _mm512_mul_pd(vtz, gammaT));
    const M wasSliding = _mm256_test_epi32_mask(slidingWas, slidingWas);
    const V mu = _mm512_mask_blend_pd(wasSliding, muS, muD);
    const V ft2 = dot3(ftx, fty, ftz, ftx, fty, ftz);
    const V cap = _mm512_mul_pd(mu, load);
    const M slides = _mm512_mask_cmp_pd_mask(m, ft2, _mm512_mul_pd(cap, cap), _CMP_GT_OQ);
    if (slides) {
      const V ftMag = _mm512_sqrt_pd(ft2);
      const M some = _mm512_mask_cmp_pd_mask(slides, ftMag, zero, _CMP_GT_OQ);
      const V toSlide = _mm512_maskz_div_pd(some, _mm512_mul_pd(muD, load), ftMag);
      ftx = _mm512_mask_mul_pd(ftx, slides, ftx, toSlide);
      fty = _mm512_mask_mul_pd(fty, slides, fty, toSlide);
      ftz = _mm512_mask_mul_pd(ftz, slides, ftz, toSlide);
      const M stiff = _mm512_mask_cmp_pd_mask(slides, kt, zero, _CMP_GT_OQ);
      const V back = _mm512_maskz_div_pd(stiff, splat(-1.0), kt);
      sx = _mm512_mask_mul_pd(sx, slides, ftx, back);
      sy = _mm512_mask_mul_pd(sy, slides, fty, back);
      sz = _mm512_mask_mul_pd(sz, slides, ftz, back);
    }
    scatter3(histD, m, p4, sx, sy, sz);
    _mm512_mask_i64scatter_epi32(histU + 6, m, p8,
                                 _mm256_maskz_mov_epi32(slides, _mm256_set1_epi32(1)), 4);

    // The rolling spring (rolling_spring.hpp): the held torque projected into
    // the tangent plane, driven by the rolling part of omega_i - omega_j with
    // k_r = k_n R*^2 (constant torque) or 2.25 k_n mu_r^2 R*^2 (EPSD, Ai et
    // al. 2011 eq. 20), capped at mu_r F_n R_r.
    V rtx = zero, rty = zero, rtz = zero;
    if constexpr (Rolling) {
      const V muR = param(oMuR);
      const V wrx = _mm512_sub_pd(wix, wjx), wry = _mm512_sub_pd(wiy, wjy), wrz = _mm512_sub_pd(wiz, wjz);
      const V wn = dot3(wrx, wry, wrz, nx, ny, nz);
      const V rox = _mm512_fnmadd_pd(nx, wn, wrx), roy = _mm512_fnmadd_pd(ny, wn, wry), roz = _mm512_fnmadd_pd(nz, wn, wrz);
      const V hx = gather1(rollD, p4, m), hy = gather1(rollD + 1, p4, m), hz = gather1(rollD + 2, p4, m);
      const V hn = dot3(hx, hy, hz, nx, ny, nz);
      V kr;
      if constexpr (Epsd)
        kr = _mm512_mul_pd(
            _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(splat(2.25), kn), muR), muR), rStar), rStar);
      else
        kr = _mm512_mul_pd(_mm512_mul_pd(kn, rStar), rStar);
      const V krDt = _mm512_mul_pd(kr, vdt);
      rtx = _mm512_fnmadd_pd(rox, krDt, _mm512_fnmadd_pd(nx, hn, hx));
      rty = _mm512_fnmadd_pd(roy, krDt, _mm512_fnmadd_pd(ny, hn, hy));
      rtz = _mm512_fnmadd_pd(roz, krDt, _mm512_fnmadd_pd(nz, hn, hz));
      const V lever = _mm512_mask_blend_pd(flag(oMinR), rStar, _mm512_min_pd(ri, rj));
      const V capR = _mm512_mul_pd(_mm512_mul_pd(muR, load), lever);
      const V mk2 = dot3(rtx, rty, rtz, rtx, rty, rtz);
      const M limited = _mm512_mask_cmp_pd_mask(m, mk2, _mm512_mul_pd(capR, capR), _CMP_GT_OQ);
      if (limited) {
        const V toCap = _mm512_maskz_div_pd(limited, capR, _mm512_sqrt_pd(mk2));
        rtx = _mm512_mask_mul_pd(rtx, limited, rtx, toCap);
        rty = _mm512_mask_mul_pd(rty, limited, rty, toCap);
        rtz = _mm512_mask_mul_pd(rtz, limited, rtz, toCap);
      }
      scatter3(rollD, m, p4, rtx, rty, rtz);
      if constexpr (Epsd) {
        // EPSD's dashpot below the cap, eta_r 2 sqrt(I_r k_r) against the
        // rolling omega, I_r = I_i' I_j' / (I_i' + I_j') with I' = I + m r^2
        // (Ai et al. 2011 eq. 21-22; rolling_epsd.hpp); the spring alone is kept.
        const V Iri = _mm512_fmadd_pd(_mm512_mul_pd(mi, ri), ri, gather1(inertia, i, m));
        const V Irj = _mm512_fmadd_pd(_mm512_mul_pd(mj, rj), rj, gather1(inertia, j, m));
        const V rollingInertia = _mm512_div_pd(_mm512_mul_pd(Iri, Irj), _mm512_add_pd(Iri, Irj));
        const V c = _mm512_mul_pd(_mm512_mul_pd(param(oEtaR), splat(2.0)),
                                  _mm512_sqrt_pd(_mm512_mul_pd(rollingInertia, kr)));
        const M free = static_cast<M>(~limited & m);
        rtx = _mm512_mask_blend_pd(free, rtx, _mm512_fnmadd_pd(rox, c, rtx));
        rty = _mm512_mask_blend_pd(free, rty, _mm512_fnmadd_pd(roy, c, rty));
        rtz = _mm512_mask_blend_pd(free, rtz, _mm512_fnmadd_pd(roz, c, rtz));
      }
    }

    // Forces and torques: i gets f and n x ft (-ci), j their opposites with
    // cj; the rolling torque acts on i, its opposite on j.
    const V fx = _mm512_fmadd_pd(nx, fn, ftx), fy = _mm512_fmadd_pd(ny, fn, fty), fz = _mm512_fmadd_pd(nz, fn, ftz);
    const V cx = _mm512_fmsub_pd(ny, ftz, _mm512_mul_pd(nz, fty));
    const V cy = _mm512_fmsub_pd(nz, ftx, _mm512_mul_pd(nx, ftz));
    const V cz = _mm512_fmsub_pd(nx, fty, _mm512_mul_pd(ny, ftx));
    const V nci = _mm512_sub_pd(zero, ci), ncj = _mm512_sub_pd(zero, cj);
    _mm512_mask_storeu_pd(fxOut + k0, m, fx);
    _mm512_mask_storeu_pd(fyOut + k0, m, fy);
    _mm512_mask_storeu_pd(fzOut + k0, m, fz);
    _mm512_mask_storeu_pd(txOut + k0, m, _mm512_fmadd_pd(cx, nci, rtx));
    _mm512_mask_storeu_pd(tyOut + k0, m, _mm512_fmadd_pd(cy, nci, rty));
    _mm512_mask_storeu_pd(tzOut + k0, m, _mm512_fmadd_pd(cz, nci, rtz));
    const I s6 = _mm512_mullo_epi64(gatherU32(slot, p, m), six);
    _mm512_mask_i64scatter_pd(second + 0, m, s6, _mm512_sub_pd(zero, fx), 8);
    _mm512_mask_i64scatter_pd(second + 1, m, s6, _mm512_sub_pd(zero, fy), 8);
    _mm512_mask_i64scatter_pd(second + 2, m, s6, _mm512_sub_pd(zero, fz), 8);
    _mm512_mask_i64scatter_pd(second + 3, m, s6, _mm512_fmsub_pd(cx, ncj, rtx), 8);
    _mm512_mask_i64scatter_pd(second + 4, m, s6, _mm512_fmsub_pd(cy, ncj, rty), 8);
    _mm512_mask_i64scatter_pd(second + 5, m, s6, _mm512_fmsub_pd(cz, ncj, rtz), 8);
    for (unsigned t = touching; t != 0; t &= t - 1) ++contactsOf[nearI[k0 + static_cast<unsigned>(__builtin_ctz(t))]];
  }
}
#endif

}  // namespace grist
