// restitution: a drop or impact test. Each followed grain's velocity along
// the impact normal n (default: against gravity) is taken at the last step
// before its contact force appears (v_in) and at the first step after it is
// gone (v_out); e = -v_out.n / v_in.n per impact (seed 001 eq. 7; seed 000
// Sec. 2.3). From the heights: the grain's centre rises h2 above the level
// at which it first touched, after falling h1 onto it, and e = sqrt(h2/h1)
// (seed 001 eq. 10), which holds without air drag and spin.
#include <fmt/format.h>

#include <cmath>

#include "grist/measure/grains.hpp"
#include "grist/measure/measurement_types.hpp"

namespace grist {

namespace {

struct Track {
  std::int64_t id = 0;
  bool touching = false;
  Vec3 lastFree;               ///< velocity at the last step without contact
  double release = 0;          ///< height along n when the run began (or apex before the first impact)
  double touch = NAN;          ///< height along n at the first contact
  double apex = NAN;           ///< highest point after the first impact, before the second
  int impacts = 0;
};

class Restitution final : public Measurement {
 public:
  Restitution(const MeasureSpec& s, const Simulation& sim) : Measurement(s) {
    const Vec3 g = sim.scenario().gravity;
    n_ = s.normal ? *s.normal : (norm(g) > 0 ? -g / norm(g) : Vec3{0, 0, 1});
  }
  bool recorder() const override { return true; }

  void begin(const Simulation& sim) override {
    const Grains g(sim);
    if (spec().particleIds.empty())
      for (std::size_t k = 0; k < g.size(); ++k) tracks_.push_back(startTrack(g, k));
    else
      for (const long long k : g.indicesOf(spec().particleIds))
        if (k >= 0) tracks_.push_back(startTrack(g, static_cast<std::size_t>(k)));
  }

  void afterStep(const Simulation& sim, MeasureFiles&) override {
    const Grains g(sim);
    // Followed grains inserted after the start join when they appear.
    if (tracks_.size() < spec().particleIds.size()) {
      const std::vector<long long> at = g.indicesOf(spec().particleIds);
      for (std::size_t n = 0; n < at.size(); ++n) {
        bool known = false;
        for (const auto& t : tracks_) known = known || t.id == spec().particleIds[n];
        if (!known && at[n] >= 0) tracks_.push_back(startTrack(g, static_cast<std::size_t>(at[n])));
      }
    }
    std::vector<std::int64_t> ids(tracks_.size());
    for (std::size_t n = 0; n < tracks_.size(); ++n) ids[n] = tracks_[n].id;
    const std::vector<long long> at = g.indicesOf(ids);
    for (std::size_t n = 0; n < tracks_.size(); ++n) {
      Track& t = tracks_[n];
      const long long k = at[n];
      if (k < 0) continue;  // left the domain
      const auto i = static_cast<std::size_t>(k);
      const double h = dot(g.position(i), n_);
      // Contact: a contact force above a millionth of the grain's weight.
      const double weight = g.mass(i) * std::max(norm(sim.scenario().gravity), 1e-30);
      const bool touching = norm(g.contactForce(i)) > 1e-6 * weight;
      if (touching && !t.touching) {
        pendingIn_.push_back({t.id, sim.time(), dot(t.lastFree, n_)});
        if (t.impacts == 0) t.touch = h;
        ++t.impacts;
      }
      if (!touching && t.touching) {
        // The rebound of this grain's open impact.
        for (auto it = pendingIn_.begin(); it != pendingIn_.end(); ++it)
          if (it->id == t.id) {
            const double vOut = dot(g.velocity(i), n_);
            impacts_.push_back({it->time, it->vIn, vOut});
            pendingIn_.erase(it);
            break;
          }
      }
      if (!touching) {
        t.lastFree = g.velocity(i);
        if (t.impacts == 0) t.release = std::max(t.release, h);
        if (t.impacts == 1) t.apex = std::isnan(t.apex) ? h : std::max(t.apex, h);
      }
      t.touching = touching;
    }
  }

  nlohmann::json evaluate(const Simulation&, MeasureFiles&) const override {
    nlohmann::json r = {{"unit", "-"}, {"normal", {n_.x, n_.y, n_.z}}};
    nlohmann::json list = nlohmann::json::array();
    double sum = 0;
    int count = 0;
    for (const auto& m : impacts_) {
      if (!(m.vIn < 0)) continue;  // not an approach along -n (a grain pushed sideways)
      const double e = -m.vOut / m.vIn;
      list.push_back({{"time", m.time}, {"v_in", m.vIn}, {"v_out", m.vOut}, {"e", e}});
      sum += e;
      ++count;
    }
    r["impacts"] = list;
    if (count == 0) r.update(nothingMeasured("no impact of a followed grain was recorded"));
    else r["value"] = sum / count;
    // Heights of the first followed grain that bounced.
    r["from_heights"] = nullptr;
    r["from_heights_reason"] = "no followed grain rose again after a first impact";
    for (const auto& t : tracks_) {
      if (t.impacts < 1 || std::isnan(t.touch) || std::isnan(t.apex)) continue;
      const double h1 = t.release - t.touch, h2 = t.apex - t.touch;
      if (!(h1 > 0)) continue;
      r["h1"] = h1;
      r["h2"] = h2;
      r["from_heights"] = std::sqrt(std::max(h2, 0.0) / h1);
      r.erase("from_heights_reason");
      break;
    }
    return r;
  }

  nlohmann::json state() const override {
    nlohmann::json tr = nlohmann::json::array(), imp = nlohmann::json::array(), pend = nlohmann::json::array();
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    for (const auto& t : tracks_)
      tr.push_back({t.id, t.touching, t.lastFree.x, t.lastFree.y, t.lastFree.z, t.release, num(t.touch),
                    num(t.apex), t.impacts});
    for (const auto& m : impacts_) imp.push_back({m.time, m.vIn, m.vOut});
    for (const auto& p : pendingIn_) pend.push_back({p.id, p.time, p.vIn});
    return {{"tracks", tr}, {"impacts", imp}, {"pending", pend}};
  }
  void restore(const nlohmann::json& j) override {
    auto num = [](const nlohmann::json& v) { return v.is_null() ? NAN : v.get<double>(); };
    tracks_.clear();
    for (const auto& a : j.at("tracks"))
      tracks_.push_back({a.at(0).get<std::int64_t>(), a.at(1).get<bool>(),
                         Vec3{a.at(2).get<double>(), a.at(3).get<double>(), a.at(4).get<double>()},
                         a.at(5).get<double>(), num(a.at(6)), num(a.at(7)), a.at(8).get<int>()});
    impacts_.clear();
    for (const auto& a : j.at("impacts"))
      impacts_.push_back({a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()});
    pendingIn_.clear();
    for (const auto& a : j.at("pending"))
      pendingIn_.push_back({a.at(0).get<std::int64_t>(), a.at(1).get<double>(), a.at(2).get<double>()});
  }

 private:
  Track startTrack(const Grains& g, std::size_t k) const {
    Track t;
    t.id = g.id(k);
    t.lastFree = g.velocity(k);
    t.release = dot(g.position(k), n_);
    return t;
  }
  struct Impact {
    double time, vIn, vOut;
  };
  struct Pending {
    std::int64_t id;
    double time, vIn;
  };
  Vec3 n_;
  std::vector<Track> tracks_;
  std::vector<Impact> impacts_;
  std::vector<Pending> pendingIn_;
};

}  // namespace

std::unique_ptr<Measurement> makeRestitution(const MeasureSpec& s, const Simulation& sim) {
  return std::make_unique<Restitution>(s, sim);
}

}  // namespace grist
