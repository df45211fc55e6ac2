// A table of single-grain compression tests for `grist fit breakage`
// (docs/fit.md "Input"): one row per grain with its mass, size, optional
// moisture content, and its rupture energy, given or computed from its
// force-displacement record (seed 000 eq. 5 and 6).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace grist {

struct CompressionTest {
  std::string grain;
  int line = 0;                     ///< row in the tests file
  double mass = 0;                  ///< kg
  double size = 0;                  ///< m
  std::optional<double> moisture;   ///< as given (e.g. % wet basis)
  double energy = 0;                ///< J, rupture energy (seed 000 eq. 5)
  double specificEnergy = 0;        ///< J/kg, energy / mass (eq. 6)
  std::string curve;                ///< the force record it came from, "" when given
};

/// Rupture energy of a force record (columns displacement m, force N):
/// the work from its first point to the rupture point of rupture_point.hpp.
/// Throws grist::Error when the file is bad or the force never drops.
double ruptureEnergyOfCurve(const std::string& path, double dropFraction);

/// Reads the tests; curve paths are relative to the table's folder. Throws
/// grist::Error naming file, line and column for a bad or missing value.
std::vector<CompressionTest> readCompressionTests(const std::string& path, double dropFraction);

}  // namespace grist
