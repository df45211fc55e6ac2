simulation: {name: lin, seed: 2, gravity: [0, 0, -9.81], timestep: 1.0e-6, domain: {min: [-1, -1, -1], max: [1, 1, 1]}, skin: 0.2}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05, rolling_damping: 0.2, normal_stiffness: 1000}
contact_model: {normal: linear_spring_dashpot, tangential: linear, tangential_stiffness_ratio: 0.3, rolling: epsd, damping: tsuji, rolling_radius: minimum, collision_time: 1.0e-5}
particles:
  b: {material: g, shape: sphere, diameter: 1.0e-3}
walls:
  floor: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: g}
insert:
  - {particles: b, at: [[0, 0, 0.01]], velocity: [0, 0, -1], angular_velocity: [0, 10, 0], max_attempts: 10}
stages:
  - {name: drop, duration: 0.01}
output: {directory: out/lin, interval: 0.001, vtk: false, series: [energy, contacts, walls, particles], particle_ids: [0], particles_layout: single, checkpoint: {interval: 0.005, keep: 2}}
measure:
  - {type: bed_height, slice: 1.0e-3}
  - {type: bulk_density, name: bd, region: {type: box, min: [-0.1, -0.1, 0], max: [0.1, 0.1, 0.1]}}
