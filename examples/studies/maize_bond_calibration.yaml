# Bond radius and bond stiffness of the bonded maize kernel against the
# horizontal impact-cutting force of Kruszelnicka et al.'s disc-crusher paper
# ("Justification of the Design and Operating Parameters of the Improved
# Disc Grain Crusher", Table 2: 273.2 +/- 14.1 N; docs/references.md). The
# paper fixes E, Poisson's ratio, density, friction, restitution and the
# bond strengths (Table 1) and leaves these two open, so the study varies
# only them; the lateral and the vertical force (Table 2: 92.4 and 164.8 N)
# are the predictions, in runs.csv beside each run.
#
# Base: examples/maize_impact_cutting.yaml (three positions, one kernel of
# 480 spheres each; about 9 s a run on one core, measured).
# Grid of 5 bond radii x 4 normal stiffnesses (log), 20 runs, about
# 3 minutes on one core. The shear stiffness stays at the base's 2.3e10 Pa/m.
#
# Measured (docs/comminution.md, "Impact cutting"): the horizontal force
# rises with the bond radius and is highest at radius 1 of the sphere, at
# about 22-27 N, ten times below the lab: the target is out of this
# model's reach, and the study says so by its best point on the edge of
# the box and its misfit.
base: ../maize_impact_cutting.yaml
parameters:
  - {path: particles.kernel.bonds.radius_fraction, min: 0.4, max: 1.0, levels: 5}
  - {path: particles.kernel.bonds.normal_stiffness, min: 1.0e10, max: 1.0e12, scale: log, levels: 4}
targets:
  - {measurement: horizontal, value: 273.2, uncertainty: 14.1}
repeats: 1
method: {type: grid}
output: out/maize-bond-calibration
plots: true
