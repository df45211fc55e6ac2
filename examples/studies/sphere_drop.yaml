# Base scenario of restitution_study.yaml: one glass bead (4 mm) dropped
# from 10 mm onto a glass plate, measured by the drop test (the restitution
# measurement: v_out / v_in per impact, docs/measurements.md). Hertz-Mindlin
# with its damping from the pair's restitution, so the measured restitution
# should come back as the input one: the study checks that a response
# surface finds that. A soft E keeps the time step large: well under a
# second per run.
simulation: {name: sphere-drop, seed: 1, gravity: [0, 0, -9.81], timestep: {auto: 0.2},
             domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.03]}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
contact_model: {normal: hertz_mindlin}
particles:
  bead: {material: glass, shape: sphere, diameter: 4.0e-3}
walls:
  plate: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
insert:
  - {particles: bead, at: [[0, 0, 0.012]]}
stages:
  - {name: drop, duration: 0.08}
output: {directory: out/sphere-drop, interval: 0.01, vtk: false, series: [energy]}
measure:
  - {type: restitution, name: bounce}
