// The typed, validated form of a scenario file. Parsing checks everything a
// run needs before anything is written, so bad input never leaves a
// half-written output folder.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "grist/contact/model_registry.hpp"
#include "grist/core/vec3.hpp"
#include "grist/geometry/region.hpp"
#include "grist/geometry/wall.hpp"
#include "grist/material/material.hpp"
#include "grist/particles/size_distribution.hpp"
#include "grist/scenario/measure_spec.hpp"
#include "grist/shape/particle_template.hpp"
#include "grist/shape/shape_spec.hpp"

namespace grist {

/// The most bodies one run may plan or hold: larger counts are refused with
/// an error that names this limit (they cannot fit a machine).
inline constexpr long long kMaxParticles = 50'000'000;

/// Random sequential addition jams near a solid fraction of 0.38 (Widom 1966;
/// Cooper 1988): a count or mass insertion asking a region for more solid
/// than this is refused when the scenario is read.
inline constexpr double kMaxRandomFill = 0.35;

struct InsertSpec {
  enum class Mode { Count, Mass, Explicit, Rate };
  Mode mode = Mode::Count;
  int particleTemplate = -1;
  long long count = 0;          ///< Count; Rate: optional total (0 = unlimited)
  double mass = 0;              ///< Mass, kg; Rate: optional total
  std::optional<Region> region;
  std::vector<Vec3> positions, velocities, angularVelocities;  ///< Explicit (per particle)
  std::vector<double> diameters;   ///< Explicit: optional per-particle sizes
  std::vector<Quat> orientations;  ///< Explicit: optional per-particle orientations
  std::optional<Quat> orientation; ///< all generated bodies; none = uniformly random
  Vec3 velocity, angularVelocity;  ///< common initial velocity of generated particles
  double start = 0;                ///< s
  double stop = 0;                 ///< s, Rate only (0 = until the end)
  double rate = 0;                 ///< Rate: particles/s or kg/s
  bool rateIsMass = false;
  int maxAttempts = 1000;          ///< random placement tries per particle
  SourceLocation where;
};

struct StageSpec {
  std::string name;
  double duration = 0;            ///< s; 0 = use maxTime
  double kineticEnergyBelow = -1; ///< J; < 0 = not used
  double minTime = 0;             ///< s before the energy criterion may end the stage
  double maxTime = 0;             ///< s
};

struct OutputSpec {
  std::string directory;
  double interval = 0;           ///< s
  bool vtk = false;
  bool plots = false;            ///< draw PNG figures (grist plot) after a finished run
  std::vector<std::string> series;  ///< energy, contacts, walls, particles
  std::vector<long long> particleIds;  ///< empty = all
  std::string particlesLayout = "per_interval";  ///< or "single"
  struct Checkpoint {
    double interval = 0;  ///< s of simulated time, 0 = none
    int keep = 3;         ///< newest checkpoints kept
  } checkpoint;
};


struct TimestepSpec {
  bool automatic = true;
  double value = 0;  ///< s when fixed, fraction of the Rayleigh step when automatic
};

struct Scenario {
  std::string file;
  std::string source;  ///< the scenario text (a checkpoint must belong to the same scenario)
  std::string name;
  unsigned long long seed = 0;
  Vec3 gravity;
  TimestepSpec timestep;
  std::optional<Region> domain;
  double skinFraction = 0.1;  ///< Verlet skin as a fraction of the largest diameter
  std::vector<Material> materials;
  std::vector<Interaction> interactions;
  ContactModelSpec contactModel;  ///< the run's contact model (every slot chosen)
  std::vector<ContactModelSpec> interactionModels;  ///< per interaction: its overrides (slots -1 = inherited)
  std::vector<ParticleTemplate> templates;
  std::vector<Wall> walls;
  std::vector<InsertSpec> inserts;
  std::vector<StageSpec> stages;
  OutputSpec output;
  std::vector<MeasureSpec> measures;

  int materialIndex(const std::string& name) const;
  /// The interaction between materials a and b, or nullptr.
  const Interaction* interaction(int a, int b) const;
  /// The shortest contact duration of the pairs with a linear normal spring,
  /// for contacts of effective mass mStar: t_c = pi sqrt(m*/k), or the
  /// collision time the pair (else the run) gives; 0 when no pair is linear.
  double shortestLinearContactTime(double mStar) const;
  /// The contact-model overrides of that interaction (all inherited when none).
  const ContactModelSpec& interactionModel(int a, int b) const;
  /// Some particle template can break (`breakage:`).
  bool anyBreakage() const;
};

/// Parse and validate a scenario file.
Scenario loadScenario(const std::string& path);
Scenario parseScenario(const std::string& text, const std::string& file);

}  // namespace grist
