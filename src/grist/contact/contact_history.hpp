// Per-contact state carried from step to step and across neighbour rebuilds.
// The models' view of it, 64 bytes; the pair list stores it in two parts
// (neighbor_list.hpp, PairHistory). Each field belongs to one slot model (its
// ModelInfo::history says which); the checkpoint writes them one by one.
#pragma once
#include <cstdint>

#include "grist/core/inline.hpp"
#include "grist/core/vec3.hpp"

namespace grist {

struct ContactHistory {
  Vec3 shear;             ///< tangential spring displacement of i relative to j, m
  Vec3 roll;              ///< rolling spring torque on i, N m
  double maxOverlap = 0;  ///< Walton-Braun loading history, m
  std::uint32_t sliding = 0;  ///< 1 while the tangential force sits on the dynamic friction cap
  std::uint32_t engaged = 0;  ///< 1 once an adhesive contact formed, until it breaks at its pull-off distance

  GRIST_ALWAYS_INLINE bool empty() const {
    return shear.x == 0 && shear.y == 0 && shear.z == 0 && roll.x == 0 && roll.y == 0 && roll.z == 0 &&
           maxOverlap == 0 && sliding == 0 && engaged == 0;
  }
  /// The same contact seen from the other side (i and j swapped).
  ContactHistory mirrored() const { return {-shear, -roll, maxOverlap, sliding, engaged}; }
};
static_assert(sizeof(ContactHistory) == 64);

}  // namespace grist
