// `bonds:` on a multi-sphere particle template (docs/scenario.md): the
// parallel-bond constants of a bonded-sphere grain, checked against the
// template's sphere layout.
#pragma once
#include "grist/io/yaml_reader.hpp"
#include "grist/shape/particle_template.hpp"

namespace grist {

/// Read `bonds` of the template mapping `templ` into t.bonds. `t` must already
/// hold its multi-sphere layout; a sphere template with bonds is refused, and
/// so is a layout whose bonds would leave the grain in several pieces.
void parseBonds(const YamlReader& templ, ParticleTemplate& t);

}  // namespace grist
