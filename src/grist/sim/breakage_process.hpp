// Breakage by particle replacement (docs/physics.md "Breakage"): each
// particle of a template with `breakage:` takes the work its contacts' normal
// forces do on it while they load it, per unit mass, as the specific energy
// of a stressing event; the Tavares model (seed 000 eq. 3-4, seed 001 eq. 2)
// or the Ab-T10 model (seed 001 eq. 1) decides whether it breaks, and a
// broken particle is replaced by spheres sampled from the t10 family
// (seed 001 eq. 12) that grow into place. Between steps, in id order, so the
// result does not depend on the thread count.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "grist/core/vec3.hpp"

namespace grist {

class Simulation;
class BinaryWriter;
class BinaryReader;
struct Scenario;

class BreakageProcess {
 public:
  explicit BreakageProcess(Simulation& sim);
  /// Some template of the scenario can break.
  static bool wanted(const Scenario& s);

  /// Grow the fragments still relaxing into place; ask for a neighbour
  /// rebuild once they have grown by a quarter of the skin since the last.
  void beforeStep();
  /// At the end of a step: add its loading work of every contact to its
  /// particles' events, close finished events (damage, cumulative energy),
  /// break what must break and replace it by its fragments.
  void afterStep();

  /// results.json's "breakage" block: events, mass balance, energies.
  nlohmann::json results() const;
  /// The breakage events as CSV (one row per broken particle).
  std::string eventsCsv() const;
  std::size_t events() const { return events_.size(); }
  struct Event;
  const std::vector<Event>& eventLog() const { return events_; }
  /// Mass and momentum of the fines removed so far (kg, kg m/s).
  double finesMass() const { return finesMass_; }
  const Vec3& finesMomentum() const { return finesMomentum_; }

  void save(BinaryWriter& w) const;
  void load(BinaryReader& r);

  struct Unit;
  /// The breakable particles present, by id (their state, for tests and output).
  const std::map<std::int64_t, Unit>& units() const { return units_; }
  /// One breakable particle (a sphere, or a multi-sphere body).
  struct Unit {
    int templ = -1;
    double size = 0;             ///< m, volume-equivalent diameter (full size for a relaxing fragment)
    double mass = 0;             ///< kg
    double fractureEnergy = 0;   ///< J/kg, Tavares: the current (damaged) specific fracture energy
    double threshold = 0;        ///< Ab-T10: the uniform draw u; it breaks once P(e_cum) >= u
    double cumulative = 0;       ///< J/kg, Ab-T10: sum of the closed events at or above e_min
    double event = 0;            ///< J/kg, loading work of the open event
    long long closedEvents = 0;  ///< events that did not break it
    bool loading = false;        ///< some contact loaded it this step (not part of the state)
    std::size_t index = 0;       ///< sphere or body index (refreshed; not part of the state)
  };
  /// A fragment growing into place.
  struct Relaxing {
    double fullRadius = 0, placedRadius = 0;  ///< m
    double rate = 0;                          ///< m per step it grows by now
    double grown = 0;                         ///< m, radius added this step
    int steps = 1;         ///< steps the growth takes at the base rate, while touching something
    std::size_t event = 0;  ///< index into events_
    int waited = 0;        ///< steps it did not grow because something outside its family pressed on it
    bool pressed = false;  ///< this step: a contact with another particle or a wall pushes on it
    bool touched = false;  ///< this step: any contact pushes on it
  };
  struct Event {
    double time = 0;
    std::int64_t parent = -1;
    int templ = -1;
    double size = 0, mass = 0;  ///< parent's
    double energy = 0;          ///< J/kg: the event energy (Tavares) or e_cum with it (Ab-T10)
    double t10 = 0;
    long long fragments = 0;
    double finesMass = 0;
    double momentumError = 0;    ///< |p_fragments + p_fines - p_parent| / |p_parent| (0 at rest)
    /// J: the work of the contact forces against the fragments' growth,
    /// sum of F_n dr, between fragments of this breakage (their overlaps
    /// relaxing) and against anything else (walls, other particles).
    double relaxationWork = 0, externalWork = 0;
    int growing = 0;             ///< fragments still relaxing
  };

 private:
  /// The work against this event's growth has reached its energy budget.
  static bool budgetSpent(const Event& ev);
  void refreshIndex();
  void accumulate();
  struct TemplateCount {
    long long particles = 0, broken = 0;
  };
  Unit& unitAt(std::size_t particle);
  bool breaks(Unit& u, double& energy) const;
  void closeEvent(Unit& u) const;
  void replace(std::int64_t id, Unit& u, double energy);
  void sampleUnit(std::int64_t id, Unit& u) const;

  Simulation& sim_;
  std::map<std::int64_t, Unit> units_;
  std::map<int, TemplateCount> perTemplate_;  ///< breakable particles seen and broken, per template
  std::map<std::int64_t, Relaxing> relaxing_;
  std::vector<Event> events_;
  std::vector<double> compliance_;  ///< per material: (1 - nu^2) / E
  std::vector<Unit*> unitOf_;       ///< per particle index: its unit, or nullptr
  long long indexedAtRebuild_ = -1;
  std::size_t indexedSize_ = 0;
  std::vector<std::int64_t> finished_;  ///< fragments whose growth ended this step
  std::vector<Relaxing*> relaxOfScratch_;   ///< beforeStep: each sphere's relaxing state (not state)
  std::vector<double> clearanceScratch_;    ///< beforeStep: each sphere's surface gap (not state)
  double grownSinceBuild_ = 0;
  long long grownAtRebuild_ = -1;
  double finesMass_ = 0;
  Vec3 finesMomentum_;
};

}  // namespace grist
