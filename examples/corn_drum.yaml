# Dynamic angle of repose of corn in the 140 mm rotating drum (Kruszelnicka
# et al., Sec. 2.4 and 3.4, Fig. 5; docs/references.md). 360 corn grains fill a
# fifth of the drum, settle, and the drum turns at 20 rpm; the
# dynamic_repose_angle measurement fits a line to the free surface in a slab
# about the drum's mid-plane every 0.05 s over the last 1.25 s (from a
# quarter of a revolution on, when the flow is steady).
#
# Values, Kruszelnicka et al.: the calibrated friction of Sec. 3.4 (static
# 0.35 grain-grain and grain-wall, dynamic 0.22, rolling 0.01), the
# restitution of Table 4 (0.81 corn-corn, 0.48 corn-steel), the grain of
# Table 1 (L x W x H = 10.65 x 7.85 x 4.88 mm, a triaxial ellipsoid of 9
# spheres). They give no grain density or modulus: the maize of the
# disc-crusher paper (Table 1: 1300 kg/m3, E = 10.1 MPa, nu = 0.48); each
# grain weighs what the full ellipsoid would (2.777e-4 kg). The paper gives
# neither the drum's length, fill nor speed, nor its measured angle as a
# number (only the photographs of Fig. 5), so these are ASSUMED and the
# measurement has no reference value.
#
# Reduced for run time: the drum is 40 mm long (about 4 grain lengths),
# with steel end walls, whose friction steepens the surface a little
# against a long drum.
#
# Run time on one thread of the 2-core development machine: see
# docs/examples.md (measured).
simulation: {name: corn-drum, seed: 13, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  corn: {density: 1300, youngs_modulus: 1.01e7, poisson_ratio: 0.48}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [corn, corn], restitution: 0.81, static_friction: 0.35, dynamic_friction: 0.22, rolling_friction: 0.01}
  - {between: [corn, steel], restitution: 0.48, static_friction: 0.35, dynamic_friction: 0.22, rolling_friction: 0.01}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  corn:
    material: corn
    shape: multisphere
    triaxial: {length: 10.65e-3, width: 7.85e-3, height: 4.88e-3, spheres: 9}
    grain_mass: 2.777e-4
walls:
  drum:
    type: rig
    rig: rotating_drum
    material: steel
    diameter: 0.14
    length: 0.04
    axis: [0, 1, 0]
    centre: [0, 0.02, 0]      # the drum spans y = 0 to 0.04
    rpm: 20
    ramp: 0.1
    rotate_stage: rotate
insert:
  - {particles: corn, count: 360, region: {type: cylinder, base: [0, 0.006, 0], axis: [0, 1, 0], radius: 0.058, length: 0.028}}
stages:
  - {name: fill, duration: 0.5}
  - {name: rotate, duration: 2.0}
output: {directory: out/corn-drum, interval: 0.05, vtk: true, series: [energy, contacts, walls], plots: true}
measure:
  - {type: dynamic_repose_angle, name: dynamic_angle_corn, drum: drum.shell, interval: 0.05, window: [1.25, 2.5]}
