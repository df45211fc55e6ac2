// Test rigs (rigs.hpp): each rig expands into the expected walls (names,
// count, optional parts), with the geometry checked by hand (the hopper's
// orifice width at the outlet height and its slope angle from the mesh
// normals, the measuring cylinder's height from its volume, the drum's
// lifters, the tilting plate's pivot), the motions and stages they carry, and
// errors that name file, line and dotted key path. Also the scenario hook:
// materials resolved for every part, the motion stage checked against the
// stages, the did-you-mean for a misspelt type.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "grist/core/error.hpp"
#include "grist/geometry/mesh_contact.hpp"
#include "grist/geometry/rigs.hpp"
#include "grist/scenario/scenario.hpp"
#include "grist/io/yaml_reader.hpp"

using namespace grist;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kFile = "rigs.yaml";

// The walls of the rig under walls.<name> in `text`.
std::vector<Wall> expand(const std::string& text, const std::string& name) {
  const YamlReader root = YamlReader::fromString(text, kFile);
  return expandRig(root.child("walls").child(name), name);
}

std::vector<std::string> names(const std::vector<Wall>& ws) {
  std::vector<std::string> out;
  for (const auto& w : ws) out.push_back(w.name);
  return out;
}

const Wall& part(const std::vector<Wall>& ws, const std::string& name) {
  for (const auto& w : ws)
    if (w.name == name) return w;
  throw std::runtime_error("no wall " + name);
}

Vec3 triNormal(const TriangleMesh& m, std::size_t t) {
  const auto& tr = m.triangles[t];
  return normalized(cross(m.vertices[tr[1]] - m.vertices[tr[0]], m.vertices[tr[2]] - m.vertices[tr[0]]));
}

void expectNear(const Vec3& a, const Vec3& b, double tol, const std::string& what = {}) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t p = text.find(needle);
  EXPECT_NE(p, std::string::npos) << "test bug: no '" << needle << "'";
  EXPECT_EQ(text.find(needle, p + 1), std::string::npos) << "test bug: '" << needle << "' twice";
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
}

// expandRig(walls.<name>) must throw an Error at the line of `lineNeedle`,
// for `key`, whose message holds every fragment.
void expectError(const std::string& text, const std::string& name, const std::string& lineNeedle,
                 const std::string& key, const std::vector<std::string>& fragments) {
  try {
    expand(text, name);
    ADD_FAILURE() << "no error; expected one for '" << key << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().file, kFile) << what;
    EXPECT_EQ(e.where().line, lineOf(text, lineNeedle)) << what;
    EXPECT_EQ(e.where().key, key) << what;
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
  }
}

const std::string kLifted = R"(walls:
  tube:
    type: rig
    rig: lifted_cylinder
    material: steel
    diameter: 0.04
    height: 0.12
    base: [0.01, 0.02, 0.003]
    lift_speed: 0.001
    lift_stage: lift
)";

const std::string kWedge = R"(walls:
  hopper:
    type: rig
    rig: wedge_hopper
    material: plexiglas
    half_angle: 0.436332313
    depth: 0.021
    orifice_width: 0.015
    height: 0.1
    outlet_height: 0.068
    gate_stage: discharge
)";

const std::string kDrum = R"(walls:
  drum:
    type: rig
    rig: rotating_drum
    material: steel
    diameter: 0.14
    length: 0.04
    centre: [0, 0.02, 0]
    rpm: 20
    ramp: 0.5
    lifters: {count: 4, height: 0.01}
    rotate_stage: rotate
)";

const std::string kPlate = R"(walls:
  plate:
    type: rig
    rig: tilting_plate
    material: steel
    length: 0.1
    width: 0.05
    tilt_rate: 0.2
    max_angle: 0.5
    tilt_stage: tilt
)";

const std::string kPress = R"(walls:
  press:
    type: rig
    rig: piston_press
    material: steel
    plate_radius: 0.03
    piston_radius: 0.0195
    die_radius: 0.02
    piston_height: 0.06
    mass: 100
    max_speed: 0.005
    press_stage: press
)";

