// Particle insertion: explicit lists, a count or a mass at a time, or a rate
// over time. Random placement is non-overlapping (particles and walls) with a
// bounded number of tries per particle: a region that cannot take the count
// fails with a clear error instead of looping.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "grist/core/random.hpp"
#include "grist/scenario/scenario.hpp"

namespace grist {

class Simulation;
class BinaryWriter;
class BinaryReader;

class Inserter {
 public:
  explicit Inserter(Simulation& sim);
  /// Insert everything due by time t. Returns true if particles were added.
  bool insertDue(double t);
  long long inserted() const { return total_; }
  /// Mass of everything inserted so far, kg (the mass balance's input).
  double insertedMass() const;
  /// Add one sphere of template `templ` (a fragment, sim/breakage_process.cpp):
  /// a one-sphere body in a multi-sphere run. Returns its particle index.
  std::size_t addSphere(int templ, double diameter, const Vec3& c, const Vec3& v, const Vec3& w);
  /// Rate insertions: particles that could not be placed yet.
  long long pending() const;

  /// Progress and random streams of every insertion: part of the checkpoint.
  void save(BinaryWriter& w) const;
  /// `keep[k]`: the stored insertion k is insertion k of this scenario,
  /// unchanged; the others keep their fresh state (an insertion not yet
  /// begun may change before a resume, docs/checkpoint.md).
  void restore(BinaryReader& r, const std::vector<bool>& keep);
  /// Whether insertion k has begun by simulated time t (its start has come).
  bool begun(std::size_t k, double t) const;

  /// Simulated time between two batches of a rate insertion.
  static constexpr double kRateBatchInterval = 0.005;

 private:
  struct State {
    RandomStream rng{0};
    long long done = 0;
    double massDone = 0;
    bool finished = false;
    double lastBatch = -1;
    long long deficit = 0;
  };
  void buildHash();
  bool overlapsAnything(const Vec3& c, double r) const;
  bool tryPlace(const InsertSpec& in, State& st, double size);
  Quat orientationFor(const InsertSpec& in, State& st);
  bool fits(const BodyGeometry& g, const Vec3& c, const Quat& q) const;
  std::size_t place(int templ, const BodyGeometry& g, const Vec3& c, const Quat& q, const Vec3& v, const Vec3& w,
                    bool hash);
  void commit(const InsertSpec& in, State& st, const BodyGeometry& g, const Vec3& c, const Quat& q,
              const Vec3& v, const Vec3& w);
  std::uint64_t key(int x, int y, int z) const;
  void addToHash(std::uint32_t index);

  Simulation& sim_;
  std::vector<State> states_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> hash_;
  double cell_ = 1;
  long long total_ = 0;
};

}  // namespace grist
