#include "grist/geometry/rigs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include "grist/core/constants.hpp"
#include "grist/core/error.hpp"

namespace grist {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


// ------------------------------------------------------------------ motions

// Motions are built from their YAML text so they are exactly what a user
// writing the same `motion:` by hand would get (fmt's {} prints the shortest
// text that reads back to the same double). The numbers are validated
// before, so parsing cannot fail.
WallMotion motionFrom(const std::string& flow) {
  const YamlReader r = YamlReader::fromString("motion: " + flow + "\n", "<rig motion>");
  return WallMotion::parse(r.child("motion"));
}

std::string stopKey(double stop) { return std::isfinite(stop) ? fmt::format(", stop: {}", stop) : std::string{}; }

WallMotion translate(const Vec3& velocity, double stop) {
  return motionFrom(fmt::format("{{type: translate, velocity: {}{}}}", yamlList(velocity), stopKey(stop)));
}

/// `speedKey` is rpm or angular_velocity.
WallMotion rotate(const Vec3& axis, const Vec3& point, const char* speedKey, double speed, double ramp,
                  double stop) {
  return motionFrom(fmt::format("{{type: rotate, axis: {}, point: {}, {}: {}, ramp: {}{}}}", yamlList(axis), yamlList(point),
                                speedKey, speed, ramp, stopKey(stop)));
}

// ------------------------------------------------------------------ geometry helpers

void grow(Wall& w, const Vec3& p) {
  w.boundsMin = cwiseMin(w.boundsMin, p);
  w.boundsMax = cwiseMax(w.boundsMax, p);
}

// Bounds of a circle of radius r centred at c in the plane normal to unit n.
void growByCircle(Wall& w, const Vec3& c, const Vec3& n, double r) {
  const Vec3 h{r * std::sqrt(std::max(0.0, 1 - n.x * n.x)), r * std::sqrt(std::max(0.0, 1 - n.y * n.y)),
               r * std::sqrt(std::max(0.0, 1 - n.z * n.z))};
  grow(w, c - h);
  grow(w, c + h);
}

// Triangle mesh assembled from quads; vertices given twice (shared corners)
// are stored once so neighbouring faces share their edges.
struct MeshBuilder {
  TriangleMesh mesh;

  std::uint32_t vertex(const Vec3& p) {
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      if (mesh.vertices[i] == p) return static_cast<std::uint32_t>(i);
    mesh.vertices.push_back(p);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  }
  /// Planar quad a-b-c-d (in order round its edge); its normal is
  /// (b - a) x (c - a), right-handed with the order.
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const std::uint32_t ia = vertex(a), ib = vertex(b), ic = vertex(c), id = vertex(d);
    mesh.triangles.push_back({ia, ib, ic});
    mesh.triangles.push_back({ia, ic, id});
  }
};

void setMesh(Wall& w, MeshBuilder&& b) {
  w.boundsMin = w.boundsMax = b.mesh.vertices.front();
  for (const auto& v : b.mesh.vertices) grow(w, v);
  w.mesh = std::make_shared<const TriangleMesh>(std::move(b.mesh));
}

// The domain (when not given) is the union of the wall bounds: a part that
// moves carries particles with it (a tilting plate) or must stay inside the
// domain, so its bounds cover the poses it passes through up to `tEnd`.
void growBySweep(Wall& w, double tEnd) {
  if (!(tEnd > 0) || !std::isfinite(tEnd)) return;
  std::vector<Vec3> pts;
  if (w.mesh) {
    pts = w.mesh->vertices;
  } else {
    for (int k = 0; k < 8; ++k)
      pts.push_back({(k & 1) ? w.boundsMax.x : w.boundsMin.x, (k & 2) ? w.boundsMax.y : w.boundsMin.y,
                     (k & 4) ? w.boundsMax.z : w.boundsMin.z});
  }
  constexpr int kSamples = 16;
  for (int s = 1; s <= kSamples; ++s) {
    const WallPose p = w.motion.pose(tEnd * s / kSamples);
    for (const auto& x : pts) grow(w, p.apply(x));
  }
}

