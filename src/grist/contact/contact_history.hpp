// Per-contact state carried from step to step and across neighbour rebuilds.
// 64 bytes: one cache line.
#pragma once
#include "grist/core/inline.hpp"
#include "grist/core/vec3.hpp"

namespace grist {

struct ContactHistory {
  Vec3 shear;             ///< tangential spring displacement of i relative to j, m
  Vec3 roll;              ///< EPSD rolling spring torque on i, N m
  double maxOverlap = 0;  ///< Walton-Braun loading history, m
  double sliding = 0;     ///< 1 while the tangential force sits on the dynamic friction cap

  GRIST_ALWAYS_INLINE bool empty() const {
    return shear.x == 0 && shear.y == 0 && shear.z == 0 && roll.x == 0 && roll.y == 0 && roll.z == 0 &&
           maxOverlap == 0 && sliding == 0;
  }
  /// The same contact seen from the other side (i and j swapped).
  ContactHistory mirrored() const { return {-shear, -roll, maxOverlap, sliding}; }
};

}  // namespace grist
