#include "grist/geometry/wall.hpp"

#include <filesystem>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grist/core/constants.hpp"

namespace grist {

namespace {



// A required number >= 0 (positive() covers the strictly positive case).
double nonNegativeRequired(const YamlReader& node, const std::string& key) {
  const YamlReader c = node.child(key);
  const double v = c.asNumber();
  if (v < 0) c.fail("a number >= 0", fmt::format("{}", v));
  return v;
}

// Bounds of a circle of radius r centred at c in the plane normal to unit n:
// its half extent along coordinate axis i is r * sqrt(1 - n_i^2).
void growByCircle(Wall& w, const Vec3& c, const Vec3& n, double r) {
  const Vec3 h{r * std::sqrt(std::max(0.0, 1 - n.x * n.x)), r * std::sqrt(std::max(0.0, 1 - n.y * n.y)),
               r * std::sqrt(std::max(0.0, 1 - n.z * n.z))};
  w.boundsMin = cwiseMin(w.boundsMin, c - h);
  w.boundsMax = cwiseMax(w.boundsMax, c + h);
}

// Shared by cylinder and cone: side, caps, the lateral surface and bounds.
void parseAxisymmetric(const YamlReader& node, Wall& w, double rb, double rt, double length) {
  const Vec3 base = node.vec3("base", Vec3{0, 0, 0});
  const Vec3 zAxis{0, 0, 1};
  const Vec3 axis = node.direction("axis", zAxis);
  const bool inside = node.choice("side", {"inside", "outside"}, "inside") == "inside";
  const std::string caps = node.choice("caps", {"none", "bottom", "top", "both"}, "none");
  const int side = inside ? kSideInside : kSideOutside;
  const Vec3 top = base + length * axis;

  if (rb == rt)
    w.surfaces.push_back(CylinderSurface{base, axis, rb, length, side});
  else
    w.surfaces.push_back(ConeSurface{base, axis, rb, rt, length, side});
  // Cap normals point into the body for particles inside, out of it otherwise;
  // a zero-radius end has nothing to cap.
  const double sgn = inside ? 1.0 : -1.0;
  if ((caps == "bottom" || caps == "both") && rb > 0) w.surfaces.push_back(DiscSurface{base, sgn * axis, rb, 0.0});
  if ((caps == "top" || caps == "both") && rt > 0) w.surfaces.push_back(DiscSurface{top, -sgn * axis, rt, 0.0});

  w.boundsMin = w.boundsMax = base;
  growByCircle(w, base, axis, rb);
  growByCircle(w, top, axis, rt);
}

}  // namespace

Wall parseWall(const YamlReader& node, const std::string& name) {
  node.requireMap("a wall description");
  Wall w;
  w.name = name;
  // "rig" is listed for the did-you-mean; rigs are expanded by expandRig (rigs.hpp).
  w.type = node.choice("type", {"plane", "box", "cylinder", "cone", "disc", "mesh", "rig"});
  if (w.type == "rig") node.failKey("type", "a single wall type (a rig is expanded by expandRig)", "'rig'");
  w.materialName = node.string("material");
  if (auto m = node.optionalChild("motion")) w.motion = WallMotion::parse(*m);
  w.motionStage = node.string("motion_stage", "");
  if (auto d = node.optionalChild("driven")) {
    if (!w.motion.isStatic())
      d->fail("either a kinematic 'motion' or 'driven', not both", "both on this wall");
    Wall::Driven dr;
    dr.axis = d->direction("axis");
    dr.mass = d->positive("mass");
    dr.externalForce = d->number("force", 0.0);
    dr.gravity = d->boolean("gravity", true);
    dr.maxSpeed = d->nonNegative("max_speed", 0.0);
    if (d->has("target_force")) {
      dr.servo = true;
      dr.targetForce = d->number("target_force");
      dr.servoGain = d->positive("servo_gain");
      if (!(dr.maxSpeed > 0))
        d->failKey("max_speed", "a positive speed cap for a servo-controlled wall", "none");
    }
    d->finish();
    w.driven = dr;
  }

  if (w.type == "plane") {
    const Vec3 p = node.vec3("point");
    w.surfaces.push_back(PlaneSurface{p, node.direction("normal")});
    w.boundsMin = w.boundsMax = p;
  } else if (w.type == "box") {
    const Vec3 lo = node.vec3("min"), hi = node.vec3("max");
    for (int i = 0; i < 3; ++i)
      if (!(lo[i] < hi[i]))
        node.failKey("max", "max greater than min in every component",
                     fmt::format("min {} and max {} (component {} not increasing)", yamlList(lo), yamlList(hi), "xyz"[i]));
    // Particles live inside: each face's normal points into the box.
    for (int i = 0; i < 3; ++i) {
      Vec3 n;
      n[i] = 1;
      w.surfaces.push_back(PlaneSurface{lo, n});
      w.surfaces.push_back(PlaneSurface{hi, -n});
    }
    w.boundsMin = lo;
    w.boundsMax = hi;
  } else if (w.type == "cylinder") {
    const double r = node.positive("radius");
    parseAxisymmetric(node, w, r, r, node.positive("length"));
  } else if (w.type == "cone") {
    const double rb = nonNegativeRequired(node, "radius_base");
    const double rt = nonNegativeRequired(node, "radius_top");
    if (rb == 0 && rt == 0)
      node.failKey("radius_top", "radius_base or radius_top greater than 0", "both 0");
    parseAxisymmetric(node, w, rb, rt, node.positive("length"));
  } else if (w.type == "mesh") {
    const YamlReader f = node.child("file");
    std::filesystem::path file = f.asString();
    // Relative paths are relative to the scenario file.
    if (file.is_relative()) file = std::filesystem::path(node.file()).parent_path() / file;
    // Only a regular file: a device (/dev/zero) or a FIFO would be read
    // without end. STL errors are reported at this key of the scenario.
    std::error_code ec;
    const auto st = std::filesystem::status(file, ec);
    if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
      f.fail("a regular STL file", fmt::format("'{}', which is not a regular file", file.string()));
    const double scale = node.positive("scale", 1.0);
    TriangleMesh mesh;
    try {
      mesh = readStl(file.string(), scale);
    } catch (const Error& e) {
      throw Error(node.locationOf("file"), "a readable, valid STL file", e.what());
    }
    if (auto r = node.optionalChild("rotate")) {
      const Quat q = Quat::fromAxisAngle(r->direction("axis"), r->number("angle"));
      r->finish();
      for (auto& v : mesh.vertices) v = q.rotate(v);
    }
    const Vec3 shift = node.vec3("translate", {});
    for (auto& v : mesh.vertices) {
      v += shift;
      if (!isFinite(v))
        node.failKey("translate", "finite vertex coordinates after scale, rotate and translate",
                     fmt::format("a vertex at {}", yamlList(v)));
    }
    w.boundsMin = w.boundsMax = mesh.vertices.front();
    for (const auto& v : mesh.vertices) {
      w.boundsMin = cwiseMin(w.boundsMin, v);
      w.boundsMax = cwiseMax(w.boundsMax, v);
    }
    w.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
  } else {  // disc
    const Vec3 c = node.vec3("centre");
    const Vec3 n = node.direction("normal");
    const double r = node.positive("radius");
    const double ri = node.nonNegative("inner_radius", 0.0);
    if (!(ri < r))
      node.failKey("inner_radius", fmt::format("a number smaller than radius ({})", r), fmt::format("{}", ri));
    w.surfaces.push_back(DiscSurface{c, n, r, ri});
    w.boundsMin = w.boundsMax = c;
    growByCircle(w, c, n, r);
  }
  node.finish();
  return w;
}

namespace {

// Unit vectors u, v spanning the plane normal to unit n (right-handed with n).
void planeBasis(const Vec3& n, Vec3& u, Vec3& v) {
  u = anyPerpendicular(n);
  v = cross(n, u);
}

// Keep the part of convex polygon `poly` where sgn * (x_axis - bound) <= 0
// (Sutherland-Hodgman against one axis-aligned half-space).
std::vector<Vec3> clipPolygon(const std::vector<Vec3>& poly, int axis, double bound, double sgn) {
  std::vector<Vec3> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % n];
    const double da = sgn * (a[axis] - bound), db = sgn * (b[axis] - bound);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

void fan(const std::vector<Vec3>& poly, std::vector<Triangle>& out) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) out.push_back({poly[0], poly[i], poly[i + 1]});
}