// ------------------------------------------------------------------ key helpers

double positive(const YamlReader& n, const std::string& key) { return n.positive(key); }

// An angle in radians in (0, hi] (or (0, hi) when open; from 0 itself when
// zeroAllowed). A value that only makes sense in degrees gets a hint.
double angle(const YamlReader& n, const std::string& key, double hi, bool open, const char* hiText,
             const double* dflt = nullptr, bool zeroAllowed = false) {
  if (dflt && !n.has(key)) return *dflt;
  const YamlReader c = n.child(key);
  const double v = c.asNumber();
  if (!((zeroAllowed ? v >= 0 : v > 0) && (open ? v < hi : v <= hi))) {
    const std::string hint =
        v > hi && v <= 360 ? fmt::format("angles are in radians: {} degrees is {:.6g} rad", v, v * kPi / 180)
                           : std::string{};
    c.fail(fmt::format("an angle in radians in {}0, {}{}", zeroAllowed ? "[" : "(", hiText, open ? ")" : "]"),
           fmt::format("{}", v), hint);
  }
  return v;
}

// The stage whose start sets a part going ("" = the start of the run).
std::string stage(const YamlReader& n, const std::string& key) {
  if (!n.has(key)) return {};
  const YamlReader c = n.child(key);
  const std::string s = c.asString();
  if (s.empty()) c.fail("a stage name (the 'name' of one of the stages)", "an empty string");
  return s;
}

// A key that only belongs with a setting that is off.
void refuseWithout(const YamlReader& n, const std::string& key, const std::string& why) {
  if (n.has(key)) n.failKey(key, fmt::format("no '{}' {}", key, why), fmt::format("'{}'", key));
}


// A rig motion's duration, travel / speed, becomes the stop time of the motion
// it writes: it must be a positive, finite number of seconds (1e-300 m at
// 1e300 m/s underflows to 0 s, 1e300 m at 1e-300 m/s overflows).
double travelTime(const YamlReader& n, const std::string& speedKey, const std::string& travelName, double travel,
                  double speed, const char* unit) {
  const double t = travel / speed;
  if (!(t > 0) || !std::isfinite(t))
    n.failKey(speedKey, fmt::format("a duration {} / {} that is positive and finite", travelName, speedKey),
              fmt::format("{} {} / {} {}/s = {} s", travel, unit, speed, unit, t));
  return t;
}

// ------------------------------------------------------------------ the rigs

struct Rig {
  const YamlReader& node;
  std::string name;
  std::string material;
  std::vector<Wall> walls;

  Wall& add(const std::string& part, const std::string& type) {
    Wall w;
    w.name = name + "." + part;
    w.type = type;
    w.materialName = material;
    walls.push_back(std::move(w));
    return walls.back();
  }
  Wall& disc(const std::string& part, const Vec3& c, const Vec3& n, double r) {
    Wall& w = add(part, "disc");
    w.surfaces.push_back(DiscSurface{c, n, r, 0.0});
    w.boundsMin = w.boundsMax = c;
    growByCircle(w, c, n, r);
    return w;
  }
};

// Bottomless tube on a plate, lifted (seed 003: 40 x 120 mm at 1 mm/s).
void liftedCylinder(Rig& r) {
  const YamlReader& n = r.node;
  const double d = positive(n, "diameter"), h = positive(n, "height");
  const Vec3 base = n.vec3("base", {0, 0, 0});
  const double speed = positive(n, "lift_speed");
  const double distance = n.positive("lift_distance", h);
  const double liftTime = travelTime(n, "lift_speed", "lift_distance", distance, speed, "m");
  const std::string st = stage(n, "lift_stage");
  const bool plate = n.boolean("plate", true);
  const double plateR = n.positive("plate_radius", 3 * d);
  if (!plate) refuseWithout(n, "plate_radius", "with plate: false");
  if (!(plateR > 0.5 * d))
    n.failKey("plate_radius", fmt::format("a radius larger than the tube's ({})", 0.5 * d), fmt::format("{}", plateR));

  const Vec3 z{0, 0, 1};
  Wall& side = r.add("side", "cylinder");
  // Two-sided: particles are inside while it stands, and the lifted tube's
  // lower rim must not pull in the grains flowing out under it.
  side.surfaces.push_back(CylinderSurface{base, z, 0.5 * d, h, kSideBoth});
  side.boundsMin = side.boundsMax = base;
  growByCircle(side, base, z, 0.5 * d);
  growByCircle(side, base + h * z, z, 0.5 * d);
  side.motion = translate(speed * z, liftTime);
  side.motionStage = st;
  growBySweep(side, liftTime);
  if (plate) r.disc("plate", base, z, plateR);
}

