# Inclined-plane test for the corn-steel static friction (Kruszelnicka et
# al., Sec. 2.2 and Table 3, eq. 1: mu = tan(alpha) at the onset of sliding;
# docs/references.md). A 100 x 60 mm steel plate tilts about its lower edge
# at 0.05 rad/s (2.9 deg/s). On it rests a "glued" sample: four corn grains
# side by side in a 2 x 2 block, one rigid body, as the paper glues grains
# together so that the sample slides instead of rolling. It should start to
# slide at alpha = atan(0.22) = 12.4 deg (sliding_angle measurement
# `sliding_glued`). A single model grain would not do: it touches the plate
# with its central sphere only and rocks over onto its side spheres (by
# about 8 deg, at a tilt of 1-2 deg) before it settles and slides.
#
# Values: corn-steel static friction 0.22, the paper's measured value on
# (unpainted) steel (Table 3: tilt angles 10.7, 13.0 and 14.2 deg, mean
# 12.6 deg), restitution 0.48 (Table 4), rolling friction 0.01 (Sec. 3.4).
# (Their calibrated 0.35 of Sec. 3.4 would give 19.3 deg; the tilting plate
# measures the friction directly, so it takes the measured value.) Grain:
# the triaxial ellipsoid of Table 1 (10.65 x 7.85 x 4.88 mm). The glued
# block is written out sphere by sphere: each grain is the 5-sphere triaxial
# clump (centre sphere of radius H/2, the pair touching the length tips and
# the pair touching the width tips; docs/shapes.md), grain centres at
# (+-5.5, +-4.0) mm; the four centre spheres carry it on the plate. Density
# 1300 kg/m3, E = 10.1 MPa, nu = 0.48: the maize of the disc-crusher paper,
# Table 1 (Kruszelnicka et al. give none).
#
# Run time on one thread of the 2-core development machine: see
# docs/examples.md (measured).
simulation: {name: corn-tilting-plate, seed: 4, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  corn: {density: 1300, youngs_modulus: 1.01e7, poisson_ratio: 0.48}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [corn, corn], restitution: 0.81, static_friction: 0.35, dynamic_friction: 0.22, rolling_friction: 0.01}
  - {between: [corn, steel], restitution: 0.48, static_friction: 0.22, rolling_friction: 0.01}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  glued:
    material: corn
    shape: multisphere
    spheres: [[-0.0055, -0.004, 0, 0.00244], [-0.001293, -0.004, 0, 0.001118], [-0.009707, -0.004, 0, 0.001118],
              [-0.0055, -0.001592, 0, 0.001517], [-0.0055, -0.006408, 0, 0.001517],
              [-0.0055, 0.004, 0, 0.00244], [-0.001293, 0.004, 0, 0.001118], [-0.009707, 0.004, 0, 0.001118],
              [-0.0055, 0.006408, 0, 0.001517], [-0.0055, 0.001592, 0, 0.001517],
              [0.0055, -0.004, 0, 0.00244], [0.009707, -0.004, 0, 0.001118], [0.001293, -0.004, 0, 0.001118],
              [0.0055, -0.001592, 0, 0.001517], [0.0055, -0.006408, 0, 0.001517],
              [0.0055, 0.004, 0, 0.00244], [0.009707, 0.004, 0, 0.001118], [0.001293, 0.004, 0, 0.001118],
              [0.0055, 0.006408, 0, 0.001517], [0.0055, 0.001592, 0, 0.001517]]
walls:
  plate:
    type: rig
    rig: tilting_plate
    material: steel
    length: 0.1              # along x; the pivot is the lower edge at x = +0.05
    width: 0.06
    tilt_rate: 0.05
    max_angle: 0.3
    tilt_stage: tilt
insert:
  - {particles: glued, orientation: [1, 0, 0, 0], at: [[-0.03, 0, 0.00245]]}
stages:
  - {name: rest, duration: 0.2}
  - {name: tilt, duration: 5.0}
output: {directory: out/corn-tilting-plate, interval: 0.02, vtk: true, series: [energy, walls], plots: true}
measure:
  # onset when the block has slid 0.05 mm: about 0.25 deg after alpha = atan(mu) at this rate
  - {type: sliding_angle, name: sliding_glued, wall: plate, particles: [0], displacement_threshold: 5.0e-5, reference: {value: 12.6, uncertainty: 1.8}}
