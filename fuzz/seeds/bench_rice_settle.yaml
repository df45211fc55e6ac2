# 5,000 seed 004 rice grains (11 spheres each) settling in a box: the
# multi-sphere benchmark for body-steps/s and sphere-steps/s.
simulation: {name: rice-settle-bench, seed: 4, gravity: [0, 0, -9.81], timestep: 1.0e-6}
materials:
  rice: {density: 1574, youngs_modulus: 2.0e8, poisson_ratio: 0.2}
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
  bin: {type: box, min: [0, 0, 0], max: [0.08, 0.04, 0.2], material: plexiglas}
insert:
  - {particles: grain, count: 5000, velocity: [0, 0, -1.0], region: {type: box, min: [0, 0, 0], max: [0.08, 0.04, 0.2]}}
stages:
  - {name: settle, duration: 0.02}
