# Angle of repose of rice from a lifted bottomless cylinder, after "Discrete
# Element Method Simulation of Rice Grain Stacking Characteristics" (the
# rice-stacking paper, docs/references.md): a stainless-steel tube 40 mm
# across and 120 mm tall stands on a steel plate, is filled with rice and
# lifted; the grains flow out under its rim into a heap whose flank angle is
# fitted as the paper fits its heap profile (its eq. 3).
#
# The paper's own parameters (its Table 2): rice G = 86.5 MPa, nu = 0.25,
# rho = 1086 kg/m3; stainless steel G = 75 GPa, nu = 0.29, rho = 7800 kg/m3;
# rice-rice restitution 0.81, static friction 0.35, rolling friction 0.01;
# rice-steel 0.40, 0.56, 0.02; Hertz-Mindlin with the constant rolling
# torque T_r = -mu_r F_n R (its Table 1; grist's constant_torque).
#
# The grain: the paper gives the length, 7.6 mm, and 3,500 grains of
# 101.15 g, i.e. 28.9 mg and, at 1086 kg/m3, 26.6 mm3 a grain. grist builds it
# as an axisymmetric clump of 7 spheres (width = thickness = 2.718 mm, aspect
# ratio 2.80), whose union volume is 26.6 mm3 (grist check prints
# 2.661e-08 m3 and 2.89e-05 kg): the paper's 618-sphere scanned grain is
# out of reach on two cores.
#
# Reduced to run in about 11 minutes on one thread (docs/experiments.md
# gives what each reduction changes): 600 grains instead of 3,500 (a bed
# about 21 mm deep instead of the full tube), lifted at 40 mm/s instead of 1 mm/s, over 35 mm (past the
# top of the bed). The lift-speed sweep at a softened modulus is in
# docs/experiments.md.
#
# Lab: 31.04 +/- 0.21 deg; the paper's EDEM run: 31.29 +/- 0.41 deg.
# Measured as it stands (one thread, 685 s CPU; the measured run wrote no
# VTK, plots or contact_forces, which do not change the dynamics):
# 22.6 +/- 5.8 deg over the 8 half-planes, arctan(2h/D) = 20.1 deg, heap 14.8 mm high, 81 mm across.
# Measured with G / 100 (shear_modulus: 0.865e6), all else as here:
# 18.0 +/- 2.1 deg at 40 mm/s (107 s CPU), 20.3 +/- 3.1 deg at 20 mm/s,
# 22.2 +/- 2.2 deg at 10 mm/s: 9-13 deg below the lab (docs/experiments.md
# says what may cause it).
simulation: {name: rice-lifted-cylinder, seed: 3, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.07, -0.07, -0.005], max: [0.07, 0.07, 0.11]}, skin: 0.3}
materials:
  rice: {density: 1086, shear_modulus: 86.5e6, poisson_ratio: 0.25}
  steel: {density: 7800, shear_modulus: 75.0e9, poisson_ratio: 0.29}
interactions:
  - {between: [rice, rice], restitution: 0.81, static_friction: 0.35, rolling_friction: 0.01}
  - {between: [rice, steel], restitution: 0.40, static_friction: 0.56, rolling_friction: 0.02}
contact_model: {normal: hertz_mindlin, rolling: constant_torque}
particles:
  grain: {material: rice, shape: multisphere, axisymmetric: {length: 7.6e-3, diameter: 2.718e-3, spheres: 7}}
walls:
  tube: {type: rig, rig: lifted_cylinder, material: steel, diameter: 0.04, height: 0.12,
         lift_speed: 0.04, lift_distance: 0.035, lift_stage: lift}
insert:
  - {particles: grain, rate: {particles_per_second: 4000}, count: 600, velocity: [0, 0, -1.0],
     region: {type: cylinder, base: [0, 0, 0.035], axis: [0, 0, 1], radius: 0.0145, length: 0.06}}
stages:
  # 600 grains of 28.9 mg at 1 cm/s: 600 x 2.89e-5 kg x (0.01 m/s)^2 / 2 = 8.7e-7 J
  - {name: fill, until: {kinetic_energy_below: 8.7e-7, min_time: 0.25, max_time: 0.5}}
  - {name: lift, duration: 1.0}
  - {name: rest, until: {kinetic_energy_below: 8.7e-7, min_time: 0.1, max_time: 0.3}}
output: {directory: out/rice-lifted-cylinder, interval: 0.05, vtk: true, plots: true, series: [energy, contacts, walls]}
measure:
  - {type: repose_angle, reference: {value: 31.04, uncertainty: 0.21}}
  - {type: bed_height}
  - {type: contact_forces}
