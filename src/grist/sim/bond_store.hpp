// The bonds of the run's bonded-sphere grains (seed 002): one record per
// bond, in creation order, keyed by the two particle ids so that it
// survives neighbour rebuilds and re-sorting. index() maps ids to the
// current particle order once per rebuild (never a search per bond per
// step). Each step every intact bond is advanced into its own force slot
// (parallel over bonds, no shared writes) and the slots are gathered per
// particle in bond order, so the sums do not depend on the thread count.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "grist/contact/parallel_bond.hpp"
#include "grist/particles/particle_store.hpp"

namespace grist {

class BinaryReader;
class BinaryWriter;
struct ParticleTemplate;

struct Bond {
  std::int64_t a = 0, b = 0;  ///< particle ids, a's sphere first
  std::int32_t templateId = 0;
  std::uint8_t broken = 0;
  /// 1: the pair is left out of the neighbour list built last (intact at that
  /// build); the bond, not the contact law, acts between its spheres.
  std::uint8_t excluded = 0;
  double length0 = 0;   ///< centre distance at bonding, m
  double radius = 0;    ///< bond radius, m
  double brokenAt = -1; ///< s, when it failed
  BondLoad load;
};

/// A piece of a bonded grain: the spheres that intact bonds still join.
struct BondedPiece {
  std::size_t spheres = 0;
  double mass = 0;    ///< kg, of its spheres
  double volume = 0;  ///< m3, sum of its spheres' volumes
  double size = 0;    ///< m, volume-equivalent diameter (6 V / pi)^(1/3)
};

class BondStore {
 public:
  std::vector<Bond> bonds;
  long long broken = 0;
  /// A bond broke since the last neighbour build: its pair must join the list.
  bool pendingRebuild = false;

  bool empty() const { return bonds.empty(); }
  void add(const Bond& b) { bonds.push_back(b); }
  /// Current index of every bond's spheres, and each particle's bond slots
  /// (CSR, in bond order). A bond whose sphere has left the domain is
  /// broken (time `t`). Called after each re-sort and after a restore.
  void index(const std::vector<std::int64_t>& ids, double t);
  /// Mark intact bonds as excluded and broken ones not; their index pairs
  /// (smaller first), for the neighbour list.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> exclusions(bool markIntact);
  /// Advance every intact bond by one step (after the pair force pass) and
  /// break those over their strength; add the forces to P.force/P.torque.
  /// Returns how many broke this step.
  long long apply(ParticleStore& P, const std::vector<ParticleTemplate>& templates, double dt, double t);

  /// Connected components over intact bonds of the spheres of bonded
  /// templates (a freed sphere is a fragment of its own), largest mass first
  /// (ties: more spheres, then the smallest particle id).
  std::vector<BondedPiece> fragments(const ParticleStore& P, const std::vector<ParticleTemplate>& templates) const;
  /// Current particle indices of bond k's spheres (UINT32_MAX: gone); valid after index().
  std::uint32_t indexA(std::size_t k) const { return ia_[k]; }
  std::uint32_t indexB(std::size_t k) const { return ib_[k]; }

  void save(BinaryWriter& w) const;
  /// Refuses ids (below nextId), templates (bonded ones) or values grist
  /// could not have written.
  void load(BinaryReader& r, const std::vector<ParticleTemplate>& templates, std::int64_t nextId);

 private:
  std::vector<std::uint32_t> ia_, ib_;
  std::vector<BondForces> slot_;
  std::vector<std::uint32_t> refStart_, refs_;  ///< per particle: 2 * bond + (0: a, 1: b)
};

}  // namespace grist
