// Tavares breakage model: the size-dependent median fracture energy, the
// upper-truncated log-normal distribution of a particle's specific fracture
// energy, sampling it from a random stream, and weakening by repeated
// stressing (damage accumulation). Pure functions; not yet wired into the
// Simulation (docs/comminution.md).
//
// All energies are mass-specific, J/kg; sizes in metres; stiffnesses in Pa.
#pragma once

namespace grist {

class RandomStream;

struct TavaresParams {
  double e_inf = 0;         ///< J/kg, e_inf of seed 000 eq. (4) (Table 6: corn 26.87, rice 31.81)
  double d0 = 0;            ///< m, d0 of seed 000 eq. (4) (Table 6: corn 12.56e-3, rice 3.65e-3)
  double phi = 0;           ///< -, size exponent of seed 000 eq. (4) (Table 6: corn 2.75, rice 4.22)
  double sigma = 0;         ///< -, standard deviation of ln e (seed 000 eq. 3; Table 5)
  double e_max_factor = 0;  ///< -, upper truncation e_max = e_max_factor * e50(d); +inf: untruncated
  double k_p = 0;           ///< Pa, particle stiffness (Table 6: corn 53.43e6, rice 110.48e6)
  double k_st = 230e9;      ///< Pa, stiffness of the stressing steel (Table 6: 230 GPa)
  double gamma = 0;         ///< -, damage accumulation coefficient (Tavares 2009); > 0
};

/// Throws grist::Error naming the first invalid field ("breakage.tavares.<field>").
void validate(const TavaresParams& p);

/// Median specific fracture energy of particles of size d (seed 000 eq. 4).
double medianFractureEnergy(const TavaresParams& p, double d);

/// Upper truncation e_max(d) = e_max_factor * e50(d) (Tavares & King 1998).
double maximumFractureEnergy(const TavaresParams& p, double d);

/// Breakage probability P0(e; d): the fraction of particles of size d whose
/// specific fracture energy is below e (seed 000 eq. 3 with the upper-truncated
/// relative energy e* = e e_max / (e_max - e)). 0 for e <= 0, 1 for e >= e_max.
double breakageProbability(const TavaresParams& p, double e, double d);

/// The specific fracture energy e with P0(e; d) = u, for u in (0, 1): the
/// inverse of breakageProbability.
double fractureEnergyQuantile(const TavaresParams& p, double u, double d);

/// One particle's fracture energy: exactly one rng.open01() draw, inverted.
double sampleFractureEnergy(const TavaresParams& p, double d, RandomStream& rng);

/// Result of one stressing event of specific energy e applied to a particle
/// of current specific fracture energy E (Tavares 2009, Tavares & King 2002).
struct DamageStep {
  bool broken = false;          ///< e >= E: the particle fractures in this event
  double damage = 0;            ///< D_n in [0, 1] (1 when broken)
  double fractureEnergy = 0;    ///< E_n = E_{n-1} (1 - D_n); 0 when broken
};

/// Damage of one sub-critical event: the root in [0, 1) of
///   D = [ 2 gamma / (2 gamma - 5 D + 5) * e / E ]^(2 gamma / 5),
/// and the weakened fracture energy E (1 - D). e >= E breaks the particle;
/// e <= 0 leaves it unchanged.
DamageStep applyStressing(double fractureEnergy, double stressEnergy, double gamma);

}  // namespace grist
