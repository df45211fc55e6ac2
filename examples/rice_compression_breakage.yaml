# Compression breakage of one rice grain under a 100 kg piston, after the
# comminution-software paper (docs/references.md), Sec. 3: the grain and
# contact values of rice_compression.yaml (its Tables 2-3), here with the
# paper's own press, a 100 kg piston under gravity coming down at 0.005 m/s,
# and its Ab-T10 breakage model with its Table 4: reference size 1.91 mm,
# reference minimum specific energy 5410 J/kg, selection function
# coefficient 0.000184573 kg/J, maximum t10 4 %, Gaudin-Schumann fragments,
# minimum size 0.212 mm.
#
# grist takes a particle's size in eq. (1) as its volume-equivalent
# diameter (2.317 mm for this grain: its mass over its density), so its
# minimum specific energy is 5410 x 1.91 / 2.317 = 4460 J/kg
# (docs/physics.md "Breakage"). The grain
# breaks when the work the piston and the plate do on it reaches the
# energy at which eq. (1) meets its own random draw; its fragments are
# spheres (the paper's Rocky splits the grain by Voronoi cells instead).
#
# Results: force_displacement gives the force-displacement curve, the
# rupture point (the first major force drop) and the rupture energy
# (Kruszelnicka et al., eq. 5-6); product_size the product's passing at the
# sieves, t10 against the 1.91 mm feed, the specific energy of the press and
# the PSD error of the paper's eq. (13) where measured values are given.
# The paper's measured PSD is in its Fig. 9-10 only as a chart; none is
# given here.
#
# Measured (one thread): the grain breaks at t = 0.205 s under 252 N after
# 0.85 mm of piston travel from contact, with 4459 J/kg (its eq. (1) met its
# draw at the minimum energy); 37 fragments, 3.7 % fines below 0.212 mm,
# t10 3.7 %, the press's specific energy 1.6 kWh/t. Known limit: the
# fragments grow back to full size under the 981 N piston and lift it,
# 0.081 J of work against it beside the 0.072 J breaking event
# (results.json breakage.relaxation, docs/physics.md "Breakage").
simulation: {name: rice-compression-breakage, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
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
    breakage:
      ab_t10: {reference_size: 1.91e-3, minimum_specific_energy: 5410, selection_coefficient: 0.000184573}
      t10: {max: 0.04}
      fragments: {distribution: gaudin_schumann, minimum_size: 0.212e-3}
walls:
  press:
    type: rig
    rig: piston_press
    material: steel
    plate_radius: 0.01
    piston_radius: 0.008
    piston_height: 0.001628   # the grain's top (H = 1.528 mm) + 0.1 mm
    mass: 100                 # the paper's 100 kg piston under gravity
    max_speed: 0.005          # coming down at its 0.005 m/s
    press_stage: press
insert:
  - {particles: rice, orientation: [1, 0, 0, 0], at: [[0, 0, 0.000764]]}
stages:
  - {name: rest, duration: 0.01}
  - {name: press, duration: 0.22}
output: {directory: out/rice-compression-breakage, interval: 0.005, vtk: true, series: [energy, walls], plots: true}
measure:
  - {type: force_displacement, name: compression, wall: press, particles: [0]}
  - {type: product_size, name: product, sieves: [0.212e-3, 0.5e-3, 0.68e-3, 1.0e-3, 1.46e-3, 2.0e-3, 3.0e-3],
     feed_size: 1.91e-3, walls: [press]}
