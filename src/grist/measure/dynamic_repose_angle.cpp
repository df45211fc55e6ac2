// dynamic_repose_angle: the rotating drum's flowing-layer angle (seed 000
// Sec. 3.4). Every `interval` inside the window, the free surface of a slab
// about the drum's mid-plane is fitted with a line (analysis/
// drum_surface.hpp); the result is the mean and spread of the frames'
// angles. The window starts by default halfway through the planned run, when
// a drum started from rest has long reached its steady flow (a few tenths
// of a revolution), and ends with the run.
#include <fmt/format.h>

#include <cmath>

#include "grist/analysis/drum_surface.hpp"
#include "grist/measure/measurement_types.hpp"
#include "grist/scenario/plausibility.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {

class DynamicReposeAngle final : public Measurement {
 public:
  DynamicReposeAngle(const MeasureSpec& s, const Simulation& sim) : Measurement(s) {
    interval_ = s.interval > 0 ? s.interval : 0.05;
    start_ = s.windowStart >= 0 ? s.windowStart : 0.5 * plannedDuration(sim.scenario());
    end_ = s.windowEnd >= 0 ? s.windowEnd : std::numeric_limits<double>::infinity();
    drum_ = s.drumWall.empty() ? -1 : measuredWall(sim.scenario(), s.drumWall);
  }
  bool recorder() const override { return true; }

  void afterStep(const Simulation& sim, MeasureFiles& files) override {
    const double t = sim.time() + 0.5 * sim.dt();
    if (t < start_ || sim.time() > end_ + 0.5 * sim.dt()) return;
    if (t < start_ + static_cast<double>(frames_) * interval_) return;
    ++frames_;
    const SurfaceAngle a = frame(sim);
    if (!a.found) return;
    angles_.push_back(a.angle);
    files.appendRow(spec().name, {"time", "angle", "r2"}, {sim.time(), a.angle, a.fit.r2});
  }

  nlohmann::json evaluate(const Simulation& sim, MeasureFiles& files) const override {
    nlohmann::json r = {{"unit", "deg"},
                        {"window", {start_, std::isfinite(end_) ? end_ : sim.time()}},
                        {"frames", angles_.size()},
                        {"series", "measurements/" + spec().name + ".csv"}};
    if (angles_.empty()) {
      r.update(nothingMeasured(sim.time() < start_
                                   ? fmt::format("the run ended at {} s, before the window's start at {} s",
                                                 sim.time(), start_)
                                   : "no frame in the window had a free surface to fit"));
    } else {
      double m = 0, v = 0;
      for (double a : angles_) m += a;
      m /= static_cast<double>(angles_.size());
      for (double a : angles_) v += (a - m) * (a - m);
      r["value"] = m;
      r["std"] = angles_.size() > 1 ? std::sqrt(v / static_cast<double>(angles_.size() - 1)) : 0.0;
    }
    // The surface now, with its fit: the picture of the last frame.
    const SurfaceAngle a = frame(sim);
    if (a.found) r["last_fit"] = {{"slope", a.fit.slope}, {"intercept", a.fit.intercept}, {"angle", a.angle}};
    if (files.enabled()) {
      std::string csv = "x,z,fitted\n";
      for (const auto& p : a.profile) csv += fmt::format("{},{},{}\n", p.r, p.z, p.fitted ? 1 : 0);
      files.writeFile(spec().name + "_profile.csv", csv);
      r["profile"] = "measurements/" + spec().name + "_profile.csv";
    }
    return r;
  }

  nlohmann::json state() const override { return {{"frames", frames_}, {"angles", angles_}}; }
  void restore(const nlohmann::json& j) override {
    frames_ = j.at("frames").get<long long>();
    angles_ = j.at("angles").get<std::vector<double>>();
  }

 private:
  SurfaceAngle frame(const Simulation& sim) const {
    DrumSurfaceOptions o;
    if (drum_ >= 0) {
      // The cylinder's axis, in the wall's current pose.
      const auto& c = std::get<CylinderSurface>(sim.scenario().walls[drum_].surfaces.front());
      const WallState& ws = sim.wallState(drum_);
      o.axisPoint = ws.moving ? ws.pose.apply(c.base) : c.base;
      o.axisDirection = ws.moving ? ws.pose.applyToDirection(c.axis) : c.axis;
    } else {
      o.axisPoint = *spec().axisPoint;
      o.axisDirection = spec().axisDirection;
    }
    o.slab = spec().slab;
    o.binWidth = spec().binWidth;
    if (spec().lowerFraction >= 0) o.lowerFraction = spec().lowerFraction, o.upperFraction = spec().upperFraction;
    return drumSurfaceAngle(sim.particles(), sim.scenario().gravity, o);
  }

  double interval_ = 0.05, start_ = 0, end_ = 0;
  int drum_ = -1;
  long long frames_ = 0;
  std::vector<double> angles_;
};

}  // namespace

std::unique_ptr<Measurement> makeDynamicReposeAngle(const MeasureSpec& s, const Simulation& sim) {
  return std::make_unique<DynamicReposeAngle>(s, sim);
}

}  // namespace grist
