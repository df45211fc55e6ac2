# grist calibrate: which input restitution of the glass pair gives a
# measured drop-test restitution of 0.6 (a lab value, uncertainty 0.02)?
# Five levels of the input restitution from 0.3 to 0.9; the full quadratic
# response surface of the measured value on it should have slope ~1 and put
# the surrogate optimum at ~0.6 (docs/calibrate.md, "Examples").
base: sphere_drop.yaml
parameters:
  - {path: "interactions[glass,glass].restitution", min: 0.3, max: 0.9}
targets:
  - {measurement: bounce, value: 0.6, uncertainty: 0.02}
method: {type: grid, levels: 5}
output: out/restitution-study
