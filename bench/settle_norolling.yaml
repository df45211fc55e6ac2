# "settle" benchmark without rolling resistance: bench/settle.yaml with its
# rolling model and rolling friction removed, the counterpart of the LAMMPS
# pair granular deck in the peer benchmark (LAMMPS has no constant-torque
# rolling). 20,000 spheres, d = 2 mm, poured at rest into a 0.1 x 0.1 x 0.2 m
# box and settled for 20,000 steps of 1.9e-5 s. grist_settle_bench ignores
# the output section; `grist run` of this file writes the settled bed's
# particles.csv that `bench/settle_scaling.py --settled` tiles.
simulation: {name: settle-bench, seed: 1, gravity: [0, 0, -9.81], timestep: 1.9e-5}
materials:
  bead: {density: 1500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [bead, bead], restitution: 0.5, static_friction: 0.5}
contact_model: {normal: hertz_mindlin, damping: tsuji}
particles:
  sphere: {material: bead, shape: sphere, diameter: 2.0e-3}
walls:
  box: {type: box, min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.2], material: bead}
insert:
  - {particles: sphere, count: 20000, region: {type: box, min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.06]}}
stages:
  - {name: settle, duration: 0.38}
output: {directory: out-settle-norolling, interval: 0.38, vtk: false, plots: false, series: [particles], particles_layout: single}
measure:
  - {type: packing_fraction, region: {type: box, min: [-0.04, -0.04, 0.004], max: [0.04, 0.04, 0.010]}}
  - {type: bed_height}
