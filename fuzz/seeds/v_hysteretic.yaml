simulation: {name: hys, seed: 2, gravity: [0, 0, 0], timestep: {auto: 0.1}}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5}
contact_model: {normal: hysteretic_linear, tangential: none, stiffness: 1.0e4}
particles:
  b: {material: g, shape: sphere, diameter: 1.0e-3}
insert:
  - {particles: b, at: [[0, 0, 0], [0.002, 0, 0]], velocities: [[1, 0, 0], [-1, 0, 0]]}
stages:
  - {duration: 0.001}
