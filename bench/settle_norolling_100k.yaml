# "settle" benchmark without rolling resistance at five times the floor area
# (the hot-path issue's 100,000-sphere row): bench/settle_norolling.yaml with
# the box and the insertion region 0.2236 m square. Its LAMMPS counterpart is
# the peer deck run with -var N 100000 -var L 0.2236.
simulation: {name: settle-bench, seed: 1, gravity: [0, 0, -9.81], timestep: 1.9e-5}
materials:
  bead: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [bead, bead], restitution: 0.5, static_friction: 0.5}
contact_model: {normal: hertz_mindlin, damping: tsuji}
particles:
  sphere: {material: bead, shape: sphere, diameter: 2.0e-3}
walls:
  box: {type: box, min: [-0.1118, -0.1118, 0], max: [0.1118, 0.1118, 0.2], material: bead}
insert:
  - {particles: sphere, count: 100000, region: {type: box, min: [-0.1118, -0.1118, 0], max: [0.1118, 0.1118, 0.06]}}
stages:
  - {name: settle, duration: 0.38}
measure:
  - {type: packing_fraction, region: {type: box, min: [-0.09, -0.09, 0.004], max: [0.09, 0.09, 0.010]}}
  - {type: bed_height}
