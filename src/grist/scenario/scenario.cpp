#include "grist/scenario/scenario.hpp"
#include "grist/scenario/bond_spec.hpp"
#include "grist/scenario/contact_model_spec.hpp"
#include "grist/scenario/measure_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grist/contact/restitution_map.hpp"
#include "grist/core/constants.hpp"
#include "grist/geometry/rigs.hpp"
#include "grist/scenario/plausibility.hpp"
#include "grist/io/yaml_reader.hpp"

namespace grist {

namespace {

/// Bodies an insertion places that are known when the scenario is read:
/// its count (also a rate insertion's cap), its explicit positions, or for a
/// mass insertion the mass over the template's mean body mass.
double estimatedBodies(const InsertSpec& in, const Scenario& s) {
  if (in.mode == InsertSpec::Mode::Mass) {
    const ParticleTemplate& t = s.templates[static_cast<std::size_t>(in.particleTemplate)];
    return in.mass / (t.density(s.materials[static_cast<std::size_t>(t.material)]) * t.meanVolume());
  }
  return static_cast<double>(in.count) + static_cast<double>(in.positions.size());
}


Material parseMaterial(const YamlReader& r, const std::string& name) {
  r.requireMap("a material");
  Material m;
  m.name = name;
  m.density = r.positive("density");
  const std::string which = r.exactlyOne({"youngs_modulus", "shear_modulus"});
  const YamlReader nu = r.child("poisson_ratio");
  m.poissonRatio = nu.asNumber();
  // 0.5 (incompressible) is accepted: seed 002 Table 1 gives wheat 0.5, and
  // no conversion grist makes divides by 1 - 2 nu (docs/physics.md).
  if (!(m.poissonRatio > -1 && m.poissonRatio <= 0.5))
    nu.fail("a Poisson's ratio in (-1, 0.5]", fmt::format("{}", m.poissonRatio));
  if (which == "youngs_modulus") {
    m.youngsModulus = r.positive("youngs_modulus");
    m.shearModulus = m.youngsModulus / (2 * (1 + m.poissonRatio));
  } else {
    m.shearModulus = r.positive("shear_modulus");
    m.youngsModulus = 2 * m.shearModulus * (1 + m.poissonRatio);
  }
  r.finish();
  return m;
}

double unitInterval(const YamlReader& r, const std::string& key) {
  const YamlReader c = r.child(key);
  const double v = c.asNumber();
  if (!(v > 0 && v <= 1)) c.fail("a restitution coefficient in (0, 1]", fmt::format("{}", v));
  // The exact damping map is tabulated down to this value (restitution_map.hpp).
  if (v < kMinInvertibleRestitution)
    c.fail(fmt::format("a restitution coefficient of at least {} (the smallest the damping map inverts)",
                       kMinInvertibleRestitution),
           fmt::format("{}", v));
  return v;
}

InsertSpec parseInsert(const YamlReader& r, const Scenario& s) {
  r.requireMap("an insertion");
  InsertSpec in;
  in.where = r.location();
  const YamlReader pt = r.child("particles");
  const std::string tname = pt.asString();
  for (std::size_t k = 0; k < s.templates.size(); ++k)
    if (s.templates[k].name == tname && !s.templates[k].fragment) in.particleTemplate = static_cast<int>(k);
  if (in.particleTemplate < 0) {
    std::vector<std::string> names;
    for (const auto& t : s.templates)
      if (!t.fragment) names.push_back(t.name);
    const std::string near = closestWord(tname, names);
    pt.fail("the name of a template under 'particles'", fmt::format("'{}'", tname),
            near.empty() ? std::string{} : fmt::format("did you mean '{}'?", near));
  }
  in.velocity = r.vec3("velocity", {});
  in.angularVelocity = r.vec3("angular_velocity", {});
  in.start = r.nonNegative("start", 0);
  auto quaternion = [](const YamlReader& q) {
    const std::vector<double> v = q.asNumbers();
    if (v.size() != 4) q.fail("a unit quaternion [w, x, y, z] (body to world)", YamlReader::describe(q.node()));
    // Scaled by its largest component first: the norm of [1e308, 0, 0, 0] overflows.
    const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2]), std::abs(v[3])});
    if (!(m > 0)) q.fail("a non-zero quaternion", "[0, 0, 0, 0]");
    return Quat{v[0] / m, v[1] / m, v[2] / m, v[3] / m}.normalized();
  };
  const bool sphereTemplate = !s.templates[static_cast<std::size_t>(in.particleTemplate)].isClump();
  for (const char* key : {"orientation", "orientations"})
    if (sphereTemplate && r.has(key))
      r.failKey(key, "no orientation for a sphere template (a sphere has none)", fmt::format("'{}'", key));
  if (auto o = r.optionalChild("orientation")) {
    if (!(o->isScalar() && o->asString() == "random")) in.orientation = quaternion(*o);
  }
  const long long attempts = r.integer("max_attempts", 1000);
  if (attempts < 1 || attempts > 1'000'000'000)
    r.failKey("max_attempts", "a whole number from 1 to 1000000000", fmt::format("{}", attempts));
  in.maxAttempts = static_cast<int>(attempts);
  // A rate insertion may carry a 'count' cap; otherwise exactly one mode.
  std::string mode;
  if (r.has("rate")) {
    for (const char* other : {"at", "mass"})
      if (r.has(other))
        r.failKey(other, "a rate insertion (capped by 'count' or 'total_mass')",
                  fmt::format("'{}' together with 'rate'", other));
    mode = "rate";
  } else {
    mode = r.exactlyOne({"count", "mass", "at", "rate"});
  }
  if (mode == "at") {
    in.mode = InsertSpec::Mode::Explicit;
    const YamlReader at = r.child("at");
    for (const auto& p : at.items()) in.positions.push_back(p.asVec3());
    if (in.positions.empty()) at.fail("a non-empty list of [x, y, z] positions", "an empty list");
    auto perParticle = [&](const std::string& key, std::vector<Vec3>& dst, const Vec3& common) {
      if (auto c = r.optionalChild(key)) {
        // One vector for all, or one per particle.
        if (c->isSequence() && c->node().size() > 0 && c->node()[0].IsSequence()) {
          for (const auto& v : c->items()) dst.push_back(v.asVec3());
          if (dst.size() != in.positions.size())
            c->fail(fmt::format("one [x, y, z] per position ({})", in.positions.size()),
                    fmt::format("{}", dst.size()));
          return;
        }
        const Vec3 v = c->asVec3();
        dst.assign(in.positions.size(), v);
        return;
      }
      dst.assign(in.positions.size(), common);
    };
    perParticle("velocities", in.velocities, in.velocity);
    perParticle("angular_velocities", in.angularVelocities, in.angularVelocity);
    if (auto o = r.optionalChild("orientations")) {
      for (const auto& q : o->items()) in.orientations.push_back(quaternion(q));
      if (in.orientations.size() != in.positions.size())
        o->fail(fmt::format("one quaternion per position ({})", in.positions.size()),
                fmt::format("{}", in.orientations.size()));
    }
    const bool clump = s.templates[static_cast<std::size_t>(in.particleTemplate)].isClump();
    if (r.has(clump ? "diameters" : "sizes"))
      r.failKey(clump ? "diameters" : "sizes",
                clump ? "'sizes' (the multi-sphere template's size) for a multi-sphere template"
                      : "'diameters' for a sphere template",
                clump ? "'diameters'" : "'sizes'");
    if (auto d = r.optionalChild(clump ? "sizes" : "diameters")) {
      in.diameters = d->asNumbers();
      if (in.diameters.size() != in.positions.size())
        d->fail(fmt::format("one {} per position ({})", clump ? "size" : "diameter", in.positions.size()),
                fmt::format("{}", in.diameters.size()));
      for (double v : in.diameters)
        if (!(v > 0)) d->fail(clump ? "positive sizes (m)" : "positive diameters (m)", fmt::format("{}", v));
    }
  } else {
    in.region = parseRegion(r.child("region"));
    if (mode == "count") {
      in.mode = InsertSpec::Mode::Count;
      const YamlReader c = r.child("count");
      in.count = c.asInteger();
      if (in.count < 1) c.fail("a positive whole number of particles", fmt::format("{}", in.count));
      if (in.count > kMaxParticles)
        c.fail(fmt::format("at most {} particles (the limit of one run)", kMaxParticles),
               fmt::format("{}", in.count));
    } else if (mode == "mass") {
      in.mode = InsertSpec::Mode::Mass;
      in.mass = r.positive("mass");
    }
    if (mode == "count" || mode == "mass") {
      // Refuse now what random placement cannot do, so `grist check` says so.
      const ParticleTemplate& t = s.templates[static_cast<std::size_t>(in.particleTemplate)];
      const double solid = mode == "count" ? static_cast<double>(in.count) * t.meanVolume()
                                           : in.mass / t.density(s.materials[static_cast<std::size_t>(t.material)]);
      const double fill = solid / in.region->volume();
      if (!(fill <= kMaxRandomFill))  // also NaN (an infinite solid volume in an infinite region)
        r.failKey(mode, fmt::format("at most what random placement can fit in the region (solid fraction <= {})",
                                    kMaxRandomFill),
                  fmt::format("solid fraction {:.3f} ({:.4g} m3 of particles in {:.4g} m3)", fill, solid,
                              in.region->volume()),
                  "enlarge the region, insert fewer particles, or insert by rate");
      if (mode == "mass") {
        // The count a mass stands for is bounded like an explicit count (and
        // must be a number: tiny grains have a mean mass that rounds to 0).
        const double bodies = estimatedBodies(in, s);
        if (!(bodies <= static_cast<double>(kMaxParticles)))
          r.failKey("mass", fmt::format("at most {} particles (the limit of one run)", kMaxParticles),
                    fmt::format("{:.4g} kg, about {:.4g} particles of {:.4g} kg", in.mass, bodies,
                                in.mass / bodies));
      }
    } else if (mode == "rate") {
      in.mode = InsertSpec::Mode::Rate;
      const YamlReader rate = r.child("rate");
      rate.requireMap("a rate: {particles_per_second: N} or {kg_per_second: M}");
      const std::string unit = rate.exactlyOne({"particles_per_second", "kg_per_second"});
      in.rateIsMass = unit == "kg_per_second";
      in.rate = rate.positive(unit);
      rate.finish();
      in.stop = r.nonNegative("stop", 0);
      if (in.stop != 0 && in.stop <= in.start)
        r.failKey("stop", fmt::format("a stop time after start ({} s)", in.start), fmt::format("{}", in.stop));
      if (auto c = r.optionalChild("count")) {
        in.count = c->asInteger();
        if (in.count < 1) c->fail("a positive whole number of particles", fmt::format("{}", in.count));
        if (in.count > kMaxParticles)
          c->fail(fmt::format("at most {} particles (the limit of one run)", kMaxParticles),
                  fmt::format("{}", in.count));
      }
      in.mass = r.nonNegative("total_mass", 0);
    }
  }
  r.finish();
  return in;
}

