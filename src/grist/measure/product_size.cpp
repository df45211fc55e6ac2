// `product_size`: what a comminution engineer reads off a grinding run
// (docs/measurements.md "product_size"): the product's cumulative passing at
// the sieves (the size of a particle is its volume-equivalent diameter; the
// fines below the smallest fragment kept pass every sieve), its mass-mean
// size, the dust fraction, t10 against a given feed size, the grinding
// degree (seed 002's lambda, feed over product mean size), the breakage
// events per size class with their specific energy, the machine's specific
// energy in kWh/t from its walls' work, and the PSD error of seed 001
// eq. (13) against a measured PSD.
#include <algorithm>
#include <cmath>

#include "grist/breakage/psd.hpp"
#include "grist/core/constants.hpp"
#include "grist/measure/measurement_types.hpp"
#include "grist/scenario/measure_spec.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {

/// Every particle present as (volume-equivalent diameter, mass), and the fines.
std::vector<SizedMass> product(const Simulation& sim) {
  const Scenario& s = sim.scenario();
  std::vector<SizedMass> items;
  auto add = [&](int templ, double mass) {
    const ParticleTemplate& t = s.templates[static_cast<std::size_t>(templ)];
    const double rho = t.density(s.materials[static_cast<std::size_t>(t.material)]);
    items.push_back({std::cbrt(6.0 * mass / (kPi * rho)), mass});
  };
  if (sim.rigidBodies()) {
    const BodyStore& B = sim.bodies();
    for (std::size_t b = 0; b < B.size(); ++b) add(B.templateId[b], B.mass[b]);
  } else {
    const ParticleStore& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i) add(P.templateId[i], P.mass[i]);
  }
  if (sim.breakage() && sim.breakage()->finesMass() > 0) items.push_back({0.0, sim.breakage()->finesMass()});
  return items;
}

class ProductSize final : public Measurement {
 public:
  using Measurement::Measurement;
  nlohmann::json evaluate(const Simulation& sim, MeasureFiles&) const override {
    const MeasureSpec& m = spec();
    const std::vector<SizedMass> items = product(sim);
    double total = 0, sizeMass = 0;
    for (const auto& it : items) total += it.mass, sizeMass += it.size * it.mass;
    if (!(total > 0)) return nothingMeasured("no particles and no fines at the end of the run");
    const double mean = sizeMass / total;
    const std::vector<double> passing = cumulativePassing(items, m.sieves);
    const double dust = m.dustSize > 0 ? m.dustSize : m.sieves.front();
    nlohmann::json r = {{"value", mean},
                        {"unit", "m"},
                        {"mean_size", mean},
                        {"sieves", m.sieves},
                        {"passing", passing},
                        {"product_mass", total},
                        {"fines_mass", sim.breakage() ? sim.breakage()->finesMass() : 0.0},
                        {"dust_size", dust},
                        {"dust_fraction", cumulativePassing(items, {dust}).front()}};
    if (m.feedSize > 0) {
      r["feed_size"] = m.feedSize;
      r["t10"] = cumulativePassing(items, {m.feedSize / 10}).front();  // the fraction finer than a tenth of the feed
      r["grinding_degree"] = m.feedSize / mean;
    } else {
      r["t10"] = nullptr;
      r["grinding_degree"] = nullptr;
      r["reason_t10"] = "give feed_size for t10 and the grinding degree";
    }
    // Breakage events by the parent's size class (below the first sieve,
    // between sieves, above the last) and their mass-weighted specific energy.
    const auto& events = sim.breakage()->eventLog();
    std::vector<long long> count(m.sieves.size() + 1, 0);
    double brokenMass = 0, energy = 0;
    for (const auto& ev : events) {
      const auto k = static_cast<std::size_t>(std::upper_bound(m.sieves.begin(), m.sieves.end(), ev.size) - m.sieves.begin());
      ++count[k];
      brokenMass += ev.mass;
      energy += ev.energy * ev.mass;
    }
    r["breakage_events"] = events.size();
    r["events_by_size_class"] = count;
    r["specific_breakage_energy"] = brokenMass > 0 ? nlohmann::json(energy / brokenMass) : nlohmann::json(nullptr);
    if (!m.energyWalls.empty()) {
      double work = 0;
      for (const auto& name : m.energyWalls) work += sim.wallState(measuredWall(sim.scenario(), name)).work;
      // 1 kWh/t = 3600 J/kg (seed 002 reports 3.63-6.76 kWh/t for its disc crusher).
      r["machine_work"] = work;
      r["specific_energy_kwh_per_t"] = work / total / 3600.0;
    }
    if (!m.measuredPassing.empty()) {
      r["measured_passing"] = m.measuredPassing;
      r["psd_error"] = psdRelativeErrors(passing, m.measuredPassing);  // seed 001 eq. (13), per sieve
      r["psd_mean_error"] = meanPsdRelativeError(passing, m.measuredPassing);
    }
    return r;
  }
};

}  // namespace

std::unique_ptr<Measurement> makeProductSize(const MeasureSpec& s, const Simulation&) {
  return std::make_unique<ProductSize>(s);
}

}  // namespace grist
