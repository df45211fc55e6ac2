#include "grist/geometry/motion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace grist {

namespace {

constexpr double kPi = 3.14159265358979323846;


using Kind = WallMotion::Kind;
using Component = WallMotion::Component;

// ---------------------------------------------------------------- parsing

void parseStartStop(const YamlReader& node, Component& c) {
  c.start = node.nonNegative("start", 0.0);
  if (node.has("stop")) {
    const YamlReader s = node.child("stop");
    const double stop = s.asNumber();
    if (!(stop > c.start))
      s.fail(fmt::format("a stop time after start ({} s)", c.start), fmt::format("{}", stop));
    c.stop = stop;
  }
}

void parseTable(const YamlReader& node, Component& c) {
  const YamlReader times = node.child("times");
  const std::vector<YamlReader> ti = times.items();
  if (ti.size() < 2) times.fail("a list of at least 2 times", YamlReader::describe(times.node()));
  for (std::size_t i = 0; i < ti.size(); ++i) {
    const double t = ti[i].asNumber();
    if (i == 0 && t < 0) ti[i].fail("times >= 0 (measured from the motion's start)", fmt::format("{}", t));
    if (i > 0 && !(t > c.times.back()))
      ti[i].fail("strictly increasing times", fmt::format("{} after {}", t, c.times.back()));
    c.times.push_back(t);
  }
  const std::string which = node.exactlyOne({"positions", "velocities"});
  c.kind = which == "positions" ? Kind::TablePositions : Kind::TableVelocities;
  const YamlReader vals = node.child(which);
  const std::vector<YamlReader> vi = vals.items();
  if (vi.size() != ti.size())
    vals.fail(fmt::format("one [x, y, z] per time ({} of them)", ti.size()), YamlReader::describe(vals.node()));
  for (const auto& v : vi) c.values.push_back(v.asVec3());
  if (c.kind == Kind::TableVelocities) {
    // Exact integral of the piecewise-linear velocity at each knot.
    c.cumulative.assign(c.times.size(), Vec3{});
    for (std::size_t i = 1; i < c.times.size(); ++i)
      c.cumulative[i] = c.cumulative[i - 1] + 0.5 * (c.times[i] - c.times[i - 1]) * (c.values[i - 1] + c.values[i]);
  }
}

Component parseOne(const YamlReader& node) {
  node.requireMap("a motion (a mapping with a 'type')");
  Component c;
  const std::string type = node.choice("type", {"translate", "rotate", "oscillate", "table", "conveyor"});
  if (type == "translate") {
    c.kind = Kind::Translate;
    c.vector = node.vec3("velocity");
  } else if (type == "rotate") {
    c.kind = Kind::Rotate;
    c.vector = node.direction("axis");
    c.point = node.vec3("point");
    const bool rpm = node.has("rpm"), rad = node.has("angular_velocity");
    if (rpm && rad) {
      // Point at whichever of the two comes second in the file.
      const std::string second =
          node.locationOf("rpm").line > node.locationOf("angular_velocity").line ? "rpm" : "angular_velocity";
      node.failKey(second, "exactly one of rpm or angular_velocity", "both");
    }
    if (!rpm && !rad) {
      // A misspelt speed key ('rpn') is reported as the typo it is.
      node.finish({"ramp", "start", "stop"});
      node.fail("a speed: exactly one of rpm or angular_velocity", "neither");
    }
    c.speed = rpm ? node.number("rpm") * 2 * kPi / 60 : node.number("angular_velocity");
    c.ramp = node.nonNegative("ramp", 0.0);
  } else if (type == "oscillate") {
    c.kind = Kind::Oscillate;
    c.amplitude = node.positive("amplitude");
    c.omega = 2 * kPi * node.positive("frequency");
    c.vector = node.direction("direction");
    c.phase = node.number("phase", 0.0);
  } else if (type == "table") {
    parseTable(node, c);
  } else {
    c.kind = Kind::Conveyor;
    c.vector = node.vec3("velocity");
  }
  parseStartStop(node, c);
  node.finish();
  return c;
}

// ------------------------------------------------------------- evaluation

// One motion at time t: its rigid map z -> R z + d and its spatial velocity
// field u(y) = lin + w x (y - p) (y in the frame it maps into).
struct Local {
  Quat R;
  Vec3 d;
  Vec3 lin, w, p;
};

// Index i of the table segment [t_i, t_{i+1}) holding tau (times.size() >= 2,
// t_0 <= tau < t_last).
std::size_t segment(const std::vector<double>& times, double tau) {
  const auto it = std::upper_bound(times.begin(), times.end(), tau);
  return static_cast<std::size_t>(it - times.begin()) - 1;
}

Local evaluate(const Component& c, double t) {
  const bool active = t >= c.start && t < c.stop;
  const double tau = std::clamp(t, c.start, c.stop) - c.start;
  Local L;
  switch (c.kind) {
    case Kind::Translate:
      L.d = tau * c.vector;
      if (active) L.lin = c.vector;
      break;
    case Kind::Rotate: {
      double angle, rate;
      if (tau < c.ramp) {
        angle = 0.5 * c.speed * tau * tau / c.ramp;
        rate = c.speed * tau / c.ramp;
      } else {
        angle = c.speed * (tau - 0.5 * c.ramp);
        rate = c.speed;
      }
      L.R = Quat::fromAxisAngle(c.vector, angle);
      L.d = c.point - L.R.rotate(c.point);  // the axis point stays put
      L.p = c.point;
      if (active) L.w = rate * c.vector;
      break;
    }
    case Kind::Oscillate: {
      const double arg = c.omega * tau + c.phase;
      L.d = c.amplitude * (std::sin(arg) - std::sin(c.phase)) * c.vector;
      if (active) L.lin = c.amplitude * c.omega * std::cos(arg) * c.vector;
      break;
    }
    case Kind::TablePositions: {
      const auto& ts = c.times;
      if (tau <= ts.front()) {
        L.d = c.values.front();
      } else if (tau >= ts.back()) {
        L.d = c.values.back();
      } else {
        const std::size_t i = segment(ts, tau);
        const double h = ts[i + 1] - ts[i];
        const Vec3 slope = (c.values[i + 1] - c.values[i]) / h;
        L.d = c.values[i] + (tau - ts[i]) * slope;
        if (active) L.lin = slope;
      }
      // At t_0 itself the first segment's velocity applies (right-continuous).
      if (active && tau == ts.front()) L.lin = (c.values[1] - c.values[0]) / (ts[1] - ts[0]);
      break;
    }
    case Kind::TableVelocities: {
      const auto& ts = c.times;
      if (tau < ts.front()) {
        // at rest, zero displacement
      } else if (tau >= ts.back()) {
        L.d = c.cumulative.back() + (tau - ts.back()) * c.values.back();
        if (active) L.lin = c.values.back();
      } else {
        const std::size_t i = segment(ts, tau);
        const double h = tau - ts[i];
        const Vec3 a = (c.values[i + 1] - c.values[i]) / (ts[i + 1] - ts[i]);
        L.d = c.cumulative[i] + h * c.values[i] + (0.5 * h * h) * a;
        if (active) L.lin = c.values[i] + h * a;
      }
      break;
    }
    case Kind::Conveyor:
      break;
  }
  return L;
}

// The composed pose and velocity field of the list at t, and the world
// position of the first rotate's pivot (or of the reference origin).
struct Composed {
  Quat R;
  Vec3 d;
  Vec3 a, omega;  ///< velocity field v(y) = a + omega x y
  Vec3 point;
  bool havePivot = false;
};

Composed compose(const std::vector<Component>& list, double t) {
  Composed C;
  for (const auto& c : list) {
    const Local L = evaluate(c, t);
    // New map M_i o M: R' = R_i R, d' = R_i d + d_i. New field (see
    // docs/motions.md): v'(y) = u_i(y) + R_i v(M_i^-1 y), which is
    //   a' = lin_i - w_i x p_i + R_i a - (R_i omega) x d_i,  omega' = w_i + R_i omega.
    const Vec3 Ra = L.R.rotate(C.a);
    const Vec3 Rw = L.R.rotate(C.omega);
    C.a = L.lin - cross(L.w, L.p) + Ra - cross(Rw, L.d);
    C.omega = L.w + Rw;
    C.R = L.R * C.R;
    C.d = L.R.rotate(C.d) + L.d;
    if (C.havePivot) {
      C.point = L.R.rotate(C.point) + L.d;
    } else if (c.kind == Kind::Rotate) {
      C.point = c.point;
      C.havePivot = true;
    }
  }
  if (!C.havePivot) C.point = C.d;
  return C;
}

}  // namespace

