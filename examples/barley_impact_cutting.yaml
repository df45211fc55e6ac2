# Impact cutting of a bonded barley kernel in three positions: the test of
# examples/maize_impact_cutting.yaml (read its header: the rig, the reading
# of the paper's l and alpha, the positions) with the barley values of
# Table 1 of Kruszelnicka et al.'s disc-crusher paper ("Justification of the
# Design and Operating Parameters of the Improved Disc Grain Crusher";
# docs/references.md). Table 2 measured for barley 69.1 +/- 6.6
# (horizontal), 18.7 +/- 4.4 (lateral) and 95.9 +/- 6.7 N (vertical).
#
# The kernel: an ellipsoid of 9.0 x 3.6 x 2.8 mm (the paper gives no shape:
# a barley kernel's usual length, width and thickness) packed with spheres
# of 0.5 mm, neighbours within 0.05 mm bonded. Table 1 gives no barley-steel
# restitution: 0.4, as for maize and wheat on steel. Bond radius 1 of the
# sphere and k_n = 2e11 Pa/m (k_s half of it): not calibrated; what it
# measures against the paper is in docs/comminution.md ("Impact cutting").
# Pads 8 mm wide.
simulation: {name: barley-impact-cutting, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  barley: {density: 1250, youngs_modulus: 39.2e6, poisson_ratio: 0.32}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [barley, barley], restitution: 0.35, static_friction: 0.26}
  - {between: [barley, steel], restitution: 0.4, static_friction: 0.51, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: constant_torque}
particles:
  kernel:
    material: barley
    shape: multisphere
    packing: {ellipsoid: [9.0e-3, 3.6e-3, 2.8e-3], sphere_diameter: 0.5e-3, seed: 1}
    bonds: {normal_stiffness: 2.0e11, shear_stiffness: 1.0e11, radius_fraction: 1.0, gap: 5.0e-5,
            tensile_strength: 3.1e6, shear_strength: 3.1e6}
# The moving pad's edge starts 0.1 mm above the kernel where it first meets
# it: start_height = kernel top + 0.1 mm + (kernel extent along y / 2) tan 30.
walls:
  horizontal: {type: rig, rig: impact_cutter, material: steel, base: [0, -0.04, 0], gap: 1.5e-3,
               angle: 0.5235987756, width: 0.008, length: 0.01, thickness: 0.004, start_height: 0.0040, speed: 4.0}
  lateral: {type: rig, rig: impact_cutter, material: steel, base: [0, 0, 0], gap: 1.5e-3,
            angle: 0.5235987756, width: 0.008, length: 0.01, thickness: 0.004, start_height: 0.0046, speed: 4.0}
  vertical: {type: rig, rig: impact_cutter, material: steel, base: [0, 0.04, 0], gap: 1.5e-3,
             angle: 0.5235987756, width: 0.008, length: 0.01, thickness: 0.004, start_height: 0.0102, speed: 4.0}
# The packing's frame: length along x, width along y, thickness along z.
# Each kernel is centred over the gap (x = 0.75 mm), 0.05 mm above the pad.
insert:
  # horizontal: lying flat, its length across the cutting edge
  - {particles: kernel, orientation: [1, 0, 0, 0], at: [[0.00075, -0.04, 0.00145]]}
  # lateral: on its side (width upright), length across the edge
  - {particles: kernel, orientation: [0.70710678, 0.70710678, 0, 0], at: [[0.00075, 0, 0.00185]]}
  # vertical: standing on its tip, its broad face against the pads' faces
  - {particles: kernel, orientation: [0.70710678, 0, -0.70710678, 0], at: [[0.00075, 0.04, 0.00455]]}
stages:
  - {name: cut, duration: 0.0032}
output: {directory: out/barley-impact-cutting, interval: 0.0002, vtk: true, series: [energy, walls, bonds]}
measure:
  - {type: force_displacement, name: horizontal, wall: horizontal, load_cell: horizontal.fixed_pad, particles: [0]}
  - {type: force_displacement, name: lateral, wall: lateral, load_cell: lateral.fixed_pad, particles: [1]}
  - {type: force_displacement, name: vertical, wall: vertical, load_cell: vertical.fixed_pad, particles: [2]}
