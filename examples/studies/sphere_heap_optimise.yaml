# grist calibrate with an optimiser, issue 13 acceptance 2: recover the
# static friction of a sphere heap from its angle. The base
# (sphere_heap.yaml) is a lifted-cylinder heap of 6,000 beads, rolling
# friction fixed at 0.8; the one parameter is the beads' static friction,
# searched over 0.1-0.9 by BOBYQA (docs/calibrate_methods.md) in at most 30
# runs: 10 points of 3 repeats, the same three seeds at every point
# (seeds: common), so the steps between points are not drowned by the
# scatter between seeds.
#
# The lab value is SYNTHETIC: the heap's arctan(2h/D) from the base
# scenario at static friction 0.40, the mean over the study's three common
# seeds (6498767946634617, 5852016415240665, 4948324009987170: 26.396,
# 25.944, 25.683 deg), 26.008 deg; so the study must come back to 0.40. The
# uncertainty is the scatter of that mean, 0.21 deg (the seeds' sample sd
# 0.36 over sqrt 3).
#
# Why three repeats: with one seed the angle's change over +/- 0.03 in
# friction (about 0.4 deg) is smaller than its wobble under a common seed
# (25.41 and 26.45 deg at frictions 0.365 and 0.366), and BOBYQA stopped at
# 0.366 in 9 runs, 0.034 off (docs/calibrate.md). arctan(2h/D) rather than
# the fitted flank (the measure's value): the flank wobbled as much (28.38
# and 27.35 deg at the same two frictions) and jumped from 27.7 to 31.0 deg
# between 0.40 and 0.45.
#
# Start 0.25, below the target: above a friction of about 0.45 the angle no
# longer rises (26.0 deg at 0.5, one seed), so from the centre of the range
# (0.5) the search could meet the target again on the plateau. xtol_rel
# 0.01 (a step of about 0.004 in friction, a tenth of the +/- 0.03 asked);
# ftol_abs 0, so the stop does not depend on the uncertainty's scale. About
# 50 s a run on one core (measured), 25 min for 30 runs.
#
# MEASURED: THIS STUDY DOES NOT YET MEET THE ACCEPTANCE. It stopped at
# 0.3565 after 27 runs (9 points, stopped by xtol_rel), 0.044 off: the
# three-seed mean is flat within its wobble from 0.33 to 0.39
# (25.1-25.9 deg) and still wobbles by 0.7 deg between frictions 0.001
# apart; docs/calibrate.md says why and what would fix it (a heap measure
# that averages over the whole heap instead of its highest bead).
base: sphere_heap.yaml
parameters:
  - {path: "interactions[glass,glass].static_friction", min: 0.1, max: 0.9}
targets:
  - {measurement: heap.angle_from_height, value: 26.008, uncertainty: 0.21}
repeats: 3
seeds: common
method: {type: optimise, algorithm: bobyqa, start: [0.25], max_runs: 10, xtol_rel: 0.01, ftol_abs: 0}
output: out/sphere-heap-optimise
