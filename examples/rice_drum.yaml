# Dynamic angle of repose of rice in the 140 mm rotating drum (Kruszelnicka
# et al., Sec. 2.4 and 3.4, Fig. 5; docs/references.md). Rice grains fill
# about a tenth of the drum, settle, and the drum turns at 20 rpm; the
# dynamic_repose_angle measurement fits a line to the free surface in a slab
# about the drum's mid-plane every 0.05 s from 0.9 s (0.6 s of turning, a
# fifth of a revolution, when the flow is steady) to the end.
#
# Values, Kruszelnicka et al.: the calibrated friction of Sec. 3.4 (static
# 0.45 grain-grain and 0.42 grain-wall, dynamic 0.28 and 0.35, rolling
# 0.05), the restitution of Table 4 (0.42 rice-rice, 0.68 rice-steel), the
# grain of Table 1 (L x W x H = 6.38 x 1.91 x 1.51 mm, a triaxial ellipsoid
# of 9 spheres), weighing what the full ellipsoid would at 1574 kg/m3
# (Markauskas et al.'s rice density; 1.516e-5 kg). nu = 0.4 is the
# comminution-software paper's (Table 2). The paper gives neither the
# drum's length, fill nor speed, nor its measured angle as a number (only
# the photographs of Fig. 5), so these are ASSUMED and the measurement has
# no reference value.
#
# Reduced for run time, three ways:
#  - E = 1.4366 MPa, the comminution-software paper's 143.66 MPa divided
#    by 100, for a 10 times longer time step (docs/grain_parameters.md:
#    heap angles within about a degree);
#  - the drum is 10 mm long (1.6 grain lengths) with steel end walls, whose
#    friction steepens the surface against a long drum;
#  - 800 grains (7,200 spheres), a 9 % fill, and 1.0 s of turning.
#
# Run time on one thread of the 2-core development machine: see
# docs/examples.md (measured).
simulation: {name: rice-drum, seed: 17, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  rice: {density: 1574, youngs_modulus: 1.4366e6, poisson_ratio: 0.4}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [rice, rice], restitution: 0.42, static_friction: 0.45, dynamic_friction: 0.28, rolling_friction: 0.05}
  - {between: [rice, steel], restitution: 0.68, static_friction: 0.42, dynamic_friction: 0.35, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  rice:
    material: rice
    shape: multisphere
    triaxial: {length: 6.38e-3, width: 1.91e-3, height: 1.51e-3, spheres: 9}
    grain_mass: 1.516e-5
walls:
  drum:
    type: rig
    rig: rotating_drum
    material: steel
    diameter: 0.14
    length: 0.01
    axis: [0, 1, 0]
    centre: [0, 0.005, 0]     # the drum spans y = 0 to 0.01
    rpm: 20
    ramp: 0.1
    rotate_stage: rotate
insert:
  - {particles: rice, count: 800, region: {type: cylinder, base: [0, 0.001, 0], axis: [0, 1, 0], radius: 0.062, length: 0.008}}
stages:
  - {name: fill, duration: 0.3}
  - {name: rotate, duration: 1.0}
output: {directory: out/rice-drum, interval: 0.05, vtk: true, series: [energy, contacts, walls], plots: true}
measure:
  - {type: dynamic_repose_angle, name: dynamic_angle_rice, drum: drum.shell, interval: 0.05, window: [0.9, 1.3]}
