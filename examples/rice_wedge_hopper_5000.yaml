# The wedge-hopper discharge of examples/rice_wedge_hopper.yaml with the
# paper's 5,000 grains: Markauskas et al., "Investigation of rice grain flow
# by multi-sphere particle model with rolling resistance"
# (docs/references.md). The grains are poured from above the wedge onto the
# closed gate (6,000 a second for 0.83 s) and settle, filling it to about
# 96 mm above the orifice (estimate from the paper's simulated bulk density
# of 818 kg/m3; the paper fills 95-105 mm); the gate slides away at
# t = 1.3 s and the grains run out onto the floor into a pile. Measured:
# the discharge time and mass flow rate (`discharge`, mass past the orifice
# plane) and the pile's angle (`repose_angle`).
#
# The paper's grain and contact values, as in rice_wedge_hopper.yaml:
# the axisymmetric 11-sphere grain, aspect ratio 3.5, length uniform in
# 6.2-7.3 mm; rho = 1574 kg/m3, nu = 0.2, e = 0.5; grain-grain friction
# 0.425 (their calibrated value), grain-wall 0.2; rolling resistance
# f = 0.3 with the min(R_k, R_l) lever arm of their eq. (2). One reduction:
# Young's modulus 2 MPa instead of their 200 MPa (E / 100: a time step ten
# times longer; docs/grain_parameters.md, "Softening the grains for speed").
# The domain is wider than the 300-grain example's so the larger pile stays
# inside it.
#
# Measured (2026-12-18, docs/experiments.md): discharge time 1.592 s, mass
# flow 0.0624 kg/s, pile 37.9 +/- 3.7 deg fitted (arctan(2h/D) 25.8 deg),
# 31 mm high and 129 mm across; 324,373 steps, about 85 min of CPU (one
# thread, then two). The paper's lab values are in its Fig. 2 only, so no
# `reference:` is given.
simulation: {name: rice-wedge-hopper-5000, seed: 4, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.12, -0.1, -0.005], max: [0.12, 0.12, 0.32]}, skin: 0.3}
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
  - {particles: grain, rate: {particles_per_second: 6000}, count: 5000, velocity: [0, 0, -0.5],
     region: {type: box, min: [-0.045, 0.002, 0.185], max: [0.045, 0.019, 0.30]}}
stages:
  # 5,000 grains of 19.7 mg at 1 cm/s: 5000 x 1.97e-5 kg x (0.01 m/s)^2 / 2 = 4.9e-6 J;
  # the fill's 1.3 s cover the pouring (5,000 at 6,000 a second) and the settling
  - {name: fill, until: {kinetic_energy_below: 5.0e-6, min_time: 1.3, max_time: 3.0}}
  - {name: discharge, until: {kinetic_energy_below: 5.0e-6, min_time: 1.0, max_time: 4.0}}
output: {directory: out/rice-wedge-hopper-5000, interval: 0.05, vtk: false, checkpoint: {interval: 0.25}, plots: true, series: [energy, contacts, walls]}
measure:
  - {type: discharge, plane: {point: [0, 0, 0.068], normal: [0, 0, -1]}, from_stage: discharge}
  - {type: repose_angle, name: pile_angle}