StageSpec parseStage(const YamlReader& r, std::size_t index) {
  r.requireMap("a stage");
  StageSpec st;
  st.name = r.string("name", fmt::format("stage{}", index + 1));
  if (r.has("duration")) st.duration = r.positive("duration");
  if (auto u = r.optionalChild("until")) {
    u->requireMap("stop conditions");
    if (u->has("kinetic_energy_below")) st.kineticEnergyBelow = u->positive("kinetic_energy_below");
    st.minTime = u->nonNegative("min_time", 0);
    if (u->has("max_time")) st.maxTime = u->positive("max_time");
    else u->fail("a bounded stage: 'until' needs 'max_time' (s)", "no max_time");
    u->finish();
  }
  if (st.duration == 0 && st.maxTime == 0)
    r.fail("a stage with 'duration' or 'until: {..., max_time}'", "neither");
  r.finish();
  return st;
}

OutputSpec parseOutput(const YamlReader& r, const std::string& name) {
  r.requireMap("the output settings");
  OutputSpec o;
  o.directory = r.string("directory", "out/" + name);
  if (o.directory.empty()) r.failKey("directory", "a folder name", "an empty string");
  o.interval = r.positive("interval");
  o.vtk = r.boolean("vtk", false);
  o.plots = r.boolean("plots", false);
  if (auto s = r.optionalChild("series")) {
    for (const auto& it : s->items()) {
      const std::string v = it.asString();
      const std::vector<std::string> known = {"energy", "contacts", "walls", "particles", "bonds"};
      if (std::find(known.begin(), known.end(), v) == known.end()) {
        const std::string near = closestWord(v, known);
        it.fail("one of: energy, contacts, walls, particles, bonds", fmt::format("'{}'", v),
                near.empty() ? std::string{} : fmt::format("did you mean '{}'?", near));
      }
      o.series.push_back(v);
    }
  }
  if (auto ids = r.optionalChild("particle_ids"))
    for (const auto& it : ids->items()) o.particleIds.push_back(it.asInteger());
  o.particlesLayout = r.choice("particles_layout", {"per_interval", "single"}, "per_interval");
  if (auto c = r.optionalChild("checkpoint")) {
    c->requireMap("checkpoint settings {interval, keep}");
    o.checkpoint.interval = c->positive("interval");
    const long long keep = c->integer("keep", 3);
    if (keep < 1 || keep > 1000) c->failKey("keep", "a whole number from 1 to 1000", fmt::format("{}", keep));
    o.checkpoint.keep = static_cast<int>(keep);
    c->finish();
  }
  r.finish();
  return o;
}


}  // namespace

