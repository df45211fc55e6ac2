# Impact cutting of a bonded maize kernel in three positions (Kruszelnicka
# et al.'s disc-crusher paper, "Justification of the Design and Operating
# Parameters of the Improved Disc Grain Crusher", Fig. 5-6 and Table 2;
# docs/references.md, docs/comminution.md "Impact cutting").
#
# The lab test: a fixed and a moving impact pad, 1.5 mm apart at 30 deg, the
# moving pad at 4 m/s; the load cell under the fixed pad records the maximum
# force, with the kernel lying flat (horizontal), on its side (lateral) and
# standing (vertical). Table 2 measured for maize 273.2 +/- 14.1,
# 92.4 +/- 12.4 and 164.8 +/- 13.0 N (the paper's STAR-CCM+ model 265.2,
# 88.8, 159.9 N).
#
# The rig (impact_cutter, docs/rigs.md): a guillotine shear. The fixed pad's
# top face carries the kernel across its cutting edge; the moving pad's
# cutting face runs 1.5 mm (gap) beyond that edge and its edge is raked at
# 30 deg (angle), so the cut runs along the edge as the pad comes down. The
# paper draws the pads only in a scheme: this reading of l and alpha is
# grist's (docs/rigs.md).
#
# The kernel: an ellipsoid of 12 x 8 x 5 mm (the paper gives no shape)
# packed with 480 spheres of 0.8 mm (solid fraction 0.51), neighbours within
# 0.08 mm bonded (1,541 bonds). Table 1: density, E, Poisson's ratio,
# restitution, friction, strengths 2.4 MPa in tension and shear. The bond
# radius and stiffness are what the paper leaves open. The calibration study
# examples/studies/maize_bond_calibration.yaml (20 runs) finds the largest
# horizontal force at bond radius 1 of the sphere, 22.8 N at k_n = 1e10 Pa/m,
# a twelfth of the lab's: no radius and stiffness reach it
# (docs/comminution.md, "Impact cutting", says why). The values below are
# radius 1 and k_n = 4.59e10 Pa/m (22.4 N), k_s half of it.
#
# Each position is its own rig, 40 mm apart along y, with one kernel; the
# measurements `horizontal`, `lateral` and `vertical` give each position's
# maximum force on the fixed pad (the load cell) in results.json.
simulation: {name: maize-impact-cutting, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  maize: {density: 1300, youngs_modulus: 10.1e6, poisson_ratio: 0.48}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [maize, maize], restitution: 0.37, static_friction: 0.23}
  - {between: [maize, steel], restitution: 0.4, static_friction: 0.48, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: constant_torque}
particles:
  kernel:
    material: maize
    shape: multisphere
    packing: {ellipsoid: [12.0e-3, 8.0e-3, 5.0e-3], sphere_diameter: 0.8e-3, seed: 1}
    bonds: {normal_stiffness: 4.59e10, shear_stiffness: 2.3e10, radius_fraction: 1.0, gap: 8.0e-5,
            tensile_strength: 2.4e6, shear_strength: 2.4e6}
# The moving pad's edge starts 0.1 mm above the kernel where it first meets
# it: start_height = kernel top + 0.1 mm + (kernel extent along y / 2) tan 30.
walls:
  horizontal: {type: rig, rig: impact_cutter, material: steel, base: [0, -0.04, 0], gap: 1.5e-3,
               angle: 0.5235987756, width: 0.012, length: 0.01, thickness: 0.004, start_height: 0.0076, speed: 4.0}
  lateral: {type: rig, rig: impact_cutter, material: steel, base: [0, 0, 0], gap: 1.5e-3,
            angle: 0.5235987756, width: 0.012, length: 0.01, thickness: 0.004, start_height: 0.0097, speed: 4.0}
  vertical: {type: rig, rig: impact_cutter, material: steel, base: [0, 0.04, 0], gap: 1.5e-3,
             angle: 0.5235987756, width: 0.012, length: 0.01, thickness: 0.004, start_height: 0.0146, speed: 4.0}
# The packing's frame: length along x, width along y, thickness along z.
# Each kernel is centred over the gap (x = 0.75 mm), 0.05 mm above the pad.
insert:
  # horizontal: lying flat, its length across the cutting edge
  - {particles: kernel, orientation: [1, 0, 0, 0], at: [[0.00075, -0.04, 0.00255]]}
  # lateral: on its side (width upright), length across the edge
  - {particles: kernel, orientation: [0.70710678, 0.70710678, 0, 0], at: [[0.00075, 0, 0.00405]]}
  # vertical: standing on its tip, its broad face against the pads' faces
  - {particles: kernel, orientation: [0.70710678, 0, -0.70710678, 0], at: [[0.00075, 0.04, 0.00605]]}
stages:
  - {name: cut, duration: 0.0047}
output: {directory: out/maize-impact-cutting, interval: 0.0002, vtk: true, series: [energy, walls, bonds]}
measure:
  - {type: force_displacement, name: horizontal, wall: horizontal, load_cell: horizontal.fixed_pad, particles: [0]}
  - {type: force_displacement, name: lateral, wall: lateral, load_cell: lateral.fixed_pad, particles: [1]}
  - {type: force_displacement, name: vertical, wall: vertical, load_cell: vertical.fixed_pad, particles: [2]}
