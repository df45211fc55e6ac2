# Regression scenario: 27 beads dropped on a floor from a lattice with
# distinct velocities; a few hundred collisions with friction, rolling
# resistance and walls in 3,000 steps. Short enough that round-off does not
# grow into chaos, long enough that every slot of the contact law acts.
simulation: {name: bouncing-beads, seed: 3, gravity: [0, 0, -9.81], timestep: 2.0e-6}
materials:
  bead: {density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
  wall: {density: 7800, youngs_modulus: 2.0e9, poisson_ratio: 0.3}
interactions:
  - {between: [bead, bead], restitution: 0.6, static_friction: 0.5, dynamic_friction: 0.4, rolling_friction: 0.05}
  - {between: [bead, wall], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  bead: {material: bead, shape: sphere, diameter: 2.0e-3}
walls:
  box: {type: box, min: [0, 0, 0], max: [0.008, 0.008, 0.02], material: wall}
insert:
  - particles: bead
    at: [[0.0015, 0.0015, 0.0011], [0.0040, 0.0015, 0.0011], [0.0065, 0.0015, 0.0011],
         [0.0015, 0.0040, 0.0011], [0.0040, 0.0040, 0.0011], [0.0065, 0.0040, 0.0011],
         [0.0015, 0.0065, 0.0011], [0.0040, 0.0065, 0.0011], [0.0065, 0.0065, 0.0011],
         [0.0016, 0.0014, 0.0035], [0.0041, 0.0016, 0.0035], [0.0064, 0.0014, 0.0035],
         [0.0014, 0.0041, 0.0035], [0.0040, 0.0039, 0.0035], [0.0066, 0.0041, 0.0035],
         [0.0016, 0.0064, 0.0035], [0.0039, 0.0066, 0.0035], [0.0064, 0.0065, 0.0035],
         [0.0015, 0.0015, 0.0060], [0.0040, 0.0015, 0.0060], [0.0065, 0.0015, 0.0060],
         [0.0015, 0.0040, 0.0060], [0.0040, 0.0040, 0.0060], [0.0065, 0.0040, 0.0060],
         [0.0015, 0.0065, 0.0060], [0.0040, 0.0065, 0.0060], [0.0065, 0.0065, 0.0060]]
    velocities: [[0.1, 0, -0.2], [0, 0.1, -0.2], [-0.1, 0, -0.2], [0, -0.1, -0.2], [0.05, 0.05, -0.3],
                 [-0.05, 0.05, -0.1], [0.05, -0.05, -0.1], [-0.05, -0.05, -0.3], [0, 0, -0.4],
                 [0.2, 0, 0], [0, 0.2, 0], [-0.2, 0, 0], [0, -0.2, 0], [0.1, 0.1, 0.1],
                 [-0.1, 0.1, 0.1], [0.1, -0.1, 0.1], [-0.1, -0.1, 0.1], [0, 0, 0.2],
                 [0.3, 0.1, -0.5], [0.1, 0.3, -0.5], [-0.3, 0.1, -0.5], [0.1, -0.3, -0.5], [0, 0, -0.6],
                 [-0.1, 0.3, -0.5], [0.3, -0.1, -0.5], [-0.3, -0.3, -0.5], [0.2, 0.2, -0.5]]
    angular_velocities: [0, 0, 50]
stages:
  - {name: bounce, duration: 6.0e-3}