Region parseRegion(const YamlReader& r) {
  r.requireMap("a region");
  Region g;
  const std::string type = r.choice("type", {"box", "cylinder"});
  if (type == "box") {
    g.kind = Region::Kind::Box;
    g.min = r.vec3("min");
    g.max = r.vec3("max");
    for (int a = 0; a < 3; ++a)
      if (!(g.min[a] < g.max[a]))
        r.failKey("max", "a box with min < max in every component",
                  fmt::format("min [{}, {}, {}] and max [{}, {}, {}]", g.min.x, g.min.y, g.min.z, g.max.x,
                              g.max.y, g.max.z));
  } else {
    g.kind = Region::Kind::Cylinder;
    g.radius = r.positive("radius");
    g.length = r.positive("length");
    g.base = r.vec3("base", {0, 0, 0});
    g.axis = r.direction("axis", {0, 0, 1});
    const Vec3 top = g.base + g.axis * g.length;
    Vec3 ext;
    for (int a = 0; a < 3; ++a) ext[a] = g.radius * std::sqrt(std::max(0.0, 1 - g.axis[a] * g.axis[a]));
    g.min = cwiseMin(g.base, top) - ext;
    g.max = cwiseMax(g.base, top) + ext;
  }
  r.finish();
  return g;
}

int Scenario::materialIndex(const std::string& n) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == n) return static_cast<int>(k);
  return -1;
}

