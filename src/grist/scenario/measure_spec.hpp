// A `measure:` entry of a scenario: what a virtual lab test reads off the run
// (docs/measurements.md). The common keys say when it is taken (at the end,
// at the end of a stage, or as a time series); the others belong to one type
// each and keep the analysis' documented default when left out.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/core/vec3.hpp"
#include "grist/geometry/region.hpp"

namespace grist {

class YamlReader;
struct Scenario;

/// The measurement types, in the order docs/measurements.md lists them.
inline const std::vector<std::string>& measurementTypes() {
  static const std::vector<std::string> t = {
      "packing_fraction", "bulk_density", "bed_height",         "repose_angle",  "dynamic_repose_angle",
      "discharge",        "restitution",  "sliding_angle",      "force_displacement", "contact_forces",
      "product_size"};
  return t;
}

struct MeasureSpec {
  std::string type;
  std::string name;
  std::string at;        ///< "" = the end of the run; else the stage at whose end it is taken
  double interval = 0;   ///< s; > 0: also a time series measurements/<name>.csv (recorders: their sampling)
  struct Reference {
    double value = 0, uncertainty = 0;
  };
  std::optional<Reference> reference;  ///< the lab value, for plots and results.json

  std::optional<Region> region;  ///< packing_fraction, bulk_density; discharge: the region it leaves
  double slice = 0;              ///< bed_height: slice thickness, m (0 = a quarter of the largest diameter)

  // repose_angle, dynamic_repose_angle
  int halfPlanes = 8;
  std::optional<Vec3> axisPoint;  ///< a point on the heap axis / the drum axis
  Vec3 axisDirection;             ///< dynamic_repose_angle: the drum axis (unit)
  std::string drumWall;           ///< dynamic_repose_angle: take the axis from this cylinder wall
  double lowerFraction = -1, upperFraction = -1;  ///< fit band; < 0 = the analysis' default
  double binWidth = 0;            ///< m, 0 = the mean sphere diameter
  std::optional<double> base;     ///< repose_angle: floor level along -gravity, m
  double slab = 0;                ///< dynamic_repose_angle: slab thickness along the axis, m
  double windowStart = -1, windowEnd = -1;  ///< dynamic_repose_angle: averaging window, s (< 0 = default)

  // discharge
  std::optional<Vec3> planePoint, planeNormal;  ///< the outflow plane: mass past it (along normal) has left
  std::string fromStage;             ///< the stage whose start opens the outlet ("" = the `at` stage, else t = 0)
  double lowerMassFraction = 0.2, upperMassFraction = 0.8;  ///< steady part of the discharge
  double remainingFraction = 0.01;   ///< discharge time: until no more than this fraction is left

  // restitution, sliding_angle, force_displacement, contact_forces
  std::vector<long long> particleIds;  ///< the grains followed; empty = every grain
  std::optional<Vec3> normal;          ///< restitution: impact normal (default: against gravity)
  std::string wall;                    ///< sliding_angle: the plate; force_displacement: the piston
  std::string loadCell;                ///< force_displacement: the wall whose force is read ("" = `wall`)
  SourceLocation whereLoadCell;
  double displacementThreshold = 0;    ///< sliding_angle: m relative to the plate (0 = 5 % of the grain size)
  double rotationThreshold = 0.5;      ///< sliding_angle: rad rolled relative to the plate
  double dropFraction = 0.3;           ///< force_displacement: a drop below (1 - this) x the peak so far is rupture
  double contactForce = 0;             ///< force_displacement: N where contact begins (0 = 1e-3 of the final peak)
  int bins = 20;                       ///< contact_forces: histogram bins
  bool vtk = true;                     ///< contact_forces: write the force-line VTK file

  // product_size (grinding outputs)
  std::vector<double> sieves;          ///< m, ascending
  double dustSize = 0;                 ///< m: the dust fraction is the mass below it (0 = the smallest sieve)
  double feedSize = 0;                 ///< m: the feed's size, for t10 and the grinding degree (0 = not given)
  std::vector<double> measuredPassing; ///< lab passing fractions at the sieves, for seed 001 eq. (13)
  std::vector<std::string> energyWalls;///< walls whose work is the machine's energy (kWh/t)
  SourceLocation whereWalls;

  SourceLocation where;          ///< the entry
  SourceLocation whereAt, whereWall, whereWindow, whereStage, whereParticles, whereInterval;
};

/// One `measure:` entry, checked for itself (keys, ranges, fractions in order).
MeasureSpec parseMeasure(const YamlReader& r);
/// What a measurement needs from the rest of the scenario: its stages, walls
/// and particles exist, its window lies inside the run. Called once the
/// whole scenario is read.
void checkMeasureReferences(const MeasureSpec& m, const Scenario& s);

/// The wall a measurement names: the wall of that name, or the one moving
/// wall of the rig of that name (a rig `plate` builds `plate.plate`); -1 if none.
int measuredWall(const Scenario& s, const std::string& name);

/// A `region:` mapping (box or cylinder).
Region parseRegion(const YamlReader& r);

}  // namespace grist