void tessellatePlane(const PlaneSurface& s, Vec3 lo, Vec3 hi, std::vector<Triangle>& out) {
  // A degenerate region gives no extent to clip to; use a unit patch instead.
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) {
    lo = s.point - Vec3{0.5, 0.5, 0.5};
    hi = s.point + Vec3{0.5, 0.5, 0.5};
  }
  Vec3 u, v;
  planeBasis(s.normal, u, v);
  const Vec3 mid = 0.5 * (lo + hi);
  const Vec3 c = mid - dot(mid - s.point, s.normal) * s.normal;  // region centre projected on the plane
  const double diag = norm(hi - lo);
  // A square of half-size diag covers the plane's whole cross-section of the
  // region; clip it to the region (slightly enlarged so faces lying on the
  // region's boundary survive round-off).
  auto square = [&](double h) {
    return std::vector<Vec3>{c - h * u - h * v, c + h * u - h * v, c + h * u + h * v, c - h * u + h * v};
  };
  std::vector<Vec3> poly = square(diag);
  const double margin = 1e-9 * diag;
  for (int i = 0; i < 3 && poly.size() >= 3; ++i) {
    poly = clipPolygon(poly, i, lo[i] - margin, -1.0);
    poly = clipPolygon(poly, i, hi[i] + margin, 1.0);
  }
  // A plane that misses the region is still drawn, as a patch near it.
  if (poly.size() < 3) poly = square(0.5 * diag);
  fan(poly, out);
}

