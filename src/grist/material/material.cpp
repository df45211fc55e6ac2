#include "grist/material/material.hpp"

namespace grist {

double equivalentYoungs(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                (1 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
}

double equivalentShear(const Material& a, const Material& b) {
  return 1.0 / ((2 - a.poissonRatio) / a.shearModulus + (2 - b.poissonRatio) / b.shearModulus);
}

}  // namespace grist
