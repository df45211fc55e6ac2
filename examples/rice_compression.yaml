# Compression of one rice grain between a steel plate and a piston (the
# comminution-software paper, Sec. 3, Fig. 7a and Tables 2-3; the rupture
# energy and its mass-specific form of Kruszelnicka et al., eq. 5-6;
# docs/references.md). The grain lies flat on the plate; the piston comes
# down at the paper's 0.005 m/s, touches the grain after 0.1 mm and
# compresses it by 0.3 mm (20 % of its height). The force_displacement
# measurement gives the force against the piston's travel from contact, the
# peak force, the work W = integral F dD (eq. 5) and W per grain mass (eq. 6).
#
# Values, the comminution-software paper: grain size and shape, Table 2
# (sieve size W = 1.91 mm, horizontal aspect ratio 3.5, vertical 0.8, so
# L x W x H = 6.685 x 1.91 x 1.528 mm, here a triaxial ellipsoid of 9
# spheres), E = 143.66 MPa, nu = 0.4 (Table 2); grain-wall static and
# dynamic friction 0.2123 and 0.1610, restitution 0.5 (Table 3). The grain
# weighs what the ellipsoid would at 1574 kg/m3 (Markauskas et al.'s rice;
# the paper gives only the bulk density, 750 kg/m3): 1.608e-5 kg.
#
# Two departures, both forced: the paper's piston is a 100 kg mass under
# gravity, which crushes the grain; grist has no breakage model, so its
# 981 N would press the intact model grain flatter than its own height.
# Here the piston is speed-driven at the paper's 0.005 m/s and stops after a
# set stroke. And without rupture, the energy is that up to the end of the
# stroke, not the rupture energy (for comparison: Kruszelnicka et al.,
# Table 5, give a median rupture energy of 1334 J/kg for rice of 1.50-1.60 mm
# height).
#
# Check by hand (docs/experiments_lab_tests.md): the grain first meets plate
# and piston with its central sphere (radius H/2 = 0.764 mm), two equal
# Hertz contacts in series, F = (4/3) E* sqrt(H/2) (D/2)^1.5 with
# E* = 170.9 MPa; grist follows it up to D = 0.08 mm. Beyond, the spheres
# beside the central one touch too and the grain stiffens: 25 N at 0.3 mm,
# 2.3 times the one-sphere force.
#
# Run time on one thread of the 2-core development machine: see
# docs/examples.md (measured).
simulation: {name: rice-compression, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  rice: {density: 1574, youngs_modulus: 1.4366e8, poisson_ratio: 0.4}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [rice, rice], restitution: 0.1, static_friction: 0.8, dynamic_friction: 0.161, rolling_friction: 0.3}
  - {between: [rice, steel], restitution: 0.5, static_friction: 0.2123, dynamic_friction: 0.161}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  rice:
    material: rice
    shape: multisphere
    triaxial: {length: 6.685e-3, width: 1.91e-3, height: 1.528e-3, spheres: 9}
    grain_mass: 1.608e-5
walls:
  press:
    type: rig
    rig: piston_press
    material: steel
    plate_radius: 0.01
    piston_radius: 0.008
    piston_height: 0.001628   # the grain's top (H = 1.528 mm) + 0.1 mm
    speed: 0.005              # the paper's descent speed, m/s
    stroke: 0.0004            # 0.1 mm to contact + 0.3 mm of compression
    press_stage: press
insert:
  - {particles: rice, orientation: [1, 0, 0, 0], at: [[0, 0, 0.000764]]}
stages:
  - {name: rest, duration: 0.01}
  - {name: press, duration: 0.082}
output: {directory: out/rice-compression, interval: 0.002, vtk: false, series: [energy, walls], plots: true}
measure:
  - {type: force_displacement, name: compression, wall: press, particles: [0]}
