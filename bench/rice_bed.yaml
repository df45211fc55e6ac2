# A settled bed of 5,000 seed 004 rice grains (11 spheres each, the grain of
# bench/rice_settle.yaml) for the multi-sphere pair loop in a bed rather than
# in free fall. Young's modulus E/100 (2 MPa) as the wedge-hopper examples
# (a time step ten times longer), so the bed settles in a few minutes:
#
#   build/apps/grist/grist run bench/rice_bed.yaml          # once: ~0.35 s simulated
#   build/bench/grist_settle_bench bench/rice_bed.yaml --steps 4000 \
#       --from out/rice-bed-bench/checkpoints/checkpoint_<step>.grist
#
# The second command times steps of the settled bed (docs/performance.md).
simulation: {name: rice-bed-bench, seed: 4, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  rice: {density: 1574, youngs_modulus: 2.0e6, poisson_ratio: 0.2}
  plexiglas: {density: 1180, youngs_modulus: 3.2e9, poisson_ratio: 0.35}
interactions:
  - {between: [rice, rice], restitution: 0.5, static_friction: 0.425, rolling_friction: 0.3}
  - {between: [rice, plexiglas], restitution: 0.5, static_friction: 0.2, rolling_friction: 0.3}
contact_model: {normal: hertz_mindlin, rolling: epsd, rolling_radius: minimum}
particles:
  grain:
    material: rice
    shape: multisphere
    axisymmetric: {length: {distribution: uniform, min: 6.2e-3, max: 7.3e-3}, aspect_ratio: 3.5, spheres: 11}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.08, 0.04, 0.2], material: plexiglas}
insert:
  - {particles: grain, count: 5000, velocity: [0, 0, -0.5], region: {type: box, min: [0, 0, 0], max: [0.08, 0.04, 0.2]}}
stages:
  # 5,000 grains of 19.7 mg at 1 cm/s: 4.9e-6 J
  - {name: settle, until: {kinetic_energy_below: 5.0e-6, min_time: 0.2, max_time: 0.8}}
output: {directory: out/rice-bed-bench, interval: 0.1, vtk: false, checkpoint: {interval: 10.0, keep: 1}}