const Interaction* Scenario::interaction(int a, int b) const {
  for (const auto& in : interactions)
    if ((in.a == a && in.b == b) || (in.a == b && in.b == a)) return &in;
  return nullptr;
}

double Scenario::shortestLinearContactTime(double mStar) const {
  double tc = 0;
  for (std::size_t k = 0; k < interactions.size(); ++k) {
    const ContactModelSpec& pm = k < interactionModels.size() ? interactionModels[k] : ContactModelSpec{};
    if (!modelInfo(ContactSlot::Normal, effectiveModel(pm, contactModel, ContactSlot::Normal)).linearStiffness)
      continue;
    // A pair's own stiffness or collision time replaces the run's (either).
    const bool own = pm.find("stiffness") || pm.find("collision_time");
    const ContactModelSpec& from = own ? pm : contactModel;
    const double* kn = from.find("stiffness");
    const double* given = from.find("collision_time");
    const double t = kn ? kPi * std::sqrt(mStar / *kn) : given ? *given : 0.0;
    if (t > 0) tc = tc > 0 ? std::min(tc, t) : t;
  }
  return tc;
}

const ContactModelSpec& Scenario::interactionModel(int a, int b) const {
  static const ContactModelSpec inherited;
  for (std::size_t k = 0; k < interactions.size(); ++k) {
    const Interaction& in = interactions[k];
    if (((in.a == a && in.b == b) || (in.a == b && in.b == a)) && k < interactionModels.size())
      return interactionModels[k];
  }
  return inherited;
}

