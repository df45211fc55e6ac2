simulation: {name: v, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  s: {density: 7800, shear_modulus: 8.0e10, poisson_ratio: 0.25}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
  - {between: [g, s], restitution: 0.6, static_friction: 0.3, dynamic_friction: 0.2}

particles:
  n: {material: g, shape: sphere, diameter: {distribution: normal, mean: 2.0e-3, std: 2.0e-4, min: 1.5e-3, max: 2.5e-3}}
  l: {material: g, shape: sphere, diameter: {distribution: lognormal, median: 2.0e-3, sigma: 0.2}}
  r: {material: g, shape: sphere, diameter: {distribution: rosin_rammler, d63: 2.0e-3, n: 4}}
  t: {material: g, shape: sphere, diameter: {distribution: table, sizes: [1.0e-3, 2.0e-3, 3.0e-3], mass_fractions: [0.2, 0.5, 0.3]}}
  u: {material: g, shape: sphere, diameter: {distribution: table, sizes: [1.0e-3, 2.0e-3], number_fractions: [0.5, 0.5]}}
insert:
  - {particles: n, count: 10, region: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}
  - {particles: l, mass: 1.0e-4, region: {type: cylinder, base: [0, 0, 0.03], axis: [0, 0, 1], radius: 0.01, length: 0.01}}
  - {particles: r, rate: {particles_per_second: 100}, start: 0.001, stop: 0.005, count: 5, region: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}
  - {particles: t, rate: {kg_per_second: 0.01}, total_mass: 1.0e-3, region: {type: box, min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}
  - {particles: u, at: [[0.01, 0.01, 0.05], [0.01, 0.01, 0.06]], velocities: [[0, 0, -1], [0, 0, 0]], diameters: [1.0e-3, 2.0e-3]}
stages:
  - {name: a, duration: 0.01}
  - {name: b, until: {kinetic_energy_below: 1.0e-7, min_time: 0.001, max_time: 0.02}}

