// force_displacement: a compression test (seed 000 Sec. 2.4, ASAE S368.4).
// A moving wall's resisting force F = -F_wall . u along its direction of
// motion u, against its travel d since contact. The work W = integral F dd
// is summed every step (trapezoids), so it is exact to the time step; the
// curve keeps a point whenever the travel has advanced by 1e-4 of the
// largest sphere diameter or the force has changed by 2 % of its peak.
// Contact begins where F first exceeds `contact_force` (default 1e-3 of the
// peak). Rupture is the running peak before the first drop of the force
// below (1 - drop_fraction) x that peak; the rupture energy is W from
// contact to rupture (seed 000 eq. 5), per unit mass of the followed grains
// (eq. 6). Without a drop, the energy is that up to the end of the curve.
// With `load_cell`, F is the force the grains put on that wall along u,
// F = F_cell . u: the lab reads the force on the fixed pad or plate (seed
// 002's strain gauge under the fixed carriage), which differs from the
// moving wall's by the grains' inertia in a fast test.
#include <fmt/format.h>

#include <cmath>

#include "grist/analysis/rupture_point.hpp"
#include "grist/measure/grains.hpp"
#include "grist/measure/measurement_types.hpp"

namespace grist {

namespace {

class ForceDisplacement final : public Measurement {
 public:
  ForceDisplacement(const MeasureSpec& s, const Simulation& sim) : Measurement(s) {
    wall_ = measuredWall(sim.scenario(), s.wall);  // checkMeasureReferences found it
    const auto& walls = sim.scenario().walls;
    if (!s.loadCell.empty())
      for (std::size_t k = 0; k < walls.size(); ++k)
        if (walls[k].name == s.loadCell) cell_ = static_cast<int>(k);
    double d = 0;
    for (const auto& t : sim.scenario().templates) d = std::max(d, t.maxElementDiameter());
    resolution_ = 1e-4 * d;
  }
  bool recorder() const override { return true; }

  void afterStep(const Simulation& sim, MeasureFiles&) override {
    const WallState& ws = sim.wallState(wall_);
    const Wall& wall = sim.scenario().walls[wall_];
    // Direction of motion: a driven wall's axis; else its current velocity's (kept while it stands).
    if (wall.driven) u_ = wall.driven->axis;
    else if (norm(ws.velocity.linear) > 0) u_ = ws.velocity.linear / norm(ws.velocity.linear);
    const double travel = sim.wallTravel(wall_);
    const double f = cell_ >= 0 ? dot(sim.wallState(cell_).force, u_) : -dot(ws.force, u_);
    // The grains' mass as the press first finds them: a grain that breaks
    // (breakage:) is gone by the end, its energy per mass still its own.
    if (!(mass_ > 0)) mass_ = mass(sim);
    if (started_) work_ += 0.5 * (f + lastForce_) * (travel - lastTravel_);
    started_ = true;
    lastForce_ = f;
    lastTravel_ = travel;
    peak_ = std::max(peak_, f);
    const bool far = d_.empty() || std::abs(travel - d_.back()) >= resolution_ ||
                     std::abs(f - f_.back()) >= 0.02 * peak_;
    if (far) add(travel, f);
  }