// The floor and gate keys shared by the two hoppers.
struct HopperCommon {
  bool gate = true;
  std::string gateStage;
  double gateSpeed = 0.5;
  bool floor = true;
  double floorRadius = 0;
};

HopperCommon hopperCommon(const YamlReader& n, double defaultFloorRadius) {
  HopperCommon c;
  c.gate = n.boolean("gate", true);
  if (c.gate) {
    if (!n.has("gate_stage")) {
      // child() reports a near miss as the typo it is; otherwise say what it is for.
      try {
        n.child("gate_stage");
      } catch (const Error& e) {
        if (e.found().starts_with("unknown key")) throw;
        throw Error(e.where(), "the required key 'gate_stage' (the stage at whose start the gate opens)",
                    "it missing", "or gate: false for an orifice that is open from the start");
      }
    }
    c.gateStage = stage(n, "gate_stage");
    c.gateSpeed = n.positive("gate_speed", c.gateSpeed);
  } else {
    refuseWithout(n, "gate_stage", "with gate: false");
    refuseWithout(n, "gate_speed", "with gate: false");
  }
  c.floor = n.boolean("floor", true);
  c.floorRadius = n.positive("floor_radius", defaultFloorRadius);
  if (!c.floor) refuseWithout(n, "floor_radius", "with floor: false");
  return c;
}

// A gate under the orifice: a plate of half width `reach` (beyond the
// orifice) that slides -x by `travel` at the gate speed from its stage on.
void finishGate(Wall& g, const HopperCommon& c, const YamlReader& n, double travel) {
  const double t = travelTime(n, "gate_speed", "the gate travel", travel, c.gateSpeed, "m");
  g.motion = translate({-c.gateSpeed, 0, 0}, t);
  g.motionStage = c.gateStage;
  growBySweep(g, t);
}

// Plane wedge with a rectangular orifice (seed 004: half angle 25 deg,
// depth 21 mm, orifice 15 x 21 mm, 68 mm above the floor).
void wedgeHopper(Rig& r) {
  const YamlReader& n = r.node;
  const double alpha = angle(n, "half_angle", kPi / 2, true, "pi/2");
  const double depth = positive(n, "depth"), w = positive(n, "orifice_width");
  const double h = positive(n, "height"), ho = positive(n, "outlet_height");
  const Vec3 base = n.vec3("base", {0, 0, 0});
  const HopperCommon c = hopperCommon(n, ho + h);

  const double x0 = base.x, y0 = base.y, y1 = base.y + depth;
  const double zo = base.z + ho, zt = zo + h;
  const double hw = 0.5 * w, tw = hw + h * std::tan(alpha);
  // Corners of the front (y0) and back (y1) faces: orifice edge A-B, top edge D-C.
  const Vec3 A0{x0 - hw, y0, zo}, B0{x0 + hw, y0, zo}, C0{x0 + tw, y0, zt}, D0{x0 - tw, y0, zt};
  const Vec3 A1{x0 - hw, y1, zo}, B1{x0 + hw, y1, zo}, C1{x0 + tw, y1, zt}, D1{x0 - tw, y1, zt};
  MeshBuilder body;  // normals point into the hopper
  body.quad(A0, A1, D1, D0);  // left slope
  body.quad(B0, C0, C1, B1);  // right slope
  body.quad(A0, D0, C0, B0);  // front face
  body.quad(A1, B1, C1, D1);  // back face
  setMesh(r.add("body", "mesh"), std::move(body));

  if (c.gate) {
    // Twice the orifice width in x, a margin of half of it in y, at the
    // orifice's height; it slides -x by 2 w, clear of the orifice.
    MeshBuilder gate;
    const double m = hw;
    gate.quad({x0 - w, y0 - m, zo}, {x0 + w, y0 - m, zo}, {x0 + w, y1 + m, zo}, {x0 - w, y1 + m, zo});
    Wall& g = r.add("gate", "mesh");
    setMesh(g, std::move(gate));
    finishGate(g, c, n, 2 * w);
  }
  if (c.floor) r.disc("floor", {x0, 0.5 * (y0 + y1), base.z}, {0, 0, 1}, c.floorRadius);
}