Scenario parseScenario(const std::string& text, const std::string& file) {
  const YamlReader root = YamlReader::fromString(text, file);
  Scenario s;
  s.file = file;
  s.source = text;
  std::vector<std::string> materialNames;

  auto materialRef = [&](const YamlReader& node) {
    const std::string n = node.asString();
    const int k = s.materialIndex(n);
    if (k < 0) {
      const std::string near = closestWord(n, materialNames);
      node.fail("the name of a material under 'materials'", fmt::format("'{}'", n),
                near.empty() ? std::string{} : fmt::format("did you mean '{}'?", near));
    }
    return k;
  };

  {  // simulation
    const YamlReader sim = root.child("simulation");
    sim.requireMap("the simulation settings");
    s.name = sim.string("name");
    const long long seed = sim.integer("seed", 0);
    if (seed < 0) sim.failKey("seed", "a whole number >= 0", fmt::format("{}", seed));
    s.seed = static_cast<unsigned long long>(seed);
    s.gravity = sim.vec3("gravity", {0, 0, -9.81});
    const YamlReader ts = sim.child("timestep");
    if (ts.isMap()) {
      s.timestep.automatic = true;
      const YamlReader f = ts.child("auto");
      s.timestep.value = f.asNumber();
      if (!(s.timestep.value > 0 && s.timestep.value <= 1))
        f.fail("a fraction of the Rayleigh time step in (0, 1]", fmt::format("{}", s.timestep.value));
      ts.finish();
    } else {
      s.timestep.automatic = false;
      s.timestep.value = ts.asNumber();
      if (!(s.timestep.value > 0)) ts.fail("a positive time step in s", fmt::format("{}", s.timestep.value));
    }
    if (auto d = sim.optionalChild("domain")) {
      Region dom;
      dom.min = d->vec3("min");
      dom.max = d->vec3("max");
      for (int a = 0; a < 3; ++a)
        if (!(dom.min[a] < dom.max[a])) d->failKey("max", "a domain with min < max", "min >= max");
      d->finish();
      s.domain = dom;
    }
    s.skinFraction = sim.positive("skin", 0.1);
    sim.finish();
  }
  {  // materials
    const YamlReader mats = root.child("materials");
    mats.requireMap("materials by name");
    for (const auto& n : mats.keys()) {
      s.materials.push_back(parseMaterial(mats.child(n), n));
      materialNames.push_back(n);
    }
    if (s.materials.empty()) mats.fail("at least one material", "none");
  }
  s.contactModel = defaultRunContactModel();
  if (auto cm = root.optionalChild("contact_model")) s.contactModel = parseRunContactModel(*cm);
  {  // interactions
    const YamlReader list = root.child("interactions");
    for (const auto& r : list.items()) {
      r.requireMap("an interaction");
      Interaction in;
      in.where = r.location();
      const YamlReader between = r.child("between");
      if (!between.isSequence() || between.node().size() != 2)
        between.fail("a pair of material names [a, b]", YamlReader::describe(between.node()));
      in.a = materialRef(between.item(0));
      in.b = materialRef(between.item(1));
      if (s.interaction(in.a, in.b))
        between.fail("one interaction per pair of materials",
                     fmt::format("a second one for [{}, {}]", s.materials[in.a].name, s.materials[in.b].name));
      in.restitution = unitInterval(r, "restitution");
      in.staticFriction = r.nonNegative("static_friction", -1);
      if (in.staticFriction < 0) r.child("static_friction");  // required: reports it missing
      in.dynamicFriction = r.nonNegative("dynamic_friction", in.staticFriction);
      if (in.dynamicFriction > in.staticFriction)
        r.failKey("dynamic_friction", fmt::format("at most the static friction ({})", in.staticFriction),
                  fmt::format("{}", in.dynamicFriction));
      in.rollingFriction = r.nonNegative("rolling_friction", 0);
      in.rollingDamping = r.nonNegative("rolling_damping", 0.3);
      ContactModelSpec pairModel;
      const std::optional<YamlReader> cm = r.optionalChild("contact_model");
      if (cm) pairModel = parsePairContactModel(*cm, s.contactModel);
      // normal_stiffness: the pair's linear spring, as `stiffness` in its contact_model.
      in.normalStiffness = r.positive("normal_stiffness", 0.0);
      if (in.normalStiffness > 0) {
        const ModelInfo& n = modelInfo(ContactSlot::Normal, effectiveModel(pairModel, s.contactModel, ContactSlot::Normal));
        if (!n.linearStiffness)
          r.failKey("normal_stiffness",
                    fmt::format("no normal_stiffness with normal: {} (it has no linear spring)", n.keyword),
                    fmt::format("{}", in.normalStiffness));
        if (pairModel.find("stiffness") || pairModel.find("collision_time"))
          r.failKey("normal_stiffness", "the pair's stiffness given once (here or in its contact_model)",
                    "both");
        pairModel.values.emplace_back("stiffness", in.normalStiffness);
      }
      // Reported at the pair's contact_model when it has one.
      checkPairContactModel(pairModel, s.contactModel, cm ? *cm : r);
      r.finish();
      s.interactions.push_back(in);
      s.interactionModels.push_back(pairModel);
    }
  }
  {  // particles
    const YamlReader parts = root.child("particles");
    parts.requireMap("particle templates by name");
    for (const auto& n : parts.keys()) {
      const YamlReader t = parts.child(n);
      t.requireMap("a particle template");
      ParticleTemplate pt;
      pt.name = n;
      pt.material = materialRef(t.child("material"));
      if (t.choice("shape", {"sphere", "multisphere"}) == "sphere") {
        pt.diameter = SizeDistribution::parse(t.child("diameter"));
      } else {
        pt.clump = parseMultisphere(t);
      }
      parseBonds(t, pt);
      if (auto b = t.optionalChild("breakage")) {
        if (pt.bonds)
          t.failKey("breakage", "breakage by replacement or bonds, not both (a bonded grain breaks by its bonds)",
                    "both 'bonds' and 'breakage'");
        pt.breakage = parseBreakage(*b, pt.minEquivalentDiameter());
      }
      t.finish();
      s.templates.push_back(std::move(pt));
    }
    // Each breakable template's fragments: spheres from its minimum fragment
    // size up to its largest body, of its density, breaking as it does. The
    // time step and cells see them as they see inserted spheres.
    const std::size_t declared = s.templates.size();
    for (std::size_t k = 0; k < declared; ++k) {
      if (!s.templates[k].breakage) continue;
      ParticleTemplate f;
      f.name = s.templates[k].name + ".fragments";
      f.material = s.templates[k].material;
      f.diameter = SizeDistribution::uniform(s.templates[k].breakage->minimumSize,
                                             s.templates[k].maxEquivalentDiameter());
      f.breakage = s.templates[k].breakage;
      f.fragment = true;
      f.fragmentDensity = s.templates[k].density(s.materials[static_cast<std::size_t>(f.material)]);
      s.templates[k].fragmentTemplate = static_cast<int>(s.templates.size());
      f.fragmentTemplate = s.templates[k].fragmentTemplate;
      s.templates.push_back(std::move(f));
    }
  }
  // Bonded grains run as free spheres, rigid multi-sphere grains as bodies:
  // one run integrates one or the other (docs/scenario.md, `bonds`).
  for (const auto& a : s.templates)
    for (const auto& b : s.templates)
      if (a.isBonded() && b.isRigidClump())
        root.child("particles").child(a.name).failKey(
            "bonds", "bonded-sphere and rigid multi-sphere templates in separate scenarios",
            fmt::format("bonded template '{}' beside rigid multi-sphere template '{}'", a.name, b.name),
            "give the multi-sphere template bonds too, or run it in its own scenario");
  std::vector<std::string> wallKeys;  // the walls: key of each wall (a rig's parts share theirs)
  if (auto w = root.optionalChild("walls")) {
    w->requireMap("walls by name");
    for (const auto& n : w->keys()) {
      const YamlReader wr = w->child(n);
      // A rig (rigs.hpp) expands into several walls named <n>.<part>.
      const bool rig = wr.isMap() && wr.has("type") && wr.child("type").isScalar() && wr.string("type") == "rig";
      std::vector<Wall> parts;
      if (rig) parts = expandRig(wr, n);
      else parts.push_back(parseWall(wr, n));
      for (auto& wall : parts) {
        wall.material = materialRef(wr.child("material"));
        wallKeys.push_back(n);
        s.walls.push_back(std::move(wall));
      }
    }
  }
  {  // insert
    const YamlReader list = root.child("insert");
    for (const auto& r : list.items()) s.inserts.push_back(parseInsert(r, s));
    double total = 0;  // count, explicit and mass insertions (a mass as the count it stands for)
    for (const auto& in : s.inserts) total += estimatedBodies(in, s);
    if (total > static_cast<double>(kMaxParticles))
      list.fail(fmt::format("at most {} particles in all", kMaxParticles), fmt::format("{:.0f}", total));
  }
  {  // stages
    const YamlReader list = root.child("stages");
    const auto items = list.items();
    for (std::size_t k = 0; k < items.size(); ++k) s.stages.push_back(parseStage(items[k], k));
    if (s.stages.empty()) list.fail("at least one stage", "an empty list");
  }
  // A wall's motion stage must be one of the stages: a misspelt one would
  // never start it. Reported at the key that names it (motion_stage, or a
  // rig's lift_stage, gate_stage...).
  if (auto w = root.optionalChild("walls"))
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
      const std::string& st = s.walls[i].motionStage;
      std::vector<std::string> names;
      for (const auto& g : s.stages) names.push_back(g.name);
      if (st.empty() || std::find(names.begin(), names.end(), st) != names.end()) continue;
      const YamlReader wr = w->child(wallKeys[i]);
      std::string key = "motion_stage";
      for (const auto& k : wr.keys())
        if (k.size() > 6 && k.ends_with("_stage") && wr.child(k).isScalar() && wr.string(k) == st) key = k;
      std::string list;
      for (const auto& g : names) list += (list.empty() ? "'" : ", '") + g + "'";
      const std::string near = closestWord(st, names);
      throw Error(wr.locationOf(key), "the name of one of the stages (" + list + ")", fmt::format("'{}'", st),
                  near.empty() ? std::string{} : fmt::format("did you mean '{}'?", near));
    }
  if (auto o = root.optionalChild("output")) s.output = parseOutput(*o, s.name);
  else {
    s.output.directory = "out/" + s.name;
    s.output.interval = 0;
  }
  if (auto m = root.optionalChild("measure"))
    for (const auto& r : m->items()) {
      s.measures.push_back(parseMeasure(r));
      for (std::size_t k = 0; k + 1 < s.measures.size(); ++k)
        if (s.measures[k].name == s.measures.back().name)
          r.fail("a measurement name not used before (set 'name' to tell them apart)",
                 fmt::format("a second '{}'", s.measures.back().name));
    }

  // Every pair of materials that can touch needs an interaction.
  std::vector<int> particleMats;
  for (const auto& t : s.templates)
    if (std::find(particleMats.begin(), particleMats.end(), t.material) == particleMats.end())
      particleMats.push_back(t.material);
  for (std::size_t a = 0; a < particleMats.size(); ++a)
    for (std::size_t b = a; b < particleMats.size(); ++b)
      if (!s.interaction(particleMats[a], particleMats[b]))
        throw Error(root.locationOf("interactions"),
                    fmt::format("an interaction between particle materials '{}' and '{}'",
                                s.materials[particleMats[a]].name, s.materials[particleMats[b]].name),
                    "none");
  if (auto w = root.optionalChild("walls"))
    for (std::size_t i = 0; i < s.walls.size(); ++i)
      for (int pm : particleMats)
        if (const Wall& wall = s.walls[i]; !s.interaction(pm, wall.material))
          throw Error(w->child(wallKeys[i]).locationOf("material"),
                      fmt::format("an interaction between particle material '{}' and wall material '{}'",
                                  s.materials[pm].name, s.materials[wall.material].name),
                      "none in 'interactions'");
  for (const auto& m : s.measures) checkMeasureReferences(m, s);
  root.finish();
  checkPlausibility(s, root);  // after finish(): an unknown key is the likelier mistake
  return s;
}

bool Scenario::anyBreakage() const {
  return std::any_of(templates.begin(), templates.end(), [](const auto& t) { return t.breakage.has_value(); });
}

Scenario loadScenario(const std::string& path) {
  // A folder opens as a stream on Linux and reads as an empty file.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(SourceLocation{path, 0, "(file)"}, "a scenario file", "a directory");
  std::ifstream in(path);
  if (!in) throw Error(SourceLocation{path, 0, "(file)"}, "a readable scenario file", "a file that cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseScenario(ss.str(), path);
}

}  // namespace grist
