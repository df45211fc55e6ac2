// The contact force pass, one instantiation per combination of slot models
// (a concrete model where every pair of the run uses it, AnyModel where the
// pairs differ), chosen once per run.
#pragma once
#include <span>

namespace grist {
class Simulation;
struct PairParams;
/// The contact-force pass; with finishStep it also ends the step for each
/// particle (Simulation::computeForces).
using ForceKernel = void (*)(Simulation&, bool finishStep);
/// The instantiation for the run's pairs: per slot, the model every active
/// pair shares, or AnyModel where they differ.
ForceKernel selectForceKernel(std::span<const PairParams> pairs);
// One per normal model (force_kernels_*.cpp); -1 entries mean AnyModel.
ForceKernel hertzKernel(int tangential, int rolling, bool adhesion);
ForceKernel linearKernel(int tangential, int rolling, bool adhesion);
ForceKernel hystereticKernel(int tangential, int rolling, bool adhesion);
ForceKernel anyKernel();
/// Whether a model of these pairs owns the rolling spring or the loading
/// history, which the pair list then keeps (NeighborList::keepsExtra).
bool keepsExtraHistory(std::span<const PairParams> pairs);
}  // namespace grist