// Conical hopper (frustum) with a circular outlet.
void conicalHopper(Rig& r) {
  const YamlReader& n = r.node;
  const double dOut = positive(n, "outlet_diameter"), h = positive(n, "height");
  const double ho = positive(n, "outlet_height");
  const std::string which = n.exactlyOne({"top_diameter", "half_angle"});
  double dTop = 0;
  if (which == "top_diameter") {
    dTop = positive(n, "top_diameter");
    if (!(dTop > dOut))
      n.failKey("top_diameter", fmt::format("a diameter larger than outlet_diameter ({})", dOut),
                fmt::format("{}", dTop));
  } else {
    dTop = dOut + 2 * h * std::tan(angle(n, "half_angle", kPi / 2, true, "pi/2"));
  }
  const Vec3 base = n.vec3("base", {0, 0, 0});
  const HopperCommon c = hopperCommon(n, std::max(ho + h, dTop));

  const Vec3 z{0, 0, 1};
  const Vec3 outlet = base + ho * z;
  Wall& cone = r.add("cone", "cone");
  cone.surfaces.push_back(ConeSurface{outlet, z, 0.5 * dOut, 0.5 * dTop, h, kSideBoth});
  cone.boundsMin = cone.boundsMax = outlet;
  growByCircle(cone, outlet, z, 0.5 * dOut);
  growByCircle(cone, outlet + h * z, z, 0.5 * dTop);
  if (c.gate) {
    // A disc of twice the outlet's radius under it, sliding -x by 2 D.
    Wall& g = r.disc("gate", outlet, z, dOut);
    finishGate(g, c, n, 2 * dOut);
  }
  if (c.floor) r.disc("floor", base, z, c.floorRadius);
}

