# Breakage probability of corn grains by impact at set specific energies,
# after "Breakage probability of corn and rice grains" style single-particle
# tests: the Tavares model with the parameters of Kruszelnicka et al.
# (docs/references.md#kruszelnicka-et-al): the median fracture energy of
# their eq. (4) with their Table 6 (e_inf = 26.87 J/kg, d0 = 12.56 mm,
# phi = 2.75, k_p = 53.43 MPa, k_st = 230 GPa) and, per size class, the
# sigma of their Table 5. Their e50 come from compression tests; here each
# grain is shot once at a steel target, the impact-load-cell form of the
# drop weight test: a grain that hits at speed v takes the loading work
# m v^2 / 2 times its share of the contact compliance (0.99972 for corn on
# steel, docs/physics.md "Breakage"), so e = 0.99972 v^2 / 2.
#
# Four size classes (spheres of uniform diameter within each), three
# energies each, 0.5, 1 and 2 times e50 at the class's middle size:
#   class       e50(mid)   e (J/kg) at 0.5 / 1 / 2 x e50   v (m/s)
#   4.0-4.5 mm     555.7    277.8 /  555.7 / 1111.4          23.58 / 33.34 / 47.15
#   4.5-5.0 mm     416.3    208.2 /  416.3 /  832.7          20.41 / 28.86 / 40.81
#   5.0-5.5 mm     322.6    161.3 /  322.6 /  645.3          17.96 / 25.41 / 35.93
#   above 5.5 mm (taken as 5.5-6.0)   257.2    128.6 /  257.2 /  514.3          16.04 / 22.68 / 32.08
#
# results.json's breakage.by_template gives each group's fraction broken;
# the expected fraction is eq. (3) averaged over the class's sizes
# (tests/verification/test_example_corn_drop_weight.cpp checks it within
# three binomial standard errors). The grain stiffness is the k_p of
# Table 6 as Young's modulus (an assumption; the paper gives no modulus);
# the progeny's t10 (10 %) is assumed, the paper gives none.
simulation: {name: corn-drop-weight, seed: 21, gravity: [0, 0, 0], timestep: 2.5e-7,
             domain: {min: [-0.02, -0.02, -0.02], max: [1.58, 0.14, 0.06]}}
materials:
  corn: {density: 1300, youngs_modulus: 53.43e6, poisson_ratio: 0.4}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [corn, corn], restitution: 0.81, static_friction: 0.35}
  - {between: [corn, steel], restitution: 0.48, static_friction: 0.35}
contact_model: {normal: hertz_mindlin}
particles:
  c40_low:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.004, max: 0.0045}
    breakage: &c40
      tavares: {e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.94494, k_p: 53.43e6, k_st: 230e9, gamma: 5}
      t10: {max: 0.1}
      fragments: {minimum_size: 1e-3}
  c40_mid:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.004, max: 0.0045}
    breakage: *c40
  c40_high:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.004, max: 0.0045}
    breakage: *c40
  c45_low:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.0045, max: 0.005}
    breakage: &c45
      tavares: {e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.685, k_p: 53.43e6, k_st: 230e9, gamma: 5}
      t10: {max: 0.1}
      fragments: {minimum_size: 1e-3}
  c45_mid:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.0045, max: 0.005}
    breakage: *c45
  c45_high:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.0045, max: 0.005}
    breakage: *c45
  c50_low:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.005, max: 0.0055}
    breakage: &c50
      tavares: {e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.60124, k_p: 53.43e6, k_st: 230e9, gamma: 5}
      t10: {max: 0.1}
      fragments: {minimum_size: 1e-3}
  c50_mid:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.005, max: 0.0055}
    breakage: *c50
  c50_high:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.005, max: 0.0055}
    breakage: *c50
  c55_low:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.0055, max: 0.006}
    breakage: &c55
      tavares: {e_inf: 26.87, d0: 12.56e-3, phi: 2.75, sigma: 0.65947, k_p: 53.43e6, k_st: 230e9, gamma: 5}
      t10: {max: 0.1}
      fragments: {minimum_size: 1e-3}
  c55_mid:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.0055, max: 0.006}
    breakage: *c55
  c55_high:
    material: corn
    shape: sphere
    diameter: {distribution: uniform, min: 0.0055, max: 0.006}
    breakage: *c55
walls:
  target: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
insert:
  - {particles: c40_low, count: 120, velocity: [0, 0, -23.5765],
     region: {type: box, min: [0.00, 0, 0.0003], max: [0.12, 0.12, 0.0049]}}
  - {particles: c40_mid, count: 120, velocity: [0, 0, -33.3423],
     region: {type: box, min: [0.13, 0, 0.0003], max: [0.25, 0.12, 0.0049]}}
  - {particles: c40_high, count: 120, velocity: [0, 0, -47.1531],
     region: {type: box, min: [0.26, 0, 0.0003], max: [0.38, 0.12, 0.0049]}}
  - {particles: c45_low, count: 120, velocity: [0, 0, -20.4073],
     region: {type: box, min: [0.39, 0, 0.0003], max: [0.51, 0.12, 0.0054]}}
  - {particles: c45_mid, count: 120, velocity: [0, 0, -28.8603],
     region: {type: box, min: [0.52, 0, 0.0003], max: [0.64, 0.12, 0.0054]}}
  - {particles: c45_high, count: 120, velocity: [0, 0, -40.8146],
     region: {type: box, min: [0.65, 0, 0.0003], max: [0.77, 0.12, 0.0054]}}
  - {particles: c50_low, count: 120, velocity: [0, 0, -17.9645],
     region: {type: box, min: [0.78, 0, 0.0003], max: [0.90, 0.12, 0.0059]}}
  - {particles: c50_mid, count: 120, velocity: [0, 0, -25.4056],
     region: {type: box, min: [0.91, 0, 0.0003], max: [1.03, 0.12, 0.0059]}}
  - {particles: c50_high, count: 120, velocity: [0, 0, -35.9289],
     region: {type: box, min: [1.04, 0, 0.0003], max: [1.16, 0.12, 0.0059]}}
  - {particles: c55_low, count: 120, velocity: [0, 0, -16.0387],
     region: {type: box, min: [1.17, 0, 0.0003], max: [1.29, 0.12, 0.0064]}}
  - {particles: c55_mid, count: 120, velocity: [0, 0, -22.6822],
     region: {type: box, min: [1.30, 0, 0.0003], max: [1.42, 0.12, 0.0064]}}
  - {particles: c55_high, count: 120, velocity: [0, 0, -32.0774],
     region: {type: box, min: [1.43, 0, 0.0003], max: [1.55, 0.12, 0.0064]}}
stages:
  # Past the deepest compression of the slowest grains (about 60 us).
  - {name: impact, duration: 3.0e-4}
output: {directory: out/corn-drop-weight, interval: 1.0e-4, vtk: true, series: [energy, contacts]}
