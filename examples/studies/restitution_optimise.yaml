# grist calibrate with an optimiser: the input restitution of the glass pair
# that gives a measured drop-test restitution of 0.6 (a lab value,
# uncertainty 0.02), found by BOBYQA (Powell, "The BOBYQA algorithm for
# bound constrained optimization without derivatives", 2009) through NLopt
# instead of a fixed design. Each point is one run of sphere_drop.yaml; the
# optimiser stops when a step moves the restitution by less than 1e-3
# (relative) or after 15 runs (docs/calibrate_methods.md).
base: sphere_drop.yaml
parameters:
  - {path: "interactions[glass,glass].restitution", min: 0.3, max: 0.9}
targets:
  - {measurement: bounce, value: 0.6, uncertainty: 0.02}
method: {type: optimise, algorithm: bobyqa, max_runs: 15, xtol_rel: 1.0e-3, ftol_abs: 0}
output: out/restitution-optimise
