# Loose bulk density of corn (Kruszelnicka et al., Sec. 3.1: the grain model
# was checked by a bulk-density calibration in a cylindrical container;
# rho_B = (m2 - m1)/V, the comminution-software paper, eq. 3;
# docs/references.md). Corn grains are poured into a 250 cm3 steel measuring
# cylinder (70 mm across, 65 mm tall) until it overflows, then settle; the
# bulk_density measurement weighs the grains inside the struck-off volume.
#
# Values, Kruszelnicka et al.: grain shape from Table 1 (L x W x H =
# 10.65 x 7.85 x 4.88 mm, a triaxial ellipsoid of 9 spheres), the
# calibrated friction of Sec. 3.4 (static 0.35 grain-grain and grain-wall,
# dynamic 0.22, rolling 0.01) and the restitution of Table 4 (0.81 corn-corn,
# 0.48 corn-steel). They give no grain density or modulus: the maize of the
# disc-crusher paper (Table 1: 1300 kg/m3, E = 10.1 MPa, nu = 0.48) is used,
# on the volume of the 9 spheres (68 % of the ellipsoid). Not the mass of the
# full ellipsoid (grain_mass: 2.777e-4): the clumps nest into each other's
# hollows, so 1,000 of them fit in 250 cm3 (an ellipsoid packing of 0.85,
# impossible for real grains) and that mass gave 1108 kg/m3. The paper's
# calibrated bulk density (its Table 2) is not in the text we have, so the
# measurement has no reference value.
#
# Size of the test: D = 70 mm is 6.6 grain lengths; a wall zone of about
# half a grain is looser, so a larger cylinder would read somewhat denser.
#
# Run time on one thread of the 2-core development machine: see
# docs/examples.md (measured).
simulation: {name: corn-bulk-density, seed: 11, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  corn: {density: 1300, youngs_modulus: 1.01e7, poisson_ratio: 0.48}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [corn, corn], restitution: 0.81, static_friction: 0.35, dynamic_friction: 0.22, rolling_friction: 0.01}
  - {between: [corn, steel], restitution: 0.48, static_friction: 0.35, dynamic_friction: 0.22, rolling_friction: 0.01}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  corn:
    material: corn
    shape: multisphere
    triaxial: {length: 10.65e-3, width: 7.85e-3, height: 4.88e-3, spheres: 9}
walls:
  cyl:
    type: rig
    rig: measuring_cylinder
    material: steel
    volume: 2.5e-4            # 250 cm3
    diameter: 0.07            # so 64.96 mm tall
insert:
  - {particles: corn, rate: {particles_per_second: 2000}, count: 1200, velocity: [0, 0, -0.5],
     region: {type: cylinder, base: [0, 0, 0.075], axis: [0, 0, 1], radius: 0.025, length: 0.05}}
stages:
  - {name: pour, duration: 0.7}
  # settled at about 1 cm/s: 1,000 grains x 2.8e-4 kg x (0.01 m/s)^2 / 2 = 1e-5 J (docs/grain_parameters.md)
  - {name: settle, until: {kinetic_energy_below: 1.0e-5, min_time: 0.1, max_time: 0.6}}
output: {directory: out/corn-bulk-density, interval: 0.05, vtk: true, series: [energy, contacts, walls], plots: true}
measure:
  - {type: bulk_density, name: bulk_density_corn,
     region: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 0.035, length: 0.0649612}}
  - {type: packing_fraction, region: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 0.035, length: 0.0649612}}
