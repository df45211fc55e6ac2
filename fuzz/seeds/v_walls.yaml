simulation: {name: v, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  g: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  s: {density: 7800, shear_modulus: 8.0e10, poisson_ratio: 0.25}
interactions:
  - {between: [g, g], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
  - {between: [g, s], restitution: 0.6, static_friction: 0.3, dynamic_friction: 0.2}

particles:
  b: {material: g, shape: sphere, diameter: 2.0e-3}
walls:
  p: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: s, motion: {type: oscillate, amplitude: 1.0e-3, frequency: 10, direction: [0, 0, 1], phase: 0.5}}
  c: {type: cone, base: [0, 0, 0.05], axis: [0, 0, 1], length: 0.04, radius_base: 0, radius_top: 0.03, side: outside, caps: top, material: s}
  d: {type: disc, centre: [0, 0, 0.1], normal: [0, 0, -1], radius: 0.05, inner_radius: 0.01, material: s,
      driven: {axis: [0, 0, 1], mass: 1.0, force: -10, gravity: false, max_speed: 1, target_force: 5, servo_gain: 1.0e-3}}
  cyl: {type: cylinder, radius: 0.1, length: 0.2, caps: both, material: s,
        motion: [{type: rotate, axis: [0, 0, 1], point: [0, 0, 0], angular_velocity: 1, ramp: 0.1, start: 0.1, stop: 1},
                 {type: translate, velocity: [0, 0, 0.01]},
                 {type: table, times: [0, 0.1, 0.2], positions: [[0, 0, 0], [0, 0, 0.01], [0, 0, 0]]},
                 {type: table, times: [0, 0.1], velocities: [[0, 0, 0], [0, 0, 0.01]]}],
        motion_stage: b}
  belt: {type: box, min: [-1, -1, -1], max: [1, 1, 1], material: s, motion: {type: conveyor, velocity: [0.1, 0, 0]}}
  m: {type: mesh, file: fuzz/data/tetra_mm.stl, scale: 1.0e-3, rotate: {axis: [0, 0, 1], angle: 0.5}, translate: [0, 0, 0.2], material: s}
insert:
  - {particles: b, count: 10, region: {type: box, min: [-0.02, -0.02, 0.01], max: [0.02, 0.02, 0.04]}}
stages:
  - {name: a, duration: 0.01}
  - {name: b, until: {kinetic_energy_below: 1.0e-7, min_time: 0.001, max_time: 0.02}}

