// sliding_angle: the inclined-plane test (seed 000 Sec. 2.2, eq. 1). A plate
// tilts slowly under grains at rest; the tilt is the plate's rotation from
// its reference pose. Sliding starts when the followed grains' mass centre,
// seen in the plate's frame, has moved `displacement_threshold` from where
// it sat when the plate began to move (default 5 % of the largest sphere diameter:
// well above the elastic creep of the tangential spring, mu F_n / k_t, and
// reached within a few tenths of a degree of the onset at a tilt rate of a
// few degrees per second). A free grain rolls: rolling starts when the
// grains' mean rotation relative to the plate exceeds `rotation_threshold`
// rad. mu_s = tan(sliding angle) (eq. 1); a glued group of grains (one
// multi-sphere body) measures sliding only.
#include <fmt/format.h>

#include <cmath>

#include "grist/core/constants.hpp"
#include "grist/measure/grains.hpp"
#include "grist/measure/measurement_types.hpp"

namespace grist {

namespace {


/// Rotation angle of a pose from the reference (rad, 0..pi).
double tiltOf(const WallPose& p) {
  return 2 * std::acos(std::min(1.0, std::abs(p.rotation.w)));
}

class SlidingAngle final : public Measurement {
 public:
  SlidingAngle(const MeasureSpec& s, const Simulation& sim) : Measurement(s), wall_(measuredWall(sim.scenario(), s.wall)) {
    double size = 0;
    for (const auto& t : sim.scenario().templates) size = std::max(size, t.maxElementDiameter());
    threshold_ = s.displacementThreshold > 0 ? s.displacementThreshold : 0.05 * size;
    interval_ = s.interval > 0 ? s.interval : 0.01;
  }
  bool recorder() const override { return true; }

  void afterStep(const Simulation& sim, MeasureFiles& files) override {
    const WallState& ws = sim.wallState(wall_);
    const Grains g(sim);
    const Vec3 c = ws.pose.applyInverse(centre(g));
    const double tilt = tiltOf(ws.pose) * 180 / kPi;
    // The grains' place on the plate is taken while it is still level (a
    // settling stage before the tilt moves them without sliding).
    if (!started_ || tilt == 0) {
      started_ = true;
      start_ = c;
      rotation_ = 0;
    }
    // Rolling relative to the plate: integrate |omega - omega_plate|.
    double rate = 0;
    int n = 0;
    forEach(g, [&](std::size_t k) {
      rate += norm(g.omega(k) - ws.velocity.angular);
      ++n;
    });
    if (n > 0) rotation_ += sim.dt() * rate / n;
    const double disp = norm(c - start_);
    if (slide_ < 0 && disp > threshold_) slide_ = tilt, slideTime_ = sim.time();
    if (roll_ < 0 && rotation_ > spec().rotationThreshold) roll_ = tilt, rollTime_ = sim.time();
    if (sim.time() + 0.5 * sim.dt() >= static_cast<double>(samples_) * interval_) {
      ++samples_;
      files.appendRow(spec().name, {"time", "tilt", "displacement", "rotation"}, {sim.time(), tilt, disp, rotation_});
    }
  }

  nlohmann::json evaluate(const Simulation& sim, MeasureFiles&) const override {
    nlohmann::json r = {{"unit", "deg"},
                        {"displacement_threshold", threshold_},
                        {"rotation_threshold", spec().rotationThreshold},
                        {"final_tilt", tiltOf(sim.wallState(wall_).pose) * 180 / kPi},
                        {"series", "measurements/" + spec().name + ".csv"}};
    if (slide_ >= 0) {
      r["value"] = slide_;
      r["time_of_sliding"] = slideTime_;
      r["friction_coefficient"] = std::tan(slide_ * kPi / 180);  // seed 000 eq. (1)
    } else {
      r.update(nothingMeasured(fmt::format("the grains did not move {} m on the plate up to a tilt of {:.2f} deg",
                                           threshold_, r["final_tilt"].get<double>())));
    }
    if (roll_ >= 0) r["rolling_angle"] = roll_, r["time_of_rolling"] = rollTime_;
    else r["rolling_angle"] = nullptr;
    return r;
  }

  nlohmann::json state() const override {
    return {{"started", started_}, {"start", {start_.x, start_.y, start_.z}}, {"rotation", rotation_},
            {"slide", slide_},     {"roll", roll_},  {"slide_time", slideTime_}, {"roll_time", rollTime_},
            {"samples", samples_}};
  }
  void restore(const nlohmann::json& j) override {
    started_ = j.at("started").get<bool>();
    const auto s = j.at("start").get<std::vector<double>>();
    if (s.size() != 3) throw nlohmann::json::out_of_range::create(401, "start", nullptr);
    start_ = {s[0], s[1], s[2]};
    rotation_ = j.at("rotation").get<double>();
    slide_ = j.at("slide").get<double>();
    roll_ = j.at("roll").get<double>();
    slideTime_ = j.at("slide_time").get<double>();
    rollTime_ = j.at("roll_time").get<double>();
    samples_ = j.at("samples").get<long long>();
  }

 private:
  template <class F>
  void forEach(const Grains& g, F&& f) const {
    if (spec().particleIds.empty()) {
      for (std::size_t k = 0; k < g.size(); ++k) f(k);
      return;
    }
    for (const long long k : g.indicesOf(spec().particleIds))
      if (k >= 0) f(static_cast<std::size_t>(k));
  }
  Vec3 centre(const Grains& g) const {
    Vec3 c;
    double m = 0;
    forEach(g, [&](std::size_t k) {
      c += g.position(k) * g.mass(k);
      m += g.mass(k);
    });
    return m > 0 ? c / m : c;
  }

  int wall_;
  double threshold_ = 0, interval_ = 0.01;
  bool started_ = false;
  Vec3 start_;
  double rotation_ = 0, slide_ = -1, roll_ = -1, slideTime_ = 0, rollTime_ = 0;
  long long samples_ = 0;
};

}  // namespace

std::unique_ptr<Measurement> makeSlidingAngle(const MeasureSpec& s, const Simulation& sim) {
  return std::make_unique<SlidingAngle>(s, sim);
}

}  // namespace grist