const std::string kCyl = R"(walls:
  cyl:
    type: rig
    rig: measuring_cylinder
    material: glass
    volume: 1.0e-4
    diameter: 0.05
)";

const std::string kCutter = R"(walls:
  cut:
    type: rig
    rig: impact_cutter
    material: steel
    base: [0.001, 0.002, 0.003]
    gap: 0.0015
    angle: 0.5235987756
    width: 0.012
    length: 0.01
    thickness: 0.004
    start_height: 0.008
    speed: 4
    cut_stage: cut
)";

// The text with the single line containing `from` replaced by `to` ("" removes it).
std::string edit(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t p = text.find(from);
  EXPECT_NE(p, std::string::npos) << "test bug: no '" << from << "'";
  std::string t = text;
  if (p != std::string::npos) t.replace(p, from.size(), to);
  return t;
}

}  // namespace

// ------------------------------------------------------------------ lifted cylinder

TEST(Rigs, LiftedCylinderPartsAndLift) {
  const auto ws = expand(kLifted, "tube");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"tube.side", "tube.plate"}));
  const Wall& side = part(ws, "tube.side");
  EXPECT_EQ(side.materialName, "steel");
  ASSERT_EQ(side.surfaces.size(), 1u);
  const auto& c = std::get<CylinderSurface>(side.surfaces[0]);
  EXPECT_DOUBLE_EQ(c.radius, 0.02);
  EXPECT_DOUBLE_EQ(c.length, 0.12);
  EXPECT_EQ(c.side, kSideBoth);
  expectNear(c.base, {0.01, 0.02, 0.003}, 0);
  expectNear(c.axis, {0, 0, 1}, 0);
  // Lifted at 1 mm/s from its stage, by the tube height (default lift_distance), then at rest.
  EXPECT_EQ(side.motionStage, "lift");
  expectNear(side.motion.pose(10.0).translation, {0, 0, 0.010}, 1e-15);
  expectNear(side.motion.velocity(10.0).linear, {0, 0, 0.001}, 1e-15);
  expectNear(side.motion.pose(500.0).translation, {0, 0, 0.12}, 1e-12);
  EXPECT_FALSE(side.motion.moving(500.0));
  EXPECT_NEAR(side.boundsMax.z, 0.003 + 0.24, 1e-12);  // covers the lifted tube

  const Wall& plate = part(ws, "tube.plate");
  const auto& d = std::get<DiscSurface>(plate.surfaces[0]);
  EXPECT_DOUBLE_EQ(d.radius, 0.12);  // 3 x diameter
  expectNear(d.centre, {0.01, 0.02, 0.003}, 0);
  EXPECT_TRUE(plate.motion.isStatic());
  EXPECT_FALSE(plate.driven.has_value());
}

TEST(Rigs, LiftedCylinderWithoutPlate) {
  const auto ws = expand(edit(kLifted, "    lift_stage: lift\n", "    lift_distance: 0.05\n    plate: false\n"), "tube");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"tube.side"}));
  EXPECT_EQ(ws[0].motionStage, "");
  expectNear(ws[0].motion.pose(1000.0).translation, {0, 0, 0.05}, 1e-12);
}

// ------------------------------------------------------------------ wedge hopper

