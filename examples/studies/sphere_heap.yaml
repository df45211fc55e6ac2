# Base scenario of sphere_heap_optimise.yaml (issue 13, acceptance 2): a
# heap of 6,000 glass beads (2 mm +/- 10 %) on a glass plate, made by the
# lifted cylinder of the rice-stacking paper ("Discrete Element Method
# Simulation of Rice Grain Stacking Characteristics", docs/references.md) at
# a smaller scale: the beads are dropped into a 40 mm tube standing on the
# plate, settle into a bed about 35 mm deep, and the tube is lifted at
# 50 mm/s so they run out under its rim into a heap about 21 mm high and
# 85 mm across. Measured: the heap's angle (`repose_angle`, 48 half-planes),
# its arctan(2h/D) (the field angle_from_height, the comminution-software
# paper's eq. 4) and the angle from its mass moments (angle_from_moments),
# which the study fits.
#
# Chosen, of the variants tried, for the steepest rise of the angle with the
# sliding friction near 0.4 (docs/calibrate.md, "Example: one friction from
# a heap angle", has the scans). arctan(2h/D) is not smooth enough: the mean
# of three seeds is flat from 0.33 to 0.39 (25.1-25.9 deg) within its
# wobble; the angle from the moments rises smoothly through 0.4 (three-seed
# means 27.2, 27.9, 28.5, 28.7 deg at 0.33, 0.36, 0.39, 0.40).
# - rolling friction 0.8 (constant torque): with 0.05-0.2 the angle is flat
#   above a sliding friction of about 0.3 (the heap fails by rolling); with
#   mu_r >= mu_s a contact slides before it rolls, and (one seed) the angle
#   rises with the sliding friction up to about 0.45;
# - the plate is glass, the beads' own pair, so the sliding friction acts on
#   the base as well; on a rough plate (friction 1.0) the angle was already
#   flat from 0.4 to 0.5;
# - the tube nearly frictionless (0.05), so it does not hold the bed up by
#   wall friction (Janssen) more the higher the beads' friction, which made
#   the heap lower, not higher, with friction in a rough tube;
# - the cheap contact law of test_heap_friction_trend.cpp (a linear spring of
#   400 N/m, so a 0.2 x Rayleigh step of 61 us), sizes uniform in 1.8-2.2 mm
#   against crystallisation.
#
# Run time: 43-56 s a run on one thread of the 2-core machine (measured, at
# load about 2).
simulation: {name: sphere-heap, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.2}, skin: 0.5,
  domain: {min: [-0.08, -0.08, -0.004], max: [0.08, 0.08, 0.2]}}
materials:
  glass: {density: 2500, youngs_modulus: 1.0e5, poisson_ratio: 0.3}
  steel: {density: 7800, youngs_modulus: 1.0e5, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.3, static_friction: 0.40, rolling_friction: 0.8}
  - {between: [glass, steel], restitution: 0.3, static_friction: 0.05, rolling_friction: 0.0}
contact_model: {normal: linear_spring_dashpot, stiffness: 400, rolling: constant_torque}
particles:
  bead: {material: glass, shape: sphere, diameter: {distribution: uniform, min: 1.8e-3, max: 2.2e-3}}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
  tube: {type: rig, rig: lifted_cylinder, material: steel, diameter: 0.04, height: 0.13, plate: false,
         lift_speed: 0.05, lift_distance: 0.05, lift_stage: lift}
insert:
  - {particles: bead, count: 6000, region: {type: cylinder, base: [0, 0, 0.001], axis: [0, 0, 1], radius: 0.0185, length: 0.125}}
stages:
  # 6,000 beads of 10.5 mg at 5 mm/s: 6000 x 1.05e-5 kg x (0.005 m/s)^2 / 2 = 7.9e-7 J; 1.2e-7 J is 2 mm/s
  - {name: fill, until: {kinetic_energy_below: 1.2e-7, min_time: 0.2, max_time: 0.5}}
  - {name: lift, duration: 1.0}
  - {name: rest, until: {kinetic_energy_below: 1.2e-7, min_time: 0.1, max_time: 0.5}}
output: {directory: out/sphere-heap, interval: 0.1, vtk: false, series: [energy]}
measure:
  - {type: repose_angle, name: heap, axis: [0, 0, 0], base: 0, half_planes: 48}
