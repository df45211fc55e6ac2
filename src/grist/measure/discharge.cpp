// discharge: the mass that has left a bin through its outlet, against time.
// "Inside" is the upstream side of the outflow plane (or the region); the
// discharged mass is the inside mass when the outlet opened minus the inside
// mass now, so grains removed at the domain's edge count as discharged. The
// mean mass-flow rate is taken between the times at which given fractions
// of the finally discharged mass have left (the steady part, away from the
// start-up and the last grains); the discharge time runs from the opening
// until no more than `remaining_fraction` of the initial mass is left
// (seed 004 Sec. 3: "from the opening of the orifice until the last particle
// left in the hopper").
#include <fmt/format.h>

#include <cmath>

#include "grist/measure/grains.hpp"
#include "grist/measure/measurement_types.hpp"

namespace grist {

namespace {

class Discharge final : public Measurement {
 public:
  Discharge(const MeasureSpec& s, const Simulation& sim) : Measurement(s) {
    // Sampling: the given interval, else 1 ms (fine against a discharge of
    // tenths of seconds or more; the rate is interpolated between samples).
    interval_ = s.interval > 0 ? s.interval : 1e-3;
    opensAt_ = s.fromStage.empty() ? s.at : s.fromStage;
    (void)sim;
  }
  bool recorder() const override { return true; }

  void begin(const Simulation& sim) override {
    if (opensAt_.empty()) open(sim);
  }
  void stageBegun(const Simulation& sim, const std::string& stage) override {
    if (!opened_ && stage == opensAt_) open(sim);
  }
  void afterStep(const Simulation& sim, MeasureFiles& files) override {
    if (!opened_) return;
    const double t = sim.time();
    if (t + 0.5 * sim.dt() < start_ + static_cast<double>(time_.size()) * interval_) return;
    record(sim, files);
  }

  nlohmann::json evaluate(const Simulation& sim, MeasureFiles&) const override {
    if (!opened_) return nothingMeasured("the outlet never opened (stage '" + opensAt_ + "' did not begin)");
    const double left = insideMass(sim);
    const double discharged = initial_ - left;
    nlohmann::json r = {{"unit", "kg/s"},
                        {"stage_start", start_},
                        {"initial_mass", initial_},
                        {"mass_discharged", discharged},
                        {"mass_left", left},
                        {"fractions", {spec().lowerMassFraction, spec().upperMassFraction}},
                        {"remaining_fraction", spec().remainingFraction},
                        {"series", "measurements/" + spec().name + ".csv"}};
    if (initial_ <= 0) {
      r.update(nothingMeasured("no mass inside when the outlet opened"));
      return r;
    }
    // Times at which the discharged mass first reached a level (linear between samples).
    auto reach = [&](double level) -> double {
      for (std::size_t k = 1; k < mass_.size(); ++k)
        if (mass_[k] >= level) {
          const double m0 = mass_[k - 1], m1 = mass_[k];
          const double f = m1 > m0 ? (level - m0) / (m1 - m0) : 1.0;
          return time_[k - 1] + f * (time_[k] - time_[k - 1]);
        }
      return -1;
    };
    const double total = mass_.empty() ? 0.0 : mass_.back();
    const double tLo = reach(spec().lowerMassFraction * total), tHi = reach(spec().upperMassFraction * total);
    if (total <= 0 || tLo < 0 || tHi <= tLo) {
      r.update(nothingMeasured("no grain has left yet"));
    } else {
      r["value"] = (spec().upperMassFraction - spec().lowerMassFraction) * total / (tHi - tLo);
      r["window"] = {tLo, tHi};
    }
    const double tEnd = reach((1 - spec().remainingFraction) * initial_);
    if (tEnd >= 0) r["discharge_time"] = tEnd - start_;
    else {
      r["discharge_time"] = nullptr;
      r["discharge_time_reason"] = fmt::format("more than {} of the initial mass is still inside",
                                               spec().remainingFraction);
    }
    return r;
  }

  nlohmann::json state() const override {
    return {{"opened", opened_}, {"start", start_}, {"initial", initial_}, {"time", time_}, {"mass", mass_}};
  }
  void restore(const nlohmann::json& j) override {
    opened_ = j.at("opened").get<bool>();
    start_ = j.at("start").get<double>();
    initial_ = j.at("initial").get<double>();
    time_ = j.at("time").get<std::vector<double>>();
    mass_ = j.at("mass").get<std::vector<double>>();
    if (time_.size() != mass_.size()) throw nlohmann::json::out_of_range::create(401, "mass", nullptr);
  }

 private:
  bool inside(const Vec3& x) const {
    if (spec().region) return spec().region->contains(x);
    return dot(x - *spec().planePoint, *spec().planeNormal) < 0;
  }
  double insideMass(const Simulation& sim) const {
    const Grains g(sim);
    double m = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (inside(g.position(k))) m += g.mass(k);
    return m;
  }
  void open(const Simulation& sim) {
    opened_ = true;
    start_ = sim.time();
    initial_ = insideMass(sim);
  }
  void record(const Simulation& sim, MeasureFiles& files) {
    const double m = initial_ - insideMass(sim);
    time_.push_back(sim.time());
    mass_.push_back(m);
    files.appendRow(spec().name, {"time", "mass_discharged"}, {sim.time(), m});
  }

  double interval_ = 1e-3;
  std::string opensAt_;
  bool opened_ = false;
  double start_ = 0, initial_ = 0;
  std::vector<double> time_, mass_;
};

}  // namespace

std::unique_ptr<Measurement> makeDischarge(const MeasureSpec& s, const Simulation& sim) {
  return std::make_unique<Discharge>(s, sim);
}

}  // namespace grist