TEST(Rigs, WedgeHopperGeometry) {
  const auto ws = expand(kWedge, "hopper");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"hopper.body", "hopper.gate", "hopper.floor"}));
  const Wall& body = part(ws, "hopper.body");
  ASSERT_TRUE(body.mesh);
  const TriangleMesh& m = *body.mesh;
  EXPECT_EQ(m.triangles.size(), 8u);
  EXPECT_EQ(m.vertices.size(), 8u);  // corners shared between slopes and faces

  // Orifice: the vertices at the outlet height span x = +-7.5 mm and y = 0..21 mm.
  double xlo = 1, xhi = -1, ylo = 1, yhi = -1;
  int atOutlet = 0;
  for (const auto& v : m.vertices)
    if (std::abs(v.z - 0.068) < 1e-12) {
      ++atOutlet;
      xlo = std::min(xlo, v.x), xhi = std::max(xhi, v.x), ylo = std::min(ylo, v.y), yhi = std::max(yhi, v.y);
    }
  EXPECT_EQ(atOutlet, 4);
  EXPECT_NEAR(xhi - xlo, 0.015, 1e-12);
  EXPECT_NEAR(0.5 * (xhi + xlo), 0.0, 1e-12);
  EXPECT_NEAR(yhi - ylo, 0.021, 1e-12);
  EXPECT_NEAR(body.boundsMax.z, 0.168, 1e-12);
  EXPECT_NEAR(body.boundsMax.x, 0.0075 + 0.1 * std::tan(0.436332313), 1e-12);

  // Slopes: a normal tilted from horizontal by the half angle, pointing into
  // the hopper; front and back faces: normals +-y, into the hopper.
  int slopes = 0, faces = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = triNormal(m, t);
    if (std::abs(n.y) > 0.5) {
      ++faces;
      const double yc = m.vertices[m.triangles[t][0]].y;
      EXPECT_NEAR(n.y, yc < 0.01 ? 1.0 : -1.0, 1e-12);
    } else {
      ++slopes;
      EXPECT_NEAR(n.y, 0, 1e-12);
      EXPECT_NEAR(std::atan2(n.z, std::abs(n.x)), 25 * kPi / 180, 1e-9);
      const Vec3 centroid = (m.vertices[m.triangles[t][0]] + m.vertices[m.triangles[t][1]] +
                             m.vertices[m.triangles[t][2]]) / 3.0;
      EXPECT_LT(n.x * centroid.x, 0) << "slope normal must point towards the axis";
    }
  }
  EXPECT_EQ(slopes, 4);
  EXPECT_EQ(faces, 4);

  // The orifice is open: from its centre the mesh is half the width away.
  MeshIndex index(m, 0.01);
  std::vector<MeshHit> hits;
  index.query({0, 0.0105, 0.068}, 0.02, hits);
  double closest = 1;
  for (const auto& h : hits) closest = std::min(closest, h.distance);
  EXPECT_NEAR(closest, 0.0075, 1e-12);

  // Gate: covers the orifice at the outlet height, slides -x by 2 w from its stage.
  const Wall& gate = part(ws, "hopper.gate");
  ASSERT_TRUE(gate.mesh);
  EXPECT_EQ(gate.motionStage, "discharge");
  for (const auto& v : gate.mesh->vertices) EXPECT_DOUBLE_EQ(v.z, 0.068);
  EXPECT_LE(gate.boundsMin.x, -0.0075);
  expectNear(gate.motion.velocity(0.0).linear, {-0.5, 0, 0}, 1e-15);
  expectNear(gate.motion.pose(10.0).translation, {-0.03, 0, 0}, 1e-12);
  double gxMax = -1;
  for (const auto& v : gate.mesh->vertices) gxMax = std::max(gxMax, gate.motion.pose(10.0).apply(v).x);
  EXPECT_LT(gxMax, -0.0075) << "the open gate must clear the orifice";

  const Wall& floor = part(ws, "hopper.floor");
  const auto& d = std::get<DiscSurface>(floor.surfaces[0]);
  expectNear(d.centre, {0, 0.0105, 0}, 1e-15);
  EXPECT_NEAR(d.radius, 0.168, 1e-12);  // default: outlet_height + height
}

TEST(Rigs, WedgeHopperWithoutGateAndFloor) {
  const auto ws = expand(edit(kWedge, "    gate_stage: discharge\n", "    gate: false\n    floor: false\n"), "hopper");
  EXPECT_EQ(names(ws), (std::vector<std::string>{"hopper.body"}));
}

