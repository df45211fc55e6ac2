# block style, comments, anchors and aliases
simulation:
  name: block
  seed: 9
  timestep:
    auto: 0.2
materials:
  glass: &mat
    density: 2500
    youngs_modulus: 5.0e6
    poisson_ratio: 0.3
  steel: *mat
interactions:
  - between: [glass, glass]
    restitution: 0.5
    static_friction: 0.5
  - between: [glass, steel]
    restitution: 0.5
    static_friction: 0.5
particles:
  bead:
    material: glass
    shape: sphere
    diameter: 2.0e-3
walls:
  floor:
    type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    material: steel
insert:
  - particles: bead
    count: 100
    region: {type: box, min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
stages:
  - name: settle
    duration: 0.05
output:
  interval: 0.01
