// Standard test rigs: a wall entry `{type: rig, rig: <name>, material, ...}`
// under `walls:` that generates the geometry and the motions of a laboratory
// apparatus from a few numbers (issue 4, "Rigs"). One entry expands into
// several walls named `<entry>.<part>` (e.g. `tube.side`, `hopper.gate`), each
// an ordinary Wall (analytic surfaces or a triangle mesh, a kinematic motion
// or a force drive, the stage its motion starts with), so the engine needs
// nothing special for them and every part reports its own force, torque,
// power and work.
//
// Rigs and their parts (keys, geometry and motions in docs/rigs.md):
//   lifted_cylinder     side, plate                     (seed 003)
//   wedge_hopper        body, gate, floor               (seed 004)
//   conical_hopper      cone, gate, floor
//   rotating_drum       shell, ends, lifters            (seed 000)
//   tilting_plate       plate                           (seed 000, eq. 1)
//   piston_press        plate, piston, die              (seed 001, Fig. 7a)
//   measuring_cylinder  cylinder                        (seed 001, eq. 3)
//   impact_cutter       fixed_pad, moving_pad           (seed 002, Fig. 5-6)
// Optional parts are left out when switched off (plate: false, no lifters...).
#pragma once
#include <string>
#include <vector>

#include "grist/geometry/wall.hpp"
#include "grist/io/yaml_reader.hpp"

namespace grist {

/// The rig names `rig:` accepts.
const std::vector<std::string>& rigNames();

/// Expand one rig; `node` is the mapping under walls.<name> (its `type` is
/// "rig"). Every wall gets materialName from the entry's `material`; the
/// material index is left for the caller to resolve. Throws grist::Error
/// naming the offending key (e.g. walls.hopper.half_angle) for a missing,
/// out-of-range, inconsistent or unknown key.
std::vector<Wall> expandRig(const YamlReader& node, const std::string& name);

}  // namespace grist
