# A bonded wheat kernel built by a dense random packing, crushed between two
# steel plates ("Justification of the Design and Operating Parameters of
# the Improved Disc Grain Crusher", Table 1 wheat values; docs/references.md,
# docs/comminution.md "Bonded-sphere grains").
#
# The kernel: the paper gives no kernel shape, so an ellipsoid of
# 6.5 x 3.5 x 3.0 mm (a wheat kernel's length, width and thickness) is
# filled with equal spheres of 0.5 mm by `packing:` (docs/scenario.md,
# "Random packing"): random centres, overlaps removed, every sphere inside
# the ellipsoid; grist check prints the count and the solid fraction.
# Neighbours whose surfaces are within 0.05 mm (a tenth of a sphere) are
# bonded. Strengths: Table 1, 2.2 MPa in tension and in shear; density, E,
# Poisson's ratio 0.5 (accepted: Hertz-Mindlin is regular there),
# restitution and friction: Table 1, wheat on steel 0.554 and rolling 0.05.
#
# The bond radius and stiffness are what the paper leaves open, and they are
# NOT calibrated here: radius 0.3 of the sphere, normal stiffness 1e11 Pa/m
# (about five times E over the sphere diameter, as the maize example),
# shear stiffness half of it.
#
# The test: the kernel lies flat on the plate; the piston comes down at
# 0.05 m/s and compresses it by up to 1 mm. force_displacement gives the
# peak (rupture) force; results.json 'bonds' the broken bonds and the
# fragments.
simulation: {name: bonded-wheat-kernel, seed: 11, gravity: [0, 0, -9.81], timestep: {auto: 0.25},
             domain: {min: [-0.02, -0.02, -0.002], max: [0.02, 0.02, 0.008]}}
materials:
  wheat: {density: 1320, youngs_modulus: 21.2e6, poisson_ratio: 0.5}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [wheat, wheat], restitution: 0.32, static_friction: 0.26}
  - {between: [wheat, steel], restitution: 0.4, static_friction: 0.554, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: constant_torque}
particles:
  kernel:
    material: wheat
    shape: multisphere
    packing: {ellipsoid: [6.5e-3, 3.5e-3, 3.0e-3], sphere_diameter: 0.5e-3, seed: 1}
    bonds: {normal_stiffness: 1.0e11, shear_stiffness: 5.0e10, radius_fraction: 0.3, gap: 5.0e-5,
            tensile_strength: 2.2e6, shear_strength: 2.2e6}
walls:
  press:
    type: rig
    rig: piston_press
    material: steel
    plate_radius: 0.008
    piston_radius: 0.006
    piston_height: 0.0031      # the kernel's top (3.0 mm) + 0.1 mm
    speed: 0.05
    stroke: 0.0011             # 0.1 mm to contact + 1 mm of compression
    press_stage: press
insert:
  # Lying flat: the packing's principal frame has the length along x and
  # the thickness along z; its centre 1.51 mm above the plate.
  - {particles: kernel, orientation: [1, 0, 0, 0], at: [[0, 0, 0.00151]]}
stages:
  - {name: rest, duration: 0.002}
  - {name: press, duration: 0.022}
output: {directory: out/bonded-wheat-kernel, interval: 0.002, vtk: true, series: [energy, walls, bonds]}
measure:
  - {type: force_displacement, name: compression, wall: press}