TEST(Rigs, ConicalHopper) {
  const std::string text = R"(walls:
  funnel:
    type: rig
    rig: conical_hopper
    material: steel
    outlet_diameter: 0.012
    top_diameter: 0.06
    height: 0.04
    outlet_height: 0.05
    gate_stage: drain
)";
  const auto ws = expand(text, "funnel");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"funnel.cone", "funnel.gate", "funnel.floor"}));
  const auto& k = std::get<ConeSurface>(part(ws, "funnel.cone").surfaces[0]);
  EXPECT_DOUBLE_EQ(k.radiusBase, 0.006);
  EXPECT_DOUBLE_EQ(k.radiusTop, 0.03);
  EXPECT_DOUBLE_EQ(k.length, 0.04);
  EXPECT_EQ(k.side, kSideBoth);
  expectNear(k.base, {0, 0, 0.05}, 0);
  const Wall& gate = part(ws, "funnel.gate");
  EXPECT_DOUBLE_EQ(std::get<DiscSurface>(gate.surfaces[0]).radius, 0.012);
  expectNear(gate.motion.pose(10.0).translation, {-0.024, 0, 0}, 1e-12);

  // The same cone from its half angle.
  const double alpha = std::atan(0.024 / 0.04);
  const auto ws2 = expand(edit(text, "top_diameter: 0.06", fmt::format("half_angle: {}", alpha)), "funnel");
  EXPECT_NEAR(std::get<ConeSurface>(ws2[0].surfaces[0]).radiusTop, 0.03, 1e-12);
}

// ------------------------------------------------------------------ rotating drum

TEST(Rigs, RotatingDrum) {
  const auto ws = expand(kDrum, "drum");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"drum.shell", "drum.ends", "drum.lifters"}));
  const auto& c = std::get<CylinderSurface>(part(ws, "drum.shell").surfaces[0]);
  EXPECT_DOUBLE_EQ(c.radius, 0.07);
  EXPECT_DOUBLE_EQ(c.length, 0.04);
  EXPECT_EQ(c.side, kSideInside);
  expectNear(c.base, {0, 0, 0}, 1e-15);
  expectNear(c.axis, {0, 1, 0}, 0);
  const Wall& ends = part(ws, "drum.ends");
  ASSERT_EQ(ends.surfaces.size(), 2u);
  expectNear(std::get<DiscSurface>(ends.surfaces[1]).centre, {0, 0.04, 0}, 1e-15);

  const Wall& lifters = part(ws, "drum.lifters");
  ASSERT_TRUE(lifters.mesh);
  EXPECT_EQ(lifters.mesh->triangles.size(), 8u);
  // Every vertex at radius R or R - h from the axis; lifter 0 straight down.
  for (const auto& v : lifters.mesh->vertices) {
    const double rho = std::hypot(v.x, v.z);
    EXPECT_TRUE(std::abs(rho - 0.07) < 1e-12 || std::abs(rho - 0.06) < 1e-12) << rho;
  }
  expectNear(lifters.mesh->vertices[0], {0, 0, -0.07}, 1e-15);

  // All parts turn together: 20 rpm about y through the centre after the ramp.
  for (const auto& w : ws) {
    EXPECT_EQ(w.motionStage, "rotate");
    const WallVelocity v = w.motion.velocity(1.0);
    expectNear(v.angular, {0, 20 * 2 * kPi / 60, 0}, 1e-12, w.name);
    expectNear(v.point, {0, 0.02, 0}, 1e-15, w.name);
    expectNear(w.motion.velocity(0.25).angular, {0, 10 * 2 * kPi / 60, 0}, 1e-12, w.name);  // half way up the ramp
  }
}

TEST(Rigs, RotatingDrumPlain) {
  const auto ws = expand(edit(kDrum, "    lifters: {count: 4, height: 0.01}\n", "    end_walls: false\n"), "drum");
  EXPECT_EQ(names(ws), (std::vector<std::string>{"drum.shell"}));
}

// ------------------------------------------------------------------ tilting plate

