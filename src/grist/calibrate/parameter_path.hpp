// A scenario value named by its path, set in the scenario's YAML tree:
// `simulation.timestep`, `materials.rice.shear_modulus`,
// `interactions[rice,rice].static_friction` (the list entry whose `between`
// is that pair, in either order), `insert[0].count` (a list index),
// `particles.grain.breakage.tavares.e_inf`. docs/calibrate.md, "Parameter
// paths".
#pragma once
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace grist::calibrate {

/// Why a path does not name a number of the tree: what was found there
/// ("no key 'shear_modulus' under 'materials.rice'").
class PathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Sets the number at `path` in `root` (edited in place) to `value`, written
/// in the shortest form that reads back to the same double. Every step but
/// the last must exist; the last key may be missing from its mapping (a
/// value the scenario would default; the scenario parser then checks the key
/// is one it knows). A value already there must be a number. Throws
/// PathError otherwise.
void setByPath(YAML::Node root, const std::string& path, double value);

/// The number at `path`, or NaN where the last key is missing; PathError as
/// setByPath.
double valueAtPath(const YAML::Node& root, const std::string& path);

/// Makes every relative `file:` value in the tree (STL walls, STL grains)
/// absolute against `baseFolder`, so a copy of the scenario written
/// elsewhere still finds its files.
void resolveFilePaths(YAML::Node root, const std::filesystem::path& baseFolder);

}  // namespace grist::calibrate
