# "settle" benchmark (issue: sphere engine). 20,000 spheres, d = 2 mm, poured
# at rest into a 0.1 x 0.1 x 0.2 m box and settled for 20,000 steps of
# 1.9e-5 s, with the peers' damping convention so the numbers compare with
# LIGGGHTS 3.8 on the same machine.
simulation: {name: settle-bench, seed: 1, gravity: [0, 0, -9.81], timestep: 1.9e-5}
materials:
  bead: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [bead, bead], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: constant_torque, damping: tsuji}
particles:
  sphere: {material: bead, shape: sphere, diameter: 2.0e-3}
walls:
  box: {type: box, min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.2], material: bead}
insert:
  - {particles: sphere, count: 20000, region: {type: box, min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.06]}}
stages:
  - {name: settle, duration: 0.38}
measure:
  - {type: packing_fraction, region: {type: box, min: [-0.04, -0.04, 0.004], max: [0.04, 0.04, 0.010]}}
  - {type: bed_height}