TEST(Rigs, TiltingPlateAboutItsEdge) {
  const auto ws = expand(kPlate, "plate");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"plate.plate"}));
  const Wall& p = ws[0];
  ASSERT_TRUE(p.mesh);
  ASSERT_EQ(p.mesh->triangles.size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) expectNear(triNormal(*p.mesh, t), {0, 0, 1}, 1e-15);
  EXPECT_NEAR(p.boundsMax.x - p.boundsMin.x, 0.1, 1e-12);
  EXPECT_NEAR(p.boundsMax.y - p.boundsMin.y, 0.05, 1e-12);
  EXPECT_EQ(p.motionStage, "tilt");
  // After 1 s at 0.2 rad/s: the pivot edge (x = +0.05) stays, the far edge rises.
  const WallPose at1 = p.motion.pose(1.0);
  expectNear(at1.apply({0.05, 0.02, 0}), {0.05, 0.02, 0}, 1e-15);
  expectNear(at1.apply({-0.05, 0, 0}), {0.05 - 0.1 * std::cos(0.2), 0, 0.1 * std::sin(0.2)}, 1e-14);
  // Stops at max_angle (0.5 rad, after 2.5 s).
  expectNear(p.motion.pose(100.0).apply({-0.05, 0, 0}), {0.05 - 0.1 * std::cos(0.5), 0, 0.1 * std::sin(0.5)}, 1e-14);
  EXPECT_FALSE(p.motion.moving(3.0));
  EXPECT_NEAR(p.boundsMax.z, 0.1 * std::sin(0.5), 1e-12);  // the domain covers the tilted plate

  // About its centre: the centre stays put.
  const auto wc = expand(edit(kPlate, "    tilt_stage: tilt\n", "    pivot: centre\n"), "plate");
  expectNear(wc[0].motion.pose(1.0).apply({0, 0, 0}), {0, 0, 0}, 1e-15);
  expectNear(wc[0].motion.pose(1.0).apply({-0.05, 0, 0}), {-0.05 * std::cos(0.2), 0, 0.05 * std::sin(0.2)}, 1e-14);
}

// ------------------------------------------------------------------ piston press

TEST(Rigs, PistonPressForceDriven) {
  const auto ws = expand(kPress, "press");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"press.plate", "press.piston", "press.die"}));
  const Wall& piston = part(ws, "press.piston");
  ASSERT_TRUE(piston.driven.has_value());
  EXPECT_TRUE(piston.motion.isStatic());
  expectNear(piston.driven->axis, {0, 0, -1}, 0);
  EXPECT_DOUBLE_EQ(piston.driven->mass, 100);
  EXPECT_DOUBLE_EQ(piston.driven->maxSpeed, 0.005);
  EXPECT_DOUBLE_EQ(piston.driven->externalForce, 0);
  EXPECT_TRUE(piston.driven->gravity);
  EXPECT_EQ(piston.motionStage, "press");
  const auto& d = std::get<DiscSurface>(piston.surfaces[0]);
  expectNear(d.centre, {0, 0, 0.06}, 0);
  EXPECT_DOUBLE_EQ(d.radius, 0.0195);
  EXPECT_DOUBLE_EQ(std::get<DiscSurface>(part(ws, "press.plate").surfaces[0]).radius, 0.03);
  const auto& die = std::get<CylinderSurface>(part(ws, "press.die").surfaces[0]);
  EXPECT_DOUBLE_EQ(die.radius, 0.02);
  EXPECT_DOUBLE_EQ(die.length, 0.06);
}

TEST(Rigs, PistonPressSpeedDriven) {
  std::string text = edit(kPress, "    mass: 100\n    max_speed: 0.005\n", "    speed: 0.005\n    stroke: 0.02\n");
  text = edit(text, "    die_radius: 0.02\n", "");
  const auto ws = expand(text, "press");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"press.plate", "press.piston"}));
  const Wall& piston = part(ws, "press.piston");
  EXPECT_FALSE(piston.driven.has_value());
  expectNear(piston.motion.velocity(1.0).linear, {0, 0, -0.005}, 1e-15);
  expectNear(piston.motion.pose(100.0).translation, {0, 0, -0.02}, 1e-12);  // stops after the stroke
}

// ------------------------------------------------------------------ impact cutter

