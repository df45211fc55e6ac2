# grist calibrate with an optimiser, issue 13 acceptance 2: recover the
# static friction of a sphere heap from its angle. The base
# (sphere_heap.yaml) is a lifted-cylinder heap of 6,000 beads, rolling
# friction fixed at 0.8; the one parameter is the beads' static friction,
# searched over 0.1-0.9 by BOBYQA (docs/calibrate_methods.md) in at most 30
# runs: 10 points of 3 repeats, the same three seeds at every point
# (seeds: common), so the steps between points are not drowned by the
# scatter between seeds.
#
# The lab value is SYNTHETIC: the heap's angle from its mass moments
# (repose_angle's angle_from_moments, atan(4 z_c / sqrt(10/3 <r^2>)), the
# cone with the heap's mass centre height and radial spread;
# docs/measurements.md) from the base scenario at static friction 0.40, the
# mean over the study's three common seeds (6498767946634617,
# 5852016415240665, 4948324009987170: 28.734, 29.047, 28.448 deg), 28.743
# deg; so the study must come back to 0.40. The uncertainty is the scatter
# of that mean, 0.17 deg (the seeds' sample sd 0.30 over sqrt 3).
#
# Why the moments: every bead counts, so the angle moves smoothly with the
# friction. arctan(2h/D) (the highest bead over the outermost one) wobbled
# by 1 deg between frictions 0.001 apart under one seed, and BOBYQA on it
# stopped at 0.3565 (27 runs, three seeds) and 0.366 (9 runs, one seed),
# both outside 0.40 +/- 0.03 (docs/calibrate.md).
#
# Start 0.25, below the target: the angle levels off above about 0.45, so
# from the centre of the range (0.5) the search could meet the target again
# on the plateau. xtol_rel 0.01 (a step of about 0.004 in friction, a tenth
# of the +/- 0.03 asked); ftol_abs 0, so the stop does not depend on the
# uncertainty's scale. 46 s a run on one core (measured, mean of 30).
#
# MEASURED (2026-12-17, --jobs 2): 0.3924 after 30 runs (10 points of 3,
# stopped by xtol_rel), 0.008 from 0.40; the three-seed means rise from
# 5.0 deg at 0.14 and 19.3 at 0.25 to 27.9 at 0.36 and 28.5-28.9 at
# 0.389-0.396 (docs/calibrate.md). tests/cli/sphere_heap_optimise.sh
# (label calibration) asserts it.
base: sphere_heap.yaml
parameters:
  - {path: "interactions[glass,glass].static_friction", min: 0.1, max: 0.9}
targets:
  - {measurement: heap.angle_from_moments, value: 28.743, uncertainty: 0.17}
repeats: 3
seeds: common
method: {type: optimise, algorithm: bobyqa, start: [0.25], max_runs: 10, xtol_rel: 0.01, ftol_abs: 0}
output: out/sphere-heap-optimise
