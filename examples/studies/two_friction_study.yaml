# grist calibrate with two targets over two frictions, the finding of
# Markauskas et al., "Investigation of rice grain flow by multi-sphere
# particle model with rolling resistance" (docs/references.md): the sliding
# and the rolling friction of the grains are matched to the discharge and the
# pile angle together, because one of them alone does not identify the pair
# (docs/calibrate.md, "Example: two targets, two frictions").
#
# The lab values are SYNTHETIC: they are the measurements of one run of the
# base scenario bead_wedge_hopper.yaml (seed 4) at its frictions, the "true"
# values static_friction 0.45, rolling_friction 0.15:
#   flow (mass-flow rate)            0.06783 kg/s
#   pile.angle_from_height           18.42 deg (arctan(2h/D) of the pile)
# so the study must recover 0.45 and 0.15. The uncertainties are the scatter
# of four seeds at the true frictions (std 0.0013 kg/s and 0.6 deg). The
# pile's half-plane angle (pile's `value`) scatters 3.2 deg between seeds,
# five times more than the angle from its height and diameter, so the study
# fits the latter.
#
# Face-centred central composite design (9 points and 2 more centres),
# 2 repeats a point: 22 runs of about 6-7 s each, 152 s on one core (measured).
# Measured: each target alone allows a band across the whole rolling-friction
# range; the two-target surrogate optimum is 0.364 / 0.223 (truth 0.45 /
# 0.15): the two lab contours run nearly parallel in this small rig, so the
# pair is narrowed to a band, not pinned (docs/calibrate.md).
base: bead_wedge_hopper.yaml
parameters:
  - {path: "interactions[grain,grain].static_friction", min: 0.2, max: 0.6}
  - {path: "interactions[grain,grain].rolling_friction", min: 0.05, max: 0.35}
targets:
  - {measurement: flow, value: 0.06783, uncertainty: 0.0015}
  - {measurement: pile.angle_from_height, value: 18.42, uncertainty: 0.6}
repeats: 2
method: {type: central_composite, alpha: face, center_points: 3}
output: out/two-friction-study
plots: true
