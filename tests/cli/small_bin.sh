# Sourced by the CLI tests: the small bin they run, a box 12 x 12 x 30 mm
# of glass beads falling for one stage.
# small_bin_scenario NAME BEADS DURATION OUTPUT [MORE]: the YAML on stdout,
# OUTPUT the output section's flow map, MORE lines after it.
small_bin_scenario() {
cat <<YAML
simulation: {name: $1, seed: 5, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.012, 0.012, 0.03], material: glass}
insert:
  - {particles: bead, count: $2, region: {type: box, min: [0, 0, 0], max: [0.012, 0.012, 0.03]}}
stages:
  - {name: fall, duration: $3}
output: $4
YAML
if [[ $# -ge 5 ]]; then printf '%s\n' "$5"; fi
}
