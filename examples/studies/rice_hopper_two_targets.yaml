# grist calibrate: the sliding and the rolling friction of rice grains from
# the discharge time of a wedge hopper and the angle of the pile it leaves,
# matched together, the calibration of Markauskas et al., "Investigation of
# rice grain flow by multi-sphere particle model with rolling resistance"
# (docs/references.md): they swept the grain-grain friction from 0.1 to 1.0
# with and without rolling resistance (f = 0 and f = 0.3) and found that only
# with rolling resistance both lab values are met at once, at friction about
# 0.425; one target alone gives different frictions. Base:
# ../rice_wedge_hopper.yaml (their Plexiglas wedge, 300 grains of 11 spheres,
# E / 100).
#
# The LAB VALUES ARE NOT IN THE PAPER'S TEXT: it draws its lab discharge time
# and pile angle, with their uncertainty margins, in its Fig. 2 only (Sec. 4,
# "Results and discussion"), and quotes no number for either. The values
# below are STAND-INS until someone reads them off that figure: what grist
# measured on this base at the paper's calibrated pair, friction 0.425 and
# f = 0.3 (docs/experiments.md, "Discharge and pile from a wedge hopper":
# discharge time 0.130 s, pile arctan(2h/D) 6.3 deg, one seed), so as it
# stands the study asks whether grist recovers 0.425 / 0.3 from its own
# measurements. The uncertainties are estimates, not measured scatter: 0.005 s
# (the discharge time rose by 0.036 s over friction 0.1 to 1.0 at f = 0.3)
# and 1.5 deg (the 300-grain pile is 2-7 mm high, one to three grain
# thicknesses, so its angle is coarse; docs/experiments.md). With 300 grains
# the pile angle is weak: for a real calibration raise the base's count to
# 1,200 or more (about 8 min a run, docs/experiments.md) or the paper's 5,000.
#
# Face-centred central composite design over friction 0.1-1.0 and rolling
# friction 0.05-0.5 (9 points and 2 more centres), 3 repeats a point as the
# paper repeats each case three times: 33 runs. Time per run: 50 s of CPU
# measured for the base (docs/examples.md, one thread; its estimate 91 s),
# so about 30-50 min for the study on one core. Check first:
# grist calibrate rice_hopper_two_targets.yaml --check
base: ../rice_wedge_hopper.yaml
parameters:
  - {path: "interactions[rice,rice].static_friction", min: 0.1, max: 1.0}
  - {path: "interactions[rice,rice].rolling_friction", min: 0.05, max: 0.5}
targets:
  - {measurement: discharge.discharge_time, value: 0.130, uncertainty: 0.005}
  - {measurement: pile_angle.angle_from_height, value: 6.3, uncertainty: 1.5}
repeats: 3
method: {type: central_composite, alpha: face, center_points: 3}
output: out/rice-hopper-two-targets
plots: true