// Rotating drum with optional lifters and end walls (seed 000: 140 mm).
void rotatingDrum(Rig& r) {
  const YamlReader& n = r.node;
  const double d = positive(n, "diameter"), len = positive(n, "length");
  const Vec3 centre = n.vec3("centre", {0, 0, 0});
  const Vec3 axis = n.direction("axis", {0, 1, 0});
  const YamlReader rpmNode = n.child("rpm");
  const double rpm = rpmNode.asNumber();
  if (!(rpm != 0) || !std::isfinite(rpm)) rpmNode.fail("a non-zero speed in rev/min (signed)", fmt::format("{}", rpm));
  const double ramp = n.nonNegative("ramp", 0.0);
  const std::string st = stage(n, "rotate_stage");
  const bool ends = n.boolean("end_walls", true);
  const double R = 0.5 * d;

  int count = 0;
  double lifterH = 0;
  if (auto l = n.optionalChild("lifters")) {
    l->requireMap("lifters {count, height}");
    const YamlReader cn = l->child("count");
    const long long k = cn.asInteger();
    if (k < 1 || k > 360) cn.fail("a whole number of lifters from 1 to 360", fmt::format("{}", k));
    count = static_cast<int>(k);
    lifterH = l->positive("height");
    if (!(lifterH < R)) l->failKey("height", fmt::format("a height below the drum radius ({})", R), fmt::format("{}", lifterH));
    l->finish();
  }

  const WallMotion motion = rotate(axis, centre, "rpm", rpm, ramp, kInf);
  const Vec3 b = centre - 0.5 * len * axis, t = centre + 0.5 * len * axis;
  Wall& shell = r.add("shell", "cylinder");
  shell.surfaces.push_back(CylinderSurface{b, axis, R, len, kSideInside});
  shell.boundsMin = shell.boundsMax = b;
  growByCircle(shell, b, axis, R);
  growByCircle(shell, t, axis, R);
  shell.motion = motion;
  shell.motionStage = st;
  if (ends) {
    Wall& e = r.add("ends", "disc");
    e.surfaces.push_back(DiscSurface{b, axis, R, 0.0});
    e.surfaces.push_back(DiscSurface{t, -axis, R, 0.0});
    e.boundsMin = shell.boundsMin;
    e.boundsMax = shell.boundsMax;
    e.motion = motion;
    e.motionStage = st;
  }
  if (count > 0) {
    // Lifter 0 hangs straight down (towards -z as seen along the axis; any
    // perpendicular when the axis is vertical), the others follow at equal
    // angles in the positive sense about the axis.
    Vec3 down = Vec3{0, 0, -1} - dot(Vec3{0, 0, -1}, axis) * axis;
    down = norm(down) > 1e-9 ? normalized(down) : anyPerpendicular(axis);
    const Vec3 side = cross(axis, down);
    MeshBuilder m;
    for (int k = 0; k < count; ++k) {
      const double phi = 2 * kPi * k / count;
      const Vec3 e = std::cos(phi) * down + std::sin(phi) * side;
      m.quad(b + R * e, t + R * e, t + (R - lifterH) * e, b + (R - lifterH) * e);
    }
    Wall& l = r.add("lifters", "mesh");
    setMesh(l, std::move(m));
    l.motion = motion;
    l.motionStage = st;
  }
}

// Square or rectangular plate tilted at a constant rate (seed 000, eq. 1:
// mu = tan alpha at the onset of sliding).
void tiltingPlate(Rig& r) {
  const YamlReader& n = r.node;
  const double len = positive(n, "length"), wid = positive(n, "width");
  const Vec3 centre = n.vec3("centre", {0, 0, 0});
  const Vec3 a = n.direction("tilt_axis", {0, 1, 0});
  if (std::abs(a.z) > 1e-12)
    n.failKey("tilt_axis", "a horizontal axis (z component 0: the plate lies flat at rest)", yamlList(a));
  const double rate = positive(n, "tilt_rate");
  const double dfltMax = kPi / 3;
  const double maxAngle = angle(n, "max_angle", kPi / 2, false, "pi/2", &dfltMax);
  const std::string pivot = n.choice("pivot", {"edge", "centre"}, "edge");
  const std::string st = stage(n, "tilt_stage");

  // Length runs along e = a x z; turning by the right-hand rule about a
  // lowers the +e end, so the edge pivot is the +e edge: the plate rises
  // from it.
  const Vec3 e = cross(a, Vec3{0, 0, 1});
  const Vec3 hl = 0.5 * len * e, hw = 0.5 * wid * a;
  MeshBuilder m;
  m.quad(centre - hl - hw, centre + hl - hw, centre + hl + hw, centre - hl + hw);  // normal +z
  Wall& p = r.add("plate", "mesh");
  setMesh(p, std::move(m));
  const Vec3 point = pivot == "edge" ? centre + hl : centre;
  const double t = travelTime(n, "tilt_rate", "max_angle", maxAngle, rate, "rad");
  p.motion = rotate(a, point, "angular_velocity", rate, 0.0, t);
  p.motionStage = st;
  growBySweep(p, t);
}

