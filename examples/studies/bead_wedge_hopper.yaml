# Base scenario of two_friction_study.yaml: 1,000 beads of 3 mm settle in
# the wedge hopper of Markauskas et al. ("Investigation of rice grain flow
# by multi-sphere particle model with rolling resistance", docs/references.md)
# on its closed gate, the gate slides away and they run out onto the floor
# into a pile. Two measurements, as the paper validates its frictions: the
# discharge (mass-flow rate and discharge time past the orifice plane) and
# the pile's angle of repose.
#
# Reduced to run in seconds: 1,000 beads instead of their 5,000 rice grains,
# E = 5 MPa (a long time step), the orifice 18 mm wide (6 bead diameters, so
# the beads do not arch at the highest friction of the study) and 30 mm
# above the floor (a short fall, a pile that keeps its shape).
simulation: {name: bead-wedge-hopper, seed: 4, gravity: [0, 0, -9.81], timestep: {auto: 0.25}, skin: 0.3}
materials:
  grain: {density: 1250, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  plexiglas: {density: 1180, youngs_modulus: 3.2e9, poisson_ratio: 0.35}
interactions:
  - {between: [grain, grain], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15}
  - {between: [grain, plexiglas], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.2}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  bead: {material: grain, shape: sphere, diameter: {distribution: uniform, min: 2.8e-3, max: 3.2e-3}}
walls:
  hopper: {type: rig, rig: wedge_hopper, material: plexiglas, half_angle: 0.436332313, depth: 0.021,
           orifice_width: 0.018, height: 0.14, outlet_height: 0.03, floor_radius: 0.08, gate_stage: discharge}
insert:
  - {particles: bead, count: 1000, region: {type: box, min: [-0.018, 0.0016, 0.055], max: [0.018, 0.0194, 0.16]}}
stages:
  # 1,000 beads of 17.7 mg at 1 cm/s: 1000 x 1.77e-5 kg x (0.01 m/s)^2 / 2 = 8.8e-7 J
  - {name: fill, until: {kinetic_energy_below: 8.8e-7, min_time: 0.15, max_time: 0.6}}
  - {name: discharge, until: {kinetic_energy_below: 8.8e-7, min_time: 0.4, max_time: 1.2}}
output: {directory: out/bead-wedge-hopper, interval: 0.05, vtk: false, series: [energy]}
measure:
  - {type: discharge, name: flow, plane: {point: [0, 0, 0.03], normal: [0, 0, -1]}, from_stage: discharge}
  - {type: repose_angle, name: pile}