// Ring of `n` points of radius r around c in the plane with basis u, v.
std::vector<Vec3> ring(const Vec3& c, const Vec3& u, const Vec3& v, double r, int n) {
  std::vector<Vec3> pts(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    pts[static_cast<std::size_t>(i)] = c + (r * std::cos(a)) * u + (r * std::sin(a)) * v;
  }
  return pts;
}

// Band between two coaxial rings; a ring of radius 0 collapses to a point,
// so only the non-degenerate triangle of each quad is kept.
void band(const std::vector<Vec3>& p, double rp, const std::vector<Vec3>& q, double rq, std::vector<Triangle>& out) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (rp > 0) out.push_back({p[i], p[j], q[j]});
    if (rq > 0) out.push_back({p[i], q[j], q[i]});
  }
}

}  // namespace

std::vector<Triangle> tessellate(const Wall& w, const Vec3& domainMin, const Vec3& domainMax, int segments) {
  const int n = std::max(segments, 3);
  const bool box = w.type == "box";
  const Vec3 lo = box ? w.boundsMin : domainMin, hi = box ? w.boundsMax : domainMax;
  std::vector<Triangle> out;
  if (w.mesh) {
    for (const auto& t : w.mesh->triangles)
      out.push_back({w.mesh->vertices[t[0]], w.mesh->vertices[t[1]], w.mesh->vertices[t[2]]});
    return out;
  }
  for (const Surface& s : w.surfaces) {
    Vec3 u, v;
    if (const auto* p = std::get_if<PlaneSurface>(&s)) {
      tessellatePlane(*p, lo, hi, out);
    } else if (const auto* d = std::get_if<DiscSurface>(&s)) {
      planeBasis(d->normal, u, v);
      band(ring(d->centre, u, v, d->innerRadius, n), d->innerRadius, ring(d->centre, u, v, d->radius, n), d->radius,
           out);
    } else if (const auto* c = std::get_if<CylinderSurface>(&s)) {
      planeBasis(c->axis, u, v);
      const Vec3 top = c->base + c->length * c->axis;
      band(ring(c->base, u, v, c->radius, n), c->radius, ring(top, u, v, c->radius, n), c->radius, out);
    } else if (const auto* k = std::get_if<ConeSurface>(&s)) {
      planeBasis(k->axis, u, v);
      const Vec3 top = k->base + k->length * k->axis;
      band(ring(k->base, u, v, k->radiusBase, n), k->radiusBase, ring(top, u, v, k->radiusTop, n), k->radiusTop,
           out);
    }
  }
  return out;
}

}  // namespace grist
