simulation: {name: v, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  s: {density: 7800, shear_modulus: 8.0e10, poisson_ratio: 0.25}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
  - {between: [g, s], restitution: 0.6, static_friction: 0.3, dynamic_friction: 0.2}

particles:
  ax: {material: g, shape: multisphere, axisymmetric: {length: 6.0e-3, diameter: 2.0e-3, spheres: 5, exponent: 3}, grain_mass: 2.0e-5}
  tri: {material: g, shape: multisphere, triaxial: {length: {distribution: uniform, min: 9.0e-3, max: 1.1e-2}, width: 7.0e-3, height: 4.0e-3, spheres: 7}}
  lst: {material: g, shape: multisphere, spheres: [[0, 0, 0, 1.0e-3], [1.0e-3, 0, 0, 8.0e-4]]}
  st: {material: g, shape: multisphere, stl: {file: fuzz/data/tetra_mm.stl, scale: 1.0e-3, spheres: 4, min_radius: 0, fidelity: 0.1}}
insert:
  - {particles: ax, count: 3, orientation: [1, 0, 0, 0], region: {type: box, min: [0, 0, 0], max: [0.05, 0.05, 0.05]}}
  - {particles: tri, count: 3, orientation: random, region: {type: box, min: [0, 0, 0], max: [0.05, 0.05, 0.05]}}
  - {particles: lst, at: [[0, 0, 0.1], [0, 0, 0.11]], orientations: [[1, 0, 0, 0], [0, 1, 0, 0]], angular_velocities: [0, 0, 1]}
  - {particles: st, at: [[0, 0.05, 0.1]], sizes: [0.01]}
stages:
  - {name: a, duration: 0.01}
  - {name: b, until: {kinetic_energy_below: 1.0e-7, min_time: 0.001, max_time: 0.02}}