// Lower plate and a speed- or force-driven piston (seed 001 Fig. 7a: a
// 100 kg piston descending at 0.005 m/s).
void pistonPress(Rig& r) {
  const YamlReader& n = r.node;
  const Vec3 base = n.vec3("base", {0, 0, 0});
  const double plateR = positive(n, "plate_radius"), pistonR = positive(n, "piston_radius");
  const double h0 = positive(n, "piston_height");
  const std::string st = stage(n, "press_stage");
  const std::string mode = n.exactlyOne({"speed", "mass"});
  double dieR = 0;
  if (n.has("die_radius")) {
    dieR = positive(n, "die_radius");
    if (!(dieR >= pistonR && dieR <= plateR))
      n.failKey("die_radius",
                fmt::format("a radius from piston_radius ({}) to plate_radius ({})", pistonR, plateR),
                fmt::format("{}", dieR));
  }

  const Vec3 z{0, 0, 1};
  r.disc("plate", base, z, plateR);
  Wall& p = r.disc("piston", base + h0 * z, -z, pistonR);
  p.motionStage = st;
  if (mode == "speed") {
    for (const char* k : {"force", "max_speed", "gravity"}) refuseWithout(n, k, "with a speed-driven piston (give 'mass' for a force-driven one)");
    const double v = positive(n, "speed");
    const double stroke = n.positive("stroke", h0);
    if (!(stroke <= h0))
      n.failKey("stroke", fmt::format("a travel of at most piston_height ({})", h0), fmt::format("{}", stroke));
    p.motion = translate(-v * z, travelTime(n, "speed", "stroke", stroke, v, "m"));
  } else {
    refuseWithout(n, "stroke", "with a force-driven piston (it stops where the forces balance)");
    Wall::Driven dr;
    dr.axis = -z;
    dr.mass = positive(n, "mass");
    dr.externalForce = n.number("force", 0.0);
    dr.gravity = n.boolean("gravity", true);
    dr.maxSpeed = n.nonNegative("max_speed", 0.0);
    p.driven = dr;
  }
  if (dieR > 0) {
    Wall& die = r.add("die", "cylinder");
    die.surfaces.push_back(CylinderSurface{base, z, dieR, h0, kSideBoth});
    die.boundsMin = die.boundsMax = base;
    growByCircle(die, base, z, dieR);
    growByCircle(die, base + h0 * z, z, dieR);
  }
}

// Two impact pads that cut a grain like the blades of a guillotine shear
// (seed 002 Fig. 5-6: pads l = 1.5 mm apart at alpha = 30 deg, the moving pad
// at 4 m/s). The paper shows the pads only in a scheme; grist takes l as the
// clearance between the pads' cutting faces and alpha as the angle between
// their cutting edges (the rake of the moving pad's edge, so the cut runs
// along the edge as the pad comes down, as the edges of pads on two discs
// cross at an angle). The fixed pad's top face is the plane z = base.z for
// x <= base.x, its cutting edge along y; the moving pad's cutting face is the
// plane x = base.x + gap, its edge at height base.z + start_height + y tan
// alpha, coming down along -z.
void impactCutter(Rig& r) {
  const YamlReader& n = r.node;
  const Vec3 base = n.vec3("base", {0, 0, 0});
  const double gap = positive(n, "gap"), width = positive(n, "width"), len = positive(n, "length");
  const double thick = n.positive("thickness", len);
  const double h0 = positive(n, "start_height");
  const double parallel = 0;  // edges parallel unless raked
  const double alpha = angle(n, "angle", kPi / 2, true, "pi/2", &parallel, true);
  const double v = positive(n, "speed");
  const double rise = 0.5 * width * std::tan(alpha);  // edge height from its middle to its ends
  // Default stroke: until the highest point of the moving edge reaches the
  // fixed pad's top face, so the cut has passed the whole edge.
  const double stroke = n.positive("stroke", h0 + rise);
  const std::string st = stage(n, "cut_stage");

  const double hy = 0.5 * width;
  auto boxMesh = [](const Vec3 c[8]) {
    // c[0..3]: the bottom face, c[4..7]: the top face above them, in the same
    // order round the edge; the faces' normals point out of the box.
    MeshBuilder m;
    m.quad(c[0], c[3], c[2], c[1]);  // bottom
    m.quad(c[4], c[5], c[6], c[7]);  // top
    m.quad(c[0], c[1], c[5], c[4]);
    m.quad(c[1], c[2], c[6], c[5]);
    m.quad(c[2], c[3], c[7], c[6]);
    m.quad(c[3], c[0], c[4], c[7]);
    return m;
  };
  {
    const double x0 = base.x - len, x1 = base.x, z0 = base.z - thick, z1 = base.z;
    const Vec3 c[8] = {{x0, base.y - hy, z0}, {x1, base.y - hy, z0}, {x1, base.y + hy, z0}, {x0, base.y + hy, z0},
                       {x0, base.y - hy, z1}, {x1, base.y - hy, z1}, {x1, base.y + hy, z1}, {x0, base.y + hy, z1}};
    setMesh(r.add("fixed_pad", "mesh"), boxMesh(c));
  }
  {
    const double x0 = base.x + gap, x1 = x0 + len;
    const double zlo = base.z + h0 - rise, zhi = base.z + h0 + rise;  // edge heights at y - hy and y + hy
    const Vec3 c[8] = {{x0, base.y - hy, zlo},         {x1, base.y - hy, zlo},         {x1, base.y + hy, zhi},
                       {x0, base.y + hy, zhi},         {x0, base.y - hy, zlo + thick}, {x1, base.y - hy, zlo + thick},
                       {x1, base.y + hy, zhi + thick}, {x0, base.y + hy, zhi + thick}};
    Wall& p = r.add("moving_pad", "mesh");
    setMesh(p, boxMesh(c));
    const double t = travelTime(n, "speed", "stroke", stroke, v, "m");
    p.motion = translate({0, 0, -v}, t);
    p.motionStage = st;
    growBySweep(p, t);
  }
}