  nlohmann::json evaluate(const Simulation& sim, MeasureFiles& files) const override {
    std::vector<double> d = d_, f = f_, w = w_;
    if (started_ && (d.empty() || d.back() != lastTravel_)) d.push_back(lastTravel_), f.push_back(lastForce_), w.push_back(work_);
    nlohmann::json r = {{"unit", "N"}, {"wall", spec().wall}, {"curve", "measurements/" + spec().name + "_curve.csv"}};
    if (cell_ >= 0) r["load_cell"] = spec().loadCell;
    const double threshold = spec().contactForce > 0 ? spec().contactForce : 1e-3 * peak_;
    std::size_t c = 0;
    while (c < f.size() && !(f[c] > threshold)) ++c;
    if (c == f.size() || !(peak_ > 0)) {
      r.update(nothingMeasured("the wall never pressed on a grain"));
      r["rupture"] = nullptr;
      return r;
    }
    // Contact: where the force crosses the threshold (linear between points).
    double d0 = d[c], w0 = w[c];
    if (c > 0 && f[c] != f[c - 1]) {
      const double a = (threshold - f[c - 1]) / (f[c] - f[c - 1]);
      d0 = d[c - 1] + a * (d[c] - d[c - 1]);
      w0 = w[c - 1] + a * (w[c] - w[c - 1]);
    }
    const std::size_t rupture = rupturePoint(f, c, spec().dropFraction);
    std::size_t maxAt = c;
    for (std::size_t k = c; k < f.size(); ++k)
      if (f[k] > f[maxAt]) maxAt = k;
    r["value"] = f[maxAt];
    r["peak_displacement"] = std::abs(d[maxAt] - d0);
    r["contact_travel"] = d0;
    double energy;
    if (rupture < f.size()) {
      r["rupture"] = {{"force", f[rupture]}, {"displacement", std::abs(d[rupture] - d0)}};
      energy = w[rupture] - w0;
    } else {
      r["rupture"] = nullptr;
      r["rupture_reason"] = fmt::format("the force never fell below {} of its peak", 1 - spec().dropFraction);
      energy = w.back() - w0;
    }
    r["energy"] = energy;
    const double m = mass_ > 0 ? mass_ : mass(sim);
    if (m > 0) r["energy_per_mass"] = energy / m;
    r["mass"] = m;
    if (files.enabled()) {
      std::string csv = "displacement,force,work\n";
      for (std::size_t k = 0; k < f.size(); ++k)
        csv += fmt::format("{},{},{}\n", d[k] - d0, f[k], w[k] - w0);
      files.writeFile(spec().name + "_curve.csv", csv);
    }
    return r;
  }

  nlohmann::json state() const override {
    return {{"u", {u_.x, u_.y, u_.z}}, {"started", started_}, {"work", work_}, {"last_force", lastForce_},
            {"last_travel", lastTravel_}, {"peak", peak_}, {"d", d_}, {"f", f_}, {"w", w_}, {"mass", mass_}};
  }
  void restore(const nlohmann::json& j) override {
    const auto u = j.at("u").get<std::vector<double>>();
    if (u.size() != 3) throw nlohmann::json::out_of_range::create(401, "u", nullptr);
    u_ = {u[0], u[1], u[2]};
    started_ = j.at("started").get<bool>();
    work_ = j.at("work").get<double>();
    lastForce_ = j.at("last_force").get<double>();
    lastTravel_ = j.at("last_travel").get<double>();
    peak_ = j.at("peak").get<double>();
    mass_ = j.at("mass").get<double>();
    d_ = j.at("d").get<std::vector<double>>();
    f_ = j.at("f").get<std::vector<double>>();
    w_ = j.at("w").get<std::vector<double>>();
    if (d_.size() != f_.size() || d_.size() != w_.size()) throw nlohmann::json::out_of_range::create(401, "curve", nullptr);
  }

 private:
  void add(double d, double f) {
    d_.push_back(d);
    f_.push_back(f);
    w_.push_back(work_);
  }
  double mass(const Simulation& sim) const {
    const Grains g(sim);
    double m = 0;
    if (spec().particleIds.empty())
      for (std::size_t k = 0; k < g.size(); ++k) m += g.mass(k);
    else
      for (const long long k : g.indicesOf(spec().particleIds))
        if (k >= 0) m += g.mass(static_cast<std::size_t>(k));
    return m;
  }

  int wall_ = 0;
  int cell_ = -1;  ///< the load cell's wall index, -1 = the moving wall's own force
  double resolution_ = 0;
  Vec3 u_{0, 0, -1};
  bool started_ = false;
  double work_ = 0, lastForce_ = 0, lastTravel_ = 0, peak_ = 0, mass_ = 0;
  std::vector<double> d_, f_, w_;
};

}  // namespace

std::unique_ptr<Measurement> makeForceDisplacement(const MeasureSpec& s, const Simulation& sim) {
  return std::make_unique<ForceDisplacement>(s, sim);
}

}  // namespace grist
