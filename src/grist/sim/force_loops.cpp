// Which force-pass instantiation a run uses.
#include "grist/sim/force_loops_impl.hpp"

namespace grist {

ForceKernel anyKernel() { return &ForceLoops::run<AnyModel, AnyModel, AnyModel, AnyModel>; }

ForceKernel selectForceKernel(std::span<const PairParams> pairs) {
  // -2: no active pair seen yet; -1: the pairs differ.
  std::array<int, kContactSlots> m{-2, -2, -2, -2};
  for (const PairParams& p : pairs)
    if (p.active)
      for (int s = 0; s < kContactSlots; ++s) m[s] = m[s] == -2 || m[s] == p.model[s] ? p.model[s] : -1;
  for (int& s : m)
    if (s == -2) s = 0;
  // Mixed normal models (rare) take the kernel that switches on every slot;
  // otherwise tangential and rolling are fixed where uniform, and any
  // adhesion is switched per pair (a per-contact branch; runs without it
  // keep the fully fixed kernel).
  const bool adhesion = m[3] != 0;
  switch (m[0]) {
    case IndexIn<NormalModels, HertzMindlinNormal>::value: return hertzKernel(m[1], m[2], adhesion);
    case IndexIn<NormalModels, LinearSpringDashpotNormal>::value: return linearKernel(m[1], m[2], adhesion);
    case IndexIn<NormalModels, HystereticLinearNormal>::value: return hystereticKernel(m[1], m[2], adhesion);
    default: return anyKernel();
  }
}

bool keepsExtraHistory(std::span<const PairParams> pairs) {
  for (const PairParams& p : pairs)
    for (int s = 0; s < kContactSlots; ++s)
      if (modelInfo(static_cast<ContactSlot>(s), p.model[s]).history & kHistoryExtra) return true;
  return false;
}

}  // namespace grist
