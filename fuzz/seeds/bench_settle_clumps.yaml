# "settle-clumps" benchmark (issue: multi-sphere grains): the "settle"
# benchmark with 5,000 rigid clumps of 4 spheres (d = 2 mm) whose centres sit
# on a regular tetrahedron of edge 1 mm.
simulation: {name: settle-clumps-bench, seed: 1, gravity: [0, 0, -9.81], timestep: 1.9e-5}
materials:
  bead: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [bead, bead], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: constant_torque, damping: tsuji}
particles:
  tetra:
    material: bead
    shape: multisphere
    spheres: [[3.5355339e-4, 3.5355339e-4, 3.5355339e-4, 1.0e-3], [3.5355339e-4, -3.5355339e-4, -3.5355339e-4, 1.0e-3],
              [-3.5355339e-4, 3.5355339e-4, -3.5355339e-4, 1.0e-3], [-3.5355339e-4, -3.5355339e-4, 3.5355339e-4, 1.0e-3]]
walls:
  box: {type: box, min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.2], material: bead}
insert:
  - {particles: tetra, count: 5000, region: {type: box, min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.06]}}
stages:
  - {name: settle, duration: 0.38}
