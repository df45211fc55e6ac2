// Ab-T10 breakage model: breakage probability from the cumulative specific
// impact energy (seed 001 eq. 1) and the breakage index t10 (seed 001 eq. 12)
// with an upper cap. Pure functions; not yet wired into the Simulation.
// Energies in J/kg, sizes in m, t10 as a fraction (0.04 = 4 %).
#pragma once

namespace grist {

/// seed 001 Table 4 gives the rice values: L_ref 1.91 mm, e_min 5410 J/kg,
/// S 0.000184573 kg/J, maximum t10 4 %, minimum fragment size 0.212 mm.
struct AbT10Params {
  double l_ref = 0;      ///< m, reference size
  double e_min_ref = 0;  ///< J/kg, minimum specific energy to break a particle of size l_ref
  double s = 0;          ///< kg/J, selection function coefficient S
  double a = 0;          ///< -, t10 asymptote A of eq. (12), as a fraction
  double b = 0;          ///< kg/J, rate b of eq. (12) in SI (b in t/kWh divided by 3600)
  double t10_max = 0;    ///< -, cap on t10, as a fraction
};

/// 1 kWh/t = 3.6e6 J / 1000 kg = 3600 J/kg: eq. (12) states E_cs in kWh/t.
inline constexpr double kJoulePerKgPerKwhPerTonne = 3600.0;

/// Throws grist::Error naming the first invalid field ("breakage.ab_t10.<field>").
void validate(const AbT10Params& p);

/// Minimum specific energy of a particle of size L: e_min_ref L_ref / L (the
/// size scaling of Shi & Kojovic 2007, x E_min = const).
double minimumSpecificEnergy(const AbT10Params& p, double size);

/// seed 001 eq. (1): P = 1 - exp(-S e_cum L / L_ref); 0 while e_cum is below
/// minimumSpecificEnergy(L).
double breakageProbability(const AbT10Params& p, double cumulativeEnergy, double size);

/// seed 001 eq. (12): t10 = A (1 - exp(-b E)), capped at t10_max.
double t10(const AbT10Params& p, double specificEnergy);

}  // namespace grist