WallMotion WallMotion::none() { return WallMotion{}; }

WallMotion WallMotion::parse(const YamlReader& node) {
  std::vector<YamlReader> items;
  if (node.isSequence()) {
    items = node.items();
    if (items.empty()) node.fail("a motion mapping or a non-empty list of them", "an empty list");
  } else if (node.isMap()) {
    items.push_back(node);
  } else {
    node.fail("a motion mapping (with a 'type') or a list of them", YamlReader::describe(node.node()));
  }
  WallMotion m;
  for (const auto& it : items) {
    Component c = parseOne(it);
    if (c.kind == Kind::Conveyor) {
      m.conveyors_.push_back(std::move(c));
    } else {
      m.components_.push_back(std::move(c));
    }
  }
  if (!m.conveyors_.empty() && !m.components_.empty()) {
    // A conveyor is a belt on a wall that stays put; refuse the mix rather
    // than guess in which frame the belt velocity was meant.
    for (const auto& it : items)
      if (it.string("type") == "conveyor")
        it.failKey("type", "a conveyor on a static wall (no translate, rotate, oscillate or table with it)",
                   "a conveyor listed with a moving wall's motions");
  }
  return m;
}

WallPose WallMotion::pose(double t) const {
  const Composed C = compose(components_, t);
  return {C.R.normalized(), C.d};
}

WallVelocity WallMotion::velocity(double t) const {
  const Composed C = compose(components_, t);
  return {C.a + cross(C.omega, C.point), C.omega, C.point};
}

bool WallMotion::moving(double t) const {
  const WallVelocity v = velocity(t);
  return norm2(v.linear) > 0 || norm2(v.angular) > 0;
}

Vec3 WallMotion::axis(double t) const {
  std::size_t rotations = 0, which = 0;
  for (std::size_t i = 0; i < components_.size(); ++i)
    if (components_[i].kind == Kind::Rotate) { ++rotations; which = i; }
  if (rotations == 1) {
    Vec3 a = components_[which].vector;
    for (std::size_t i = which + 1; i < components_.size(); ++i) a = evaluate(components_[i], t).R.rotate(a);
    return normalized(a);
  }
  return normalized(velocity(t).angular);
}

Vec3 WallMotion::surfaceVelocity(double t) const {
  Vec3 v;
  for (const auto& c : conveyors_)
    if (t >= c.start && t < c.stop) v += c.vector;
  return v;
}

Vec3 WallMotion::surfaceVelocity() const {
  Vec3 v;
  for (const auto& c : conveyors_) v += c.vector;
  return v;
}

WallMotion WallMotion::shifted(double t0) const {
  WallMotion m = *this;
  for (auto* list : {&m.components_, &m.conveyors_})
    for (auto& c : *list) {
      c.start += t0;
      c.stop += t0;
    }
  return m;
}

}  // namespace grist