// The fixed pad: a box whose top face is z = base.z for x <= base.x (its
// cutting edge along y at x = base.x); the moving pad: a box whose cutting
// face is the plane x = base.x + gap and whose lower edge there rises with y
// at tan(angle) through base.z + start_height at y = base.y; it comes down
// at `speed` for (start_height + width/2 tan(angle)) / speed by default.
TEST(Rigs, ImpactCutterPadsAndCut) {
  const auto ws = expand(kCutter, "cut");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"cut.fixed_pad", "cut.moving_pad"}));
  const Wall& fixedPad = part(ws, "cut.fixed_pad");
  const Wall& moving = part(ws, "cut.moving_pad");
  ASSERT_TRUE(fixedPad.mesh && moving.mesh);
  EXPECT_EQ(fixedPad.mesh->triangles.size(), 12u);
  EXPECT_EQ(moving.mesh->vertices.size(), 8u);
  EXPECT_TRUE(fixedPad.motion.isStatic());
  EXPECT_NEAR(fixedPad.boundsMax.x, 0.001, 1e-15);
  EXPECT_NEAR(fixedPad.boundsMin.x, 0.001 - 0.01, 1e-15);
  EXPECT_NEAR(fixedPad.boundsMax.z, 0.003, 1e-15);
  EXPECT_NEAR(fixedPad.boundsMin.z, 0.003 - 0.004, 1e-15);
  EXPECT_NEAR(fixedPad.boundsMax.y - fixedPad.boundsMin.y, 0.012, 1e-15);
  const double rise = 0.006 * std::tan(kPi / 6);
  int onEdge = 0;
  for (const Vec3& v : moving.mesh->vertices) {
    EXPECT_GE(v.x, 0.0025 - 1e-15);  // nothing of the moving pad inside the gap
    if (std::abs(v.x - 0.0025) > 1e-15) continue;
    const double edge = 0.003 + 0.008 + (v.y - 0.002) * std::tan(kPi / 6);  // the raked edge
    if (std::abs(v.z - edge) < 1e-12) ++onEdge;
    else EXPECT_NEAR(v.z, edge + 0.004, 1e-12);  // the top of the cutting face
  }
  EXPECT_EQ(onEdge, 2);  // both ends of the cutting edge
  EXPECT_EQ(moving.motionStage, "cut");
  expectNear(moving.motion.velocity(1e-4).linear, {0, 0, -4}, 1e-15);
  const double stroke = 0.008 + rise;  // the default: the edge's top end reaches the fixed pad's top face
  expectNear(moving.motion.pose(1.0).translation, {0, 0, -stroke}, 1e-12);
  EXPECT_FALSE(moving.motion.moving(1.01 * stroke / 4));
  EXPECT_NEAR(moving.boundsMin.z, 0.003 + 0.008 - rise - stroke, 1e-12);  // the domain covers the cut

  // A given stroke; parallel edges (angle 0, the default).
  const auto wp = expand(edit(edit(kCutter, "    angle: 0.5235987756\n", ""), "    speed: 4\n", "    speed: 4\n    stroke: 0.009\n"), "cut");
  expectNear(part(wp, "cut.moving_pad").motion.pose(1.0).translation, {0, 0, -0.009}, 1e-12);
  for (const Vec3& v : part(wp, "cut.moving_pad").mesh->vertices) {
    if (std::abs(v.x - 0.0025) < 1e-15) {
      EXPECT_TRUE(std::abs(v.z - 0.011) < 1e-12 || std::abs(v.z - 0.015) < 1e-12) << v.z;
    }
  }
}

// ------------------------------------------------------------------ measuring cylinder

TEST(Rigs, MeasuringCylinderHeightFromVolume) {
  const auto ws = expand(kCyl, "cyl");
  ASSERT_EQ(names(ws), (std::vector<std::string>{"cyl.cylinder"}));
  ASSERT_EQ(ws[0].surfaces.size(), 2u);
  const auto& c = std::get<CylinderSurface>(ws[0].surfaces[0]);
  EXPECT_NEAR(c.length, 4 * 1.0e-4 / (kPi * 0.05 * 0.05), 1e-15);  // 50.93 mm
  EXPECT_NEAR(kPi * c.radius * c.radius * c.length, 1.0e-4, 1e-18);
  EXPECT_EQ(c.side, kSideBoth);
  const auto& b = std::get<DiscSurface>(ws[0].surfaces[1]);  // the bottom; the top is open
  expectNear(b.centre, {0, 0, 0}, 0);
  EXPECT_DOUBLE_EQ(b.radius, 0.025);
  EXPECT_TRUE(ws[0].motion.isStatic());
}

// ------------------------------------------------------------------ errors

