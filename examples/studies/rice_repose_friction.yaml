# grist calibrate: the static friction between rice grains from the angle of
# repose of a heap made by a lifted cylinder, the calibration of "Discrete
# Element Method Simulation of Rice Grain Stacking Characteristics" (the
# rice-stacking paper, docs/references.md): its 40 x 120 mm steel tube,
# filled with rice and lifted, and the heap's flank fitted as the paper fits
# its photographs (its eq. 3). Target: the paper's lab angle 31.04 +/- 0.21
# deg (the mean and spread of its five lab heaps).
#
# Base: ../rice_lifted_cylinder.yaml as it stands (600 grains of 7 spheres,
# lifted at 40 mm/s, the paper's other values), rolling friction fixed at the
# paper's 0.01. One parameter, rice-rice static friction, from 0.2 to 0.9
# (the paper's calibrated value is 0.35); BOBYQA from the paper's 0.35, every
# run with the same seed (seeds: common) so the optimiser's steps are not
# drowned by the seed-to-seed scatter of the fit (the base's 8 half-planes
# scatter by 5.8 deg, docs/experiments.md).
#
# Runs: at most 15. Time per run: 685 s of CPU measured for the base at
# 0.35 (docs/examples.md, one thread), so about 12 min a run and 3 h for the
# study on one core (estimate: the run time grows somewhat with friction,
# since a rougher bed comes to rest more slowly).
#
# Expect: at the paper's values grist's heap stands 9-13 deg below the lab
# (docs/experiments.md), so the optimiser may end at a friction far above
# 0.35, or at the top of the range; docs/experiments.md lists the
# reductions (grain count, lift speed, 7 spheres a grain) that may cause the
# gap. Check first: grist calibrate rice_repose_friction.yaml --check
base: ../rice_lifted_cylinder.yaml
parameters:
  - {path: "interactions[rice,rice].static_friction", min: 0.2, max: 0.9}
targets:
  - {measurement: repose_angle, value: 31.04, uncertainty: 0.21}
seeds: common
method: {type: optimise, algorithm: bobyqa, start: [0.35], max_runs: 15, xtol_rel: 0.01, ftol_abs: 0}
output: out/rice-repose-friction
plots: true