// Cylinder of a given volume for the bulk density, rho_B = (m2 - m1) / V
// (seed 001, eq. 3): height 4 V / (pi D^2), closed at the bottom.
void measuringCylinder(Rig& r) {
  const YamlReader& n = r.node;
  const double volume = positive(n, "volume"), d = positive(n, "diameter");
  const Vec3 base = n.vec3("base", {0, 0, 0});
  const double h = 4 * volume / (kPi * d * d);
  const Vec3 z{0, 0, 1};
  Wall& w = r.add("cylinder", "cylinder");
  // Thin shell: grains overflowing the rim slide down the outside.
  w.surfaces.push_back(CylinderSurface{base, z, 0.5 * d, h, kSideBoth});
  w.surfaces.push_back(DiscSurface{base, z, 0.5 * d, 0.0});
  w.boundsMin = w.boundsMax = base;
  growByCircle(w, base, z, 0.5 * d);
  growByCircle(w, base + h * z, z, 0.5 * d);
}

}  // namespace

const std::vector<std::string>& rigNames() {
  static const std::vector<std::string> names = {"lifted_cylinder", "wedge_hopper",  "conical_hopper",
                                                 "rotating_drum",   "tilting_plate", "piston_press",
                                                 "measuring_cylinder", "impact_cutter"};
  return names;
}

std::vector<Wall> expandRig(const YamlReader& node, const std::string& name) {
  node.requireMap("a rig description");
  const YamlReader type = node.child("type");
  if (type.asString() != "rig") type.fail("type: rig", fmt::format("'{}'", type.asString()));
  const std::string which = node.choice("rig", rigNames());
  Rig r{node, name, node.string("material"), {}};
  r.walls.reserve(8);  // a rig has at most 3 parts: references from add() stay valid
  if (which == "lifted_cylinder") liftedCylinder(r);
  else if (which == "wedge_hopper") wedgeHopper(r);
  else if (which == "conical_hopper") conicalHopper(r);
  else if (which == "rotating_drum") rotatingDrum(r);
  else if (which == "tilting_plate") tiltingPlate(r);
  else if (which == "piston_press") pistonPress(r);
  else if (which == "impact_cutter") impactCutter(r);
  else measuringCylinder(r);
  node.finish();
  return std::move(r.walls);
}

}  // namespace grist
