# grist calibrate's Bayesian method on two parameters of the drop test, of
# which only one matters: the measured restitution of a sphere dropped
# straight onto a plate depends on the input restitution, not on the
# friction. The posterior (Gaussian-process surrogates, refined where they
# are unsure; docs/calibrate_methods.md, after Cheng et al., "An iterative
# Bayesian filtering framework for fast and automated calibration of DEM
# models", 2019) pins the restitution near 0.6 and leaves the friction as
# wide as its range: one target does not identify two parameters (the
# finding of Markauskas et al. for sliding and rolling friction).
base: sphere_drop.yaml
parameters:
  - {path: "interactions[glass,glass].restitution", min: 0.3, max: 0.9}
  - {path: "interactions[glass,glass].static_friction", min: 0.1, max: 0.9}
targets:
  - {measurement: bounce, value: 0.6, uncertainty: 0.02}
method: {type: bayesian, initial_points: 10, batch: 4, max_points: 22, tolerance: 0.02, posterior_samples: 1000, seed: 3}
output: out/restitution-bayesian
