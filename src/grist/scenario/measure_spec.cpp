// Parsing and cross-checking of `measure:` entries (docs/measurements.md).
#include "grist/scenario/measure_spec.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "grist/io/yaml_reader.hpp"
#include "grist/scenario/plausibility.hpp"
#include "grist/scenario/scenario.hpp"

namespace grist {

namespace {

/// `key: [lower, upper]` with 0 <= lower < upper <= 1.
void fractionPair(const YamlReader& r, const std::string& key, double& lower, double& upper) {
  const auto c = r.optionalChild(key);
  if (!c) return;
  const std::vector<double> v = c->asNumbers();
  if (v.size() != 2 || !(v[0] >= 0 && v[0] < v[1] && v[1] <= 1))
    r.failKey(key, "[lower, upper] fractions with 0 <= lower < upper <= 1", YamlReader::describe(c->node()));
  lower = v[0];
  upper = v[1];
}

std::string stageList(const Scenario& s) {
  std::string list;
  for (const auto& g : s.stages) list += (list.empty() ? "'" : ", '") + g.name + "'";
  return list;
}

void checkStage(const std::string& stage, const SourceLocation& where, const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& g : s.stages) names.push_back(g.name);
  if (std::find(names.begin(), names.end(), stage) != names.end()) return;
  const std::string near = closestWord(stage, names);
  throw Error(where, "the name of one of the stages (" + stageList(s) + ")", fmt::format("'{}'", stage),
              near.empty() ? std::string{} : fmt::format("did you mean '{}'?", near));
}


}  // namespace