TEST(RigErrors, MissingKeyNamesItsPath) {
  const std::string text = edit(kLifted, "    diameter: 0.04\n", "");
  expectError(text, "tube", "  tube:", "walls.tube.diameter", {"the required key 'diameter'", "missing"});
}

TEST(RigErrors, MisspeltKeyGetsDidYouMean) {
  expectError(edit(kLifted, "lift_speed", "lift_sped"), "tube", "lift_sped", "walls.tube.lift_sped",
              {"did you mean 'lift_speed'?"});
  expectError(edit(kDrum, "    rotate_stage: rotate\n", "    rotate_stage: rotate\n    lifter_count: 3\n"), "drum",
              "lifter_count", "walls.drum.lifter_count", {"unknown key 'lifter_count'"});
}

TEST(RigErrors, UnknownRigGetsDidYouMean) {
  expectError(edit(kWedge, "rig: wedge_hopper", "rig: wedge_hoper"), "hopper", "wedge_hoper", "walls.hopper.rig",
              {"wedge_hopper", "did you mean 'wedge_hopper'?"});
}

TEST(RigErrors, AnglesAreRadians) {
  expectError(edit(kWedge, "half_angle: 0.436332313", "half_angle: 25"), "hopper", "half_angle",
              "walls.hopper.half_angle", {"radians", "found 25", "25 degrees is 0.436332 rad"});
  expectError(edit(kPlate, "max_angle: 0.5", "max_angle: 2"), "plate", "max_angle", "walls.plate.max_angle",
              {"(0, pi/2]"});
}

TEST(RigErrors, ImpactCutterAngle) {
  expectError(edit(kCutter, "angle: 0.5235987756", "angle: 30"), "cut", "angle", "walls.cut.angle",
              {"[0, pi/2)", "found 30", "30 degrees is 0.523599 rad"});
  expectError(edit(kCutter, "angle: 0.5235987756", "angle: -0.1"), "cut", "angle", "walls.cut.angle", {"[0, pi/2)"});
  expectError(edit(kCutter, "    gap: 0.0015\n", ""), "cut", "  cut:", "walls.cut.gap", {"the required key 'gap'", "missing"});
}

TEST(RigErrors, NonPositiveLength) {
  expectError(edit(kWedge, "orifice_width: 0.015", "orifice_width: -0.015"), "hopper", "orifice_width",
              "walls.hopper.orifice_width", {"a positive number", "-0.015"});
}

TEST(RigErrors, GateNeedsAStage) {
  expectError(edit(kWedge, "    gate_stage: discharge\n", ""), "hopper", "  hopper:", "walls.hopper.gate_stage",
              {"the stage at whose start the gate opens", "gate: false"});
  expectError(edit(kWedge, "gate_stage: discharge", "gate_stag: discharge"), "hopper", "gate_stag",
              "walls.hopper.gate_stag", {"did you mean 'gate_stage'?"});
  expectError(edit(kWedge, "    gate_stage: discharge\n", "    gate: false\n    gate_speed: 1\n"), "hopper",
              "gate_speed", "walls.hopper.gate_speed", {"with gate: false"});
}

TEST(RigErrors, KeysOfPartsSwitchedOff) {
  expectError(edit(kLifted, "    lift_stage: lift\n", "    plate: false\n    plate_radius: 0.1\n"), "tube",
              "plate_radius", "walls.tube.plate_radius", {"with plate: false"});
}

TEST(RigErrors, PistonModes) {
  expectError(edit(kPress, "    mass: 100\n", "    mass: 100\n    speed: 0.005\n"), "press", "  press:", "walls.press",
              {"exactly one of: speed, mass", "several"});
  expectError(edit(kPress, "    mass: 100\n    max_speed: 0.005\n", "    speed: 0.005\n    max_speed: 0.005\n"),
              "press", "max_speed", "walls.press.max_speed", {"speed-driven"});
  expectError(edit(kPress, "die_radius: 0.02", "die_radius: 0.01"), "press", "die_radius", "walls.press.die_radius",
              {"from piston_radius (0.0195) to plate_radius (0.03)"});
}

