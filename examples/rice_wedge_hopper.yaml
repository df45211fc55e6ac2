# Rice discharged from a wedge hopper onto a plane, after Markauskas et al.,
# "Investigation of rice grain flow by multi-sphere particle model with
# rolling resistance" (docs/references.md): the Plexiglas wedge of the
# wedge-hopper rig (half angle 25 deg, 21 mm deep, orifice 15 x 21 mm, 68 mm
# above the floor) is filled with rice grains that settle on the closed
# gate; the gate slides away and the grains run out onto the floor into a
# pile. Measured: the discharge time and mass flow rate (`discharge`, mass
# past the orifice plane) and the pile's angle (`repose_angle`).
#
# The paper's grain and contact values: the axisymmetric 11-sphere grain,
# aspect ratio 3.5, length uniform in 6.2-7.3 mm; rho = 1574 kg/m3, nu = 0.2,
# e = 0.5; grain-grain friction 0.425 (their calibrated value), grain-wall
# 0.2; rolling resistance f = 0.3 with the min(R_k, R_l) lever arm of their
# eq. (2) (grist's epsd with rolling_radius: minimum).
#
# Reduced to run in minutes on two cores (docs/experiments.md says what each
# reduction changes):
# - 300 grains instead of 5,000: a bed about 20 mm above the orifice
#   (estimate) instead of 95-105 mm, so the discharge time is that of 300
#   grains, and the pile (one to three grains high) is too low for an
#   angle: 1,200 grains give 13.4 deg (docs/experiments.md);
# - Young's modulus 2 MPa instead of their 200 MPa (E / 100: a time step
#   ten times longer; docs/grain_parameters.md, "Softening the grains for
#   speed").
# For the paper's set-up set count: 5000 (and a taller insertion region),
# youngs_modulus: 2.0e8: hours on two cores.
#
# The paper gives its lab discharge time and pile angle only as a figure
# (their Fig. 2), not as numbers, so no `reference:` is given here.
#
# Measured (one thread, docs/experiments.md): discharge time 0.130 s, mass
# flow 0.0712 kg/s; 50 s of CPU time (527 s wall on the shared machine;
# that run wrote no VTK or plots).
simulation: {name: rice-wedge-hopper, seed: 4, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.08, -0.06, -0.005], max: [0.08, 0.08, 0.18]}, skin: 0.3}
materials:
  rice: {density: 1574, youngs_modulus: 2.0e6, poisson_ratio: 0.2}
  plexiglas: {density: 1180, youngs_modulus: 3.2e9, poisson_ratio: 0.35}
interactions:
  - {between: [rice, rice], restitution: 0.5, static_friction: 0.425, rolling_friction: 0.3}
  - {between: [rice, plexiglas], restitution: 0.5, static_friction: 0.2, rolling_friction: 0.3}
contact_model: {normal: hertz_mindlin, rolling: epsd, rolling_radius: minimum}
particles:
  grain:
    material: rice
    shape: multisphere
    axisymmetric: {length: {distribution: uniform, min: 6.2e-3, max: 7.3e-3}, aspect_ratio: 3.5, spheres: 11}
walls:
  hopper: {type: rig, rig: wedge_hopper, material: plexiglas, half_angle: 0.436332313, depth: 0.021,
           orifice_width: 0.015, height: 0.11, outlet_height: 0.068, gate_stage: discharge}
insert:
  - {particles: grain, rate: {particles_per_second: 3000}, count: 300, velocity: [0, 0, -0.5],
     region: {type: box, min: [-0.018, 0.002, 0.11], max: [0.018, 0.019, 0.16]}}
stages:
  # 300 grains of 19.5 mg at 1 cm/s: 300 x 1.95e-5 kg x (0.01 m/s)^2 / 2 = 2.9e-7 J
  - {name: fill, until: {kinetic_energy_below: 2.9e-7, min_time: 0.25, max_time: 0.6}}
  - {name: discharge, until: {kinetic_energy_below: 2.9e-7, min_time: 0.5, max_time: 1.2}}
output: {directory: out/rice-wedge-hopper, interval: 0.02, vtk: true, plots: true, series: [energy, contacts, walls]}
measure:
  - {type: discharge, plane: {point: [0, 0, 0.068], normal: [0, 0, -1]}, from_stage: discharge}
  - {type: repose_angle, name: pile_angle}
