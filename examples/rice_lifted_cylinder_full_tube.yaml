# Angle of repose of rice from a lifted bottomless cylinder filled whole,
# after "Discrete Element Method Simulation of Rice Grain Stacking
# Characteristics" (the rice-stacking paper, docs/references.md): the set-up
# of rice_lifted_cylinder.yaml (the paper's Table 2 contact values and the
# 7-sphere grain of 7.6 mm, 28.9 mg; read its header) with the 40 x 120 mm
# tube filled to the rim before it is lifted, as in the lab, instead of 600
# grains.
#
# Differences from the paper, each said in docs/experiments.md:
# - the rice softened to G / 100 (shear_modulus 0.865 MPa instead of
#   86.5 MPa): a time step ten times longer;
# - lifted at 20 mm/s instead of 1 mm/s, over 115 mm (the whole tube);
# - the tube holds 2,944 of the paper's 3,500 grains: the insertion region
#   is the whole tube, grains go in wherever the bed has settled away, and
#   the 7-sphere spindles pour looser (about 565 kg/m3) than the real grain.
#
# Lab: 31.04 +/- 0.21 deg; the paper's EDEM run: 31.29 +/- 0.41 deg.
# Measured (one thread, about 70 min on the shared 2-core machine, 779,997
# steps): seed 6 (as here) 30.4 +/- 3.1 deg over the 8 half-planes,
# arctan(2h/D) 22.3 deg, heap 29.1 mm high and 142 mm across; seed 5:
# 28.6 +/- 2.5 deg, 23.2 deg. Two-seed mean 29.5 deg, 1.5 deg below the lab.
# For more seeds: grist run rice_lifted_cylinder_full_tube.yaml --repeat 3.
simulation: {name: rice-lifted-cylinder, seed: 6, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.1, -0.1, -0.005], max: [0.1, 0.1, 0.125]}, skin: 0.3}
materials:
  rice: {density: 1086, shear_modulus: 0.865e6, poisson_ratio: 0.25}
  steel: {density: 7800, shear_modulus: 75.0e9, poisson_ratio: 0.29}
interactions:
  - {between: [rice, rice], restitution: 0.81, static_friction: 0.35, rolling_friction: 0.01}
  - {between: [rice, steel], restitution: 0.40, static_friction: 0.56, rolling_friction: 0.02}
contact_model: {normal: hertz_mindlin, rolling: constant_torque}
particles:
  grain: {material: rice, shape: multisphere, axisymmetric: {length: 7.6e-3, diameter: 2.718e-3, spheres: 7}}
walls:
  tube: {type: rig, rig: lifted_cylinder, material: steel, diameter: 0.04, height: 0.12,
         lift_speed: 0.02, lift_distance: 0.115, lift_stage: lift}
insert:
  - {particles: grain, rate: {particles_per_second: 4000}, count: 3500, velocity: [0, 0, -1.0],
     stop: 5.0,
     region: {type: cylinder, base: [0, 0, 0.004], axis: [0, 0, 1], radius: 0.0155, length: 0.114}}
stages:
  # 3,500 grains of 28.9 mg at 1 cm/s: 3500 x 2.89e-5 kg x (0.01 m/s)^2 / 2 = 5.1e-6 J
  - {name: fill, until: {kinetic_energy_below: 5.0e-6, min_time: 1.5, max_time: 5.0}}
  - {name: lift, duration: 6.0}
  - {name: rest, until: {kinetic_energy_below: 5.0e-6, min_time: 0.1, max_time: 0.5}}
output: {directory: out/rice-lifted-cylinder-full-tube, interval: 0.25, vtk: false, plots: true, series: [energy, walls],
         checkpoint: {interval: 0.5}}
measure:
  - {type: repose_angle, reference: {value: 31.04, uncertainty: 0.21}}
  - {type: bed_height}
