#pragma once
#include "grist/contact/contact_model.hpp"

namespace grist {
class Simulation;
/// The force pass for one combination of contact slots, chosen once per run.
using ForceKernel = void (*)(Simulation&);
ForceKernel selectForceKernel(const ContactModelConfig& model);
}  // namespace grist
