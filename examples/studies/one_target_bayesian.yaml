# The one-target half of two_friction_study.yaml, by grist calibrate's
# Bayesian method: sliding and rolling friction of the bead wedge hopper
# against the mass-flow rate alone (synthetic lab value from one run at
# mu_s 0.45, mu_r 0.15, as in two_friction_study.yaml). One target cannot
# identify two frictions that trade against each other (Markauskas et al.,
# docs/references.md): the posterior is a ridge, wide along it, and the
# correlation between the two frictions shows it (docs/calibrate.md,
# "Example: two targets, two frictions"). About 2.5 min on one core.
base: bead_wedge_hopper.yaml
parameters:
  - {path: "interactions[grain,grain].static_friction", min: 0.2, max: 0.6}
  - {path: "interactions[grain,grain].rolling_friction", min: 0.05, max: 0.35}
targets:
  - {measurement: flow, value: 0.06783, uncertainty: 0.0015}
method: {type: bayesian, initial_points: 12, batch: 4, max_points: 24, tolerance: 0.02, posterior_samples: 2000, seed: 2}
output: out/one-target-bayesian
plots: true
