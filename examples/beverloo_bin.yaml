# Beverloo's law (Beverloo, Leniger and van de Velde 1961, docs/verification.md):
# 5,250 beads of 2 mm settle in a flat-bottomed steel bin of 36 mm (18 d)
# on a floor with a 12 mm (6 d) hole, closed by a gate. At the start of the
# discharge stage the gate slides away and the beads run out; the
# `discharge` measurement gives the steady mass-flow rate (between 20 % and
# 80 % of what has left by the end), `rho_b` the bulk density in the bin
# before the opening. Beverloo's W = C rho_b sqrt(g) (D0 - k d)^2.5 with
# C = 0.58, k = 1.5 gives 0.0208 kg/s for rho_b = 1490 kg/m3: the reference
# below, with the 15 % of issue 11 as its band. The same bin with a 0.5 s
# discharge stage measured 0.0182 kg/s (-12 %, docs/verification.md).
#
# The contact law is chosen for cost (tests/verification/test_beverloo_discharge.cpp
# explains it): a linear spring of 400 N/m keeps the overlaps near 0.1 % of
# d, and a flow rate does not depend on the stiffness while they are small.
# The discharge stage stops after about a third of the beads have left.
#
# Run time on one thread of the 2-core development machine: about 35 s
# (estimate from a measured run of the same bin, see docs/examples.md). Plots land in out/beverloo-bin/plots/.
simulation: {name: beverloo-bin, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.1}, skin: 0.3,
             domain: {min: [-0.022, -0.022, -0.006], max: [0.022, 0.022, 0.104]}}
materials:
  glass: {density: 2500, youngs_modulus: 1.0e5, poisson_ratio: 0.3}   # E sets only the (unused) Rayleigh step
  steel: {density: 7800, youngs_modulus: 1.0e5, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
  - {between: [glass, steel], restitution: 0.5, static_friction: 0.5}
contact_model: {normal: linear_spring_dashpot, stiffness: 400}
particles:
  bead: {material: glass, shape: sphere, diameter: {distribution: uniform, min: 1.9e-3, max: 2.1e-3}}
walls:
  side: {type: cylinder, material: steel, radius: 0.018, length: 0.102}
  floor: {type: disc, material: steel, centre: [0, 0, 0], normal: [0, 0, 1], radius: 0.018, inner_radius: 0.006}
  # The gate closes the hole from the floor's plane and slides 16 mm away.
  gate: {type: disc, material: steel, centre: [0, 0, 0], normal: [0, 0, 1], radius: 0.008,
         motion_stage: discharge, motion: {type: translate, velocity: [-0.5, 0, 0], stop: 0.032}}
insert:
  - {particles: bead, count: 5250, region: {type: cylinder, base: [0, 0, 0], radius: 0.0179, length: 0.1}}
stages:
  - {name: settle, until: {kinetic_energy_below: 2.0e-6, min_time: 0.2, max_time: 0.6}}
  - {name: discharge, duration: 0.6}
measure:
  - {type: bulk_density, name: rho_b, at: settle,
     region: {type: box, min: [-0.0099, -0.0099, 0.004], max: [0.0099, 0.0099, 0.028]}}
  - {type: bed_height, name: fill, at: settle}
  # Beads that pass 2 mm below the floor have left; the domain removes them soon after.
  - {type: discharge, name: flow, from_stage: discharge, plane: {point: [0, 0, -0.002], normal: [0, 0, -1]},
     reference: {value: 0.0208, uncertainty: 0.0031}}
output: {directory: out/beverloo-bin, interval: 0.05, vtk: true, series: [energy, contacts, walls], plots: true}
