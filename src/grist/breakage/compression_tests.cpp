#include "grist/breakage/compression_tests.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "grist/analysis/rupture_point.hpp"
#include "grist/core/error.hpp"
#include "grist/io/csv_reader.hpp"

namespace grist {

double ruptureEnergyOfCurve(const std::string& path, double dropFraction) {
  const CsvDocument doc = readCsv(path);
  const std::size_t cd = doc.require("displacement", "m"), cf = doc.require("force", "N");
  std::vector<double> d, f;
  for (const auto& row : doc.rows) {
    d.push_back(doc.number(row, cd, "a displacement in m"));
    f.push_back(doc.number(row, cf, "a force in N"));
  }
  if (f.size() < 2) throw Error(SourceLocation{path, doc.headerLine, ""}, "a force record of at least 2 points",
                                fmt::format("{} points", f.size()));
  const std::size_t k = rupturePoint(f, 0, dropFraction);
  if (k == f.size())
    throw Error(SourceLocation{path, doc.rows.back().line, "force"},
                fmt::format("a rupture: the force falling below {} of its running peak (--drop-fraction {})",
                            1 - dropFraction, dropFraction),
                "a force that never drops; give the test's energy instead, or a smaller --drop-fraction");
  return workIntegral(d, f, 0, k);  // seed 000 eq. (5)
}

std::vector<CompressionTest> readCompressionTests(const std::string& path, double dropFraction) {
  const CsvDocument doc = readCsv(path);
  const std::size_t cg = doc.require("grain", "the grain's id");
  const std::size_t cm = doc.require("mass", "kg");
  const std::size_t cs = doc.require("size", "m");
  const auto cmc = doc.find("moisture");
  const auto ce = doc.find("energy"), cse = doc.find("specific_energy"), cc = doc.find("curve");
  const int sources = (ce ? 1 : 0) + (cse ? 1 : 0) + (cc ? 1 : 0);
  if (sources != 1) {
    std::string found;
    for (const auto& c : doc.columns) found += (found.empty() ? "" : ",") + c;
    throw Error(SourceLocation{path, doc.headerLine, "header"},
                "exactly one of the columns 'energy' (J), 'specific_energy' (J/kg) or 'curve' (a force record)",
                "header '" + found + "'");
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<CompressionTest> tests;
  for (const auto& row : doc.rows) {
    CompressionTest t;
    t.line = row.line;
    t.grain = doc.text(row, cg);
    const SourceLocation at{path, row.line, ""};
    t.mass = doc.number(row, cm, "a positive mass in kg");
    if (!(t.mass > 0)) throw Error({path, row.line, fmt::format("column {} (mass)", cm + 1)}, "a positive mass in kg",
                                   fmt::format("{}", t.mass));
    t.size = doc.number(row, cs, "a positive size in m");
    if (!(t.size > 0)) throw Error({path, row.line, fmt::format("column {} (size)", cs + 1)}, "a positive size in m",
                                   fmt::format("{}", t.size));
    if (cmc) t.moisture = doc.number(row, *cmc, "a moisture content (a number)");
    if (cc) {
      t.curve = doc.text(row, *cc);
      if (t.curve.empty())
        throw Error({path, row.line, fmt::format("column {} (curve)", *cc + 1)}, "the path of a force record",
                    "an empty cell");
      const std::filesystem::path p = folder / t.curve;
      if (!std::filesystem::exists(p))
        throw Error({path, row.line, fmt::format("column {} (curve)", *cc + 1)},
                    "an existing force record (relative to the tests file)", "no file " + p.string());
      t.energy = ruptureEnergyOfCurve(p.string(), dropFraction);
      t.specificEnergy = t.energy / t.mass;  // seed 000 eq. (6)
    } else if (ce) {
      t.energy = doc.number(row, *ce, "a rupture energy in J");
      t.specificEnergy = t.energy / t.mass;  // seed 000 eq. (6)
    } else {
      t.specificEnergy = doc.number(row, *cse, "a specific rupture energy in J/kg");
      t.energy = t.specificEnergy * t.mass;
    }
    if (!(t.specificEnergy > 0))
      throw Error({path, row.line, cc ? fmt::format("column {} (curve)", *cc + 1) : "energy"},
                  "a positive rupture energy", fmt::format("{}", t.energy));
    tests.push_back(std::move(t));
  }
  if (tests.empty()) throw Error(SourceLocation{path, doc.headerLine, ""}, "at least one test row", "none");
  return tests;
}

}  // namespace grist