MeasureSpec parseMeasure(const YamlReader& r) {
  r.requireMap("a measurement");
  MeasureSpec m;
  m.where = r.location();
  m.type = r.choice("type", measurementTypes());
  m.name = r.string("name", m.type);
  if (r.has("at")) {
    m.whereAt = r.locationOf("at");
    m.at = r.string("at");
    if (m.at == "end") m.at.clear();
  }
  m.interval = r.positive("interval", 0.0);
  m.whereInterval = r.has("interval") ? r.locationOf("interval") : m.where;
  if (auto ref = r.optionalChild("reference")) {
    ref->requireMap("a reference {value, uncertainty}");
    m.reference = MeasureSpec::Reference{ref->number("value"), ref->nonNegative("uncertainty", 0.0)};
    ref->finish();
  }
  const std::string& t = m.type;
  if (t == "packing_fraction" || t == "bulk_density") m.region = parseRegion(r.child("region"));
  if (t == "bed_height") m.slice = r.positive("slice", 0.0);
  if (t == "repose_angle" || t == "dynamic_repose_angle") {
    fractionPair(r, "fit_band", m.lowerFraction, m.upperFraction);
    m.binWidth = r.positive("bin_width", 0.0);
  }
  if (t == "repose_angle") {
    const long long k = r.integer("half_planes", 8);
    if (k < 1 || k > 360) r.failKey("half_planes", "a whole number from 1 to 360", fmt::format("{}", k));
    m.halfPlanes = static_cast<int>(k);
    if (r.has("axis")) m.axisPoint = r.vec3("axis");
    if (r.has("base")) m.base = r.number("base");
  }
  if (t == "dynamic_repose_angle") {
    // The drum axis: a cylinder wall's, or given.
    const std::string how = r.exactlyOne({"drum", "axis"});
    if (how == "drum") {
      m.whereWall = r.locationOf("drum");
      m.drumWall = r.string("drum");
    } else {
      const YamlReader a = r.child("axis");
      a.requireMap("a drum axis {point, direction}");
      m.axisPoint = a.vec3("point");
      m.axisDirection = a.direction("direction");
      a.finish();
    }
    m.slab = r.positive("slab", 0.0);
    if (auto w = r.optionalChild("window")) {
      m.whereWindow = r.locationOf("window");
      const std::vector<double> v = w->asNumbers();
      if (v.size() != 2 || !(v[0] >= 0 && v[0] < v[1]))
        r.failKey("window", "[start, end] times in s with 0 <= start < end", YamlReader::describe(w->node()));
      m.windowStart = v[0];
      m.windowEnd = v[1];
    }
  }
  if (t == "discharge") {
    const std::string how = r.exactlyOne({"plane", "region"});
    if (how == "region") {
      m.region = parseRegion(r.child("region"));
    } else {
      const YamlReader p = r.child("plane");
      p.requireMap("an outflow plane {point, normal}");
      m.planePoint = p.vec3("point");
      m.planeNormal = p.direction("normal");
      p.finish();
    }
    if (r.has("from_stage")) {
      m.whereStage = r.locationOf("from_stage");
      m.fromStage = r.string("from_stage");
    }
    fractionPair(r, "fractions", m.lowerMassFraction, m.upperMassFraction);
    m.remainingFraction = r.nonNegative("remaining_fraction", 0.01);
    if (m.remainingFraction >= 1)
      r.failKey("remaining_fraction", "a fraction from 0 to below 1", fmt::format("{}", m.remainingFraction));
  }
  if (t == "restitution" || t == "sliding_angle" || t == "force_displacement") {
    if (auto ids = r.optionalChild("particles")) {
      m.whereParticles = r.locationOf("particles");
      for (const auto& it : ids->items()) {
        const long long id = it.asInteger();
        if (id < 0) it.fail("a particle id (0 or more)", fmt::format("{}", id));
        m.particleIds.push_back(id);
      }
      if (m.particleIds.empty()) r.failKey("particles", "a list of particle ids", "an empty list");
    }
  }
  if (t == "restitution" && r.has("normal")) m.normal = r.direction("normal");
  if (t == "sliding_angle" || t == "force_displacement") {
    m.whereWall = r.locationOf("wall");
    m.wall = r.string("wall");
  }
  if (t == "sliding_angle") {
    m.displacementThreshold = r.positive("displacement_threshold", 0.0);
    m.rotationThreshold = r.positive("rotation_threshold", 0.5);
  }
  if (t == "force_displacement") {
    m.dropFraction = r.positive("drop_fraction", 0.3);
    if (m.dropFraction >= 1)
      r.failKey("drop_fraction", "a fraction between 0 and 1", fmt::format("{}", m.dropFraction));
    m.contactForce = r.positive("contact_force", 0.0);
    if (r.has("load_cell")) {
      m.whereLoadCell = r.locationOf("load_cell");
      m.loadCell = r.string("load_cell");
    }
  }
  if (t == "product_size") {
    const YamlReader sv = r.child("sieves");
    m.sieves = sv.asNumbers();
    if (m.sieves.empty()) sv.fail("a list of sieve openings in m", "an empty list");
    for (std::size_t k = 0; k < m.sieves.size(); ++k)
      if (!(m.sieves[k] > 0) || (k > 0 && !(m.sieves[k] > m.sieves[k - 1])))
        sv.fail("sieve openings > 0 in m, ascending", YamlReader::describe(sv.node()));
    m.dustSize = r.positive("dust_size", 0.0);
    m.feedSize = r.positive("feed_size", 0.0);
    if (auto mp = r.optionalChild("measured_passing")) {
      m.measuredPassing = mp->asNumbers();
      if (m.measuredPassing.size() != m.sieves.size())
        r.failKey("measured_passing", fmt::format("one passing fraction per sieve ({})", m.sieves.size()),
                  fmt::format("{}", m.measuredPassing.size()));
      for (double x : m.measuredPassing)
        if (!(x > 0 && x <= 1))
          r.failKey("measured_passing", "fractions in (0, 1] (0.25 is 25 %; eq. 13 divides by them)",
                    YamlReader::describe(mp->node()));
    }
    if (auto w = r.optionalChild("walls")) {
      m.whereWalls = r.locationOf("walls");
      for (const auto& it : w->items()) m.energyWalls.push_back(it.asString());
      if (m.energyWalls.empty()) r.failKey("walls", "a list of wall names", "an empty list");
    }
  }
  if (t == "contact_forces") {
    const long long b = r.integer("bins", 20);
    if (b < 2 || b > 1000) r.failKey("bins", "a whole number from 2 to 1000", fmt::format("{}", b));
    m.bins = static_cast<int>(b);
    m.vtk = r.boolean("vtk", true);
  }
  r.finish();
  return m;
}

int measuredWall(const Scenario& s, const std::string& name) {
  int rigWall = -1, rigMoving = 0;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const Wall& w = s.walls[k];
    if (w.name == name) return static_cast<int>(k);
    if (w.name.rfind(name + ".", 0) == 0 && w.isMoving()) rigWall = static_cast<int>(k), ++rigMoving;
  }
  return rigMoving == 1 ? rigWall : -1;
}

