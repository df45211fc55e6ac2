# Drop test for the rice-steel coefficient of restitution (Kruszelnicka et
# al., Sec. 2.3 and Table 4; the drop form e = v'/v = sqrt(h2/h1) of the
# comminution-software paper, eq. 7-8; docs/references.md). Three rice
# grains, lying flat, fall from 40, 70 and 100 mm onto a steel plate; the
# restitution measurement takes each grain's normal velocity just before
# and just after its first impact (v_out/v_in) and the rebound height
# (sqrt(h2/h1)). The run ends after two impacts per grain.
#
# Values: rice-steel restitution 0.68 (Kruszelnicka et al., Table 4: tests
# 0.69, 0.74, 0.62; their double pendulum); the grain is the triaxial
# ellipsoid of their Table 1 (L x W x H = 6.38 x 1.91 x 1.51 mm) filled with
# 9 spheres; its mass is that of the ellipsoid at 1574 kg/m3 (Markauskas et
# al.'s rice density; Kruszelnicka et al. give none): 1.516e-5 kg.
# E = 143.66 MPa and nu = 0.4 (the comminution-software paper, Table 2).
# A flat grain meets the plate with its central sphere, straight under its
# mass centre, so the impact does not spin it and e = 0.68 comes back.
#
# Run time on one thread of the 2-core development machine: see
# docs/examples.md (measured).
simulation: {name: rice-restitution-drop, seed: 3, gravity: [0, 0, -9.81], timestep: {auto: 0.25}}
materials:
  rice: {density: 1574, youngs_modulus: 1.4366e8, poisson_ratio: 0.4}
  steel: {density: 7800, shear_modulus: 7.9e10, poisson_ratio: 0.3}
interactions:
  - {between: [rice, rice], restitution: 0.42, static_friction: 0.45, dynamic_friction: 0.28, rolling_friction: 0.05}
  - {between: [rice, steel], restitution: 0.68, static_friction: 0.42, dynamic_friction: 0.35, rolling_friction: 0.05}
contact_model: {normal: hertz_mindlin, rolling: epsd}
particles:
  rice:
    material: rice
    shape: multisphere
    triaxial: {length: 6.38e-3, width: 1.91e-3, height: 1.51e-3, spheres: 9}
    grain_mass: 1.516e-5
walls:
  plate: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
insert:
  # heights of the grains' lowest points: 40, 70, 100 mm (centre + H/2)
  - {particles: rice, orientation: [1, 0, 0, 0],
     at: [[-0.02, 0, 0.040755], [0, 0, 0.070755], [0.02, 0, 0.100755]]}
stages:
  - {name: drop, duration: 0.3}   # two impacts per grain; later ones are too slow to time
output: {directory: out/rice-restitution-drop, interval: 0.01, vtk: false, series: [energy], plots: true}
measure:
  - {type: restitution, name: restitution_rice_steel, reference: {value: 0.68, uncertainty: 0.06}}