TEST(RigErrors, NestedLifterKey) {
  expectError(edit(kDrum, "height: 0.01}", "height: 0.08}"), "drum", "lifters", "walls.drum.lifters.height",
              {"below the drum radius (0.07)"});
}

TEST(RigErrors, TiltAxisMustBeHorizontal) {
  expectError(edit(kPlate, "    tilt_stage: tilt\n", "    tilt_axis: [0, 1, 1]\n"), "plate", "tilt_axis",
              "walls.plate.tilt_axis", {"horizontal"});
}

// ------------------------------------------------------------------ the scenario hook

namespace {

const std::string kScenario = R"(simulation: {name: rig-test, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  grain: {density: 1250, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
  plexiglas: {density: 1180, youngs_modulus: 3.2e9, poisson_ratio: 0.35}
  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
interactions:
  - {between: [grain, grain], restitution: 0.5, static_friction: 0.4}
  - {between: [grain, plexiglas], restitution: 0.5, static_friction: 0.2}
  - {between: [grain, steel], restitution: 0.5, static_friction: 0.3}
particles:
  bead: {material: grain, shape: sphere, diameter: 3.0e-3}
walls:
  hopper: {type: rig, rig: wedge_hopper, material: plexiglas, half_angle: 0.4363, depth: 0.021, orifice_width: 0.015, height: 0.1, outlet_height: 0.068, gate_stage: discharge}
  lid: {type: plane, point: [0, 0, 0.3], normal: [0, 0, -1], material: steel}
insert:
  - {particles: bead, count: 10, region: {type: box, min: [-0.02, 0.002, 0.12], max: [0.02, 0.019, 0.16]}}
stages:
  - {name: fill, duration: 0.1}
  - {name: discharge, duration: 0.1}
)";

void expectScenarioError(const std::string& text, const std::string& lineNeedle, const std::string& key,
                         const std::vector<std::string>& fragments) {
  try {
    parseScenario(text, kFile);
    ADD_FAILURE() << "no error; expected one for '" << key << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().line, lineOf(text, lineNeedle)) << what;
    EXPECT_EQ(e.where().key, key) << what;
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
  }
}

}  // namespace

TEST(RigScenario, PartsAreWallsWithMaterials) {
  const Scenario s = parseScenario(kScenario, kFile);
  ASSERT_EQ(s.walls.size(), 4u);
  EXPECT_EQ(s.walls[0].name, "hopper.body");
  EXPECT_EQ(s.walls[1].name, "hopper.gate");
  EXPECT_EQ(s.walls[2].name, "hopper.floor");
  EXPECT_EQ(s.walls[3].name, "lid");
  for (int w = 0; w < 3; ++w) EXPECT_EQ(s.materials[static_cast<std::size_t>(s.walls[w].material)].name, "plexiglas");
  EXPECT_EQ(s.materials[static_cast<std::size_t>(s.walls[3].material)].name, "steel");
}

TEST(RigScenario, StageMustExist) {
  expectScenarioError(edit(kScenario, "gate_stage: discharge", "gate_stage: dischage"), "hopper:",
                      "walls.hopper.gate_stage", {"'fill', 'discharge'", "'dischage'", "did you mean 'discharge'?"});
  // An ordinary wall's motion_stage too.
  expectScenarioError(
      edit(kScenario, "normal: [0, 0, -1], material: steel}",
           "normal: [0, 0, -1], material: steel, motion: {type: translate, velocity: [0, 0, -0.1]}, motion_stage: fil}"),
      "lid:", "walls.lid.motion_stage", {"did you mean 'fill'?"});
}

TEST(RigScenario, MissingInteractionNamesTheRigEntry) {
  const std::string text = edit(kScenario, "  - {between: [grain, plexiglas], restitution: 0.5, static_friction: 0.2}\n", "");
  expectScenarioError(text, "hopper:", "walls.hopper.material", {"wall material 'plexiglas'"});
}

TEST(RigScenario, MisspeltTypeSuggestsRig) {
  expectScenarioError(edit(kScenario, "{type: rig, rig:", "{type: rigg, rig:"), "hopper:", "walls.hopper.type",
                      {"did you mean 'rig'?"});
}