void checkMeasureReferences(const MeasureSpec& m, const Scenario& s) {
  if (!m.at.empty()) checkStage(m.at, m.whereAt, s);
  if (!m.fromStage.empty()) checkStage(m.fromStage, m.whereStage, s);
  auto noSuchWall = [&](const std::string& name, const SourceLocation& where, const char* what) {
    std::vector<std::string> names;
    for (const auto& w : s.walls) names.push_back(w.name);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
    const std::string near = closestWord(name, names);
    throw Error(where, fmt::format("the name of {} among the walls ({})", what, list.empty() ? "none" : list),
                fmt::format("'{}'", name), near.empty() ? std::string{} : fmt::format("did you mean '{}'?", near));
  };
  auto wallNamed = [&](const std::string& name, const SourceLocation& where, const char* what) -> const Wall& {
    if (const int k = measuredWall(s, name); k >= 0) return s.walls[static_cast<std::size_t>(k)];
    noSuchWall(name, where, what);
    return s.walls.front();  // not reached: noSuchWall throws
  };
  if (!m.drumWall.empty()) {
    const Wall& w = wallNamed(m.drumWall, m.whereWall, "the drum");
    if (w.surfaces.empty() || !std::holds_alternative<CylinderSurface>(w.surfaces.front()))
      throw Error(m.whereWall, "a cylinder wall (its axis is the drum axis)",
                  fmt::format("'{}', a {} wall", w.name, w.type));
  }
  if (m.type == "sliding_angle") {
    const Wall& w = wallNamed(m.wall, m.whereWall, "the tilting plate");
    if (!w.isMoving()) throw Error(m.whereWall, "a wall that tilts (with a motion)", fmt::format("'{}', which does not move", w.name));
  }
  for (const auto& name : m.energyWalls) (void)wallNamed(name, m.whereWalls, "a machine wall");
  if (m.type == "product_size" && !s.anyBreakage())
    throw Error(m.where, "a scenario where something can break (a particle template with breakage:)",
                "no template with breakage");
  if (m.type == "force_displacement") {
    const Wall& w = wallNamed(m.wall, m.whereWall, "the piston");
    if (!w.isMoving()) throw Error(m.whereWall, "a wall that moves (a motion or a driven piston)", fmt::format("'{}', which does not move", w.name));
    if (!m.loadCell.empty()) {
      // The load cell is named in full (`cutter.fixed_pad`): a rig's name
      // alone would pick its moving part, which is `wall` already.
      if (std::none_of(s.walls.begin(), s.walls.end(), [&](const Wall& c) { return c.name == m.loadCell; }))
        noSuchWall(m.loadCell, m.whereLoadCell, "the load cell (a rig's part by its full name)");
    }
  }
  // Particle ids are given in insertion order from 0; they must be planned.
  // A rate insertion with a total inserts at most that many; one without,
  // or an insertion by mass, leaves the count open and the ids unchecked.
  if (!m.particleIds.empty()) {
    long long planned = 0;
    bool known = true;
    for (const auto& in : s.inserts) {
      if (in.mode == InsertSpec::Mode::Count) planned += in.count;
      else if (in.mode == InsertSpec::Mode::Explicit) planned += static_cast<long long>(in.positions.size());
      else if (in.mode == InsertSpec::Mode::Rate && in.count > 0) planned += in.count;
      else known = false;
    }
    for (long long id : m.particleIds)
      if (known && id >= planned)
        throw Error(m.whereParticles, fmt::format("particle ids from 0 to {} (the planned particles)", planned - 1),
                    fmt::format("{}", id));
  }
  const double end = plannedDuration(s);
  if (m.windowStart >= 0 && end > 0 && m.windowStart >= end)
    throw Error(m.whereWindow, fmt::format("a window that starts before the run's planned end ({} s)", end),
                fmt::format("a start at {} s", m.windowStart));
  // The planned end is the longest the run can last (a stage with `until`
  // counts its max_time), so a window ending later would average over less
  // than it says. A part of a step of slack for the sum of the stages.
  if (m.windowEnd >= 0 && end > 0 && m.windowEnd > end * (1 + 1e-9))
    throw Error(m.whereWindow, fmt::format("a window that ends by the run's planned end ({} s)", end),
                fmt::format("an end at {} s", m.windowEnd), "the window would reach past the last step");
  if (m.interval > 0 && end > 0 && m.interval > end)
    throw Error(m.whereInterval, fmt::format("an interval no longer than the run ({} s)", end),
                fmt::format("interval {} s", m.interval));
}

}  // namespace grist
