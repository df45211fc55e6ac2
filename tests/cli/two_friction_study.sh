#!/usr/bin/env bash
# examples/studies/two_friction_study.yaml (docs/calibrate.md, "Example: two
# targets, two frictions"): the wedge-hopper study over the beads' sliding
# and rolling friction against synthetic lab values measured at the true
# frictions 0.45 and 0.15. Asserted:
# - the true frictions meet both targets' surfaces: objective < 4.5 there
#   (both within 1.5 uncertainties);
# - the two-target surrogate optimum lies within 0.1 of each true friction
#   (25 % of the sliding range, 33 % of the rolling one). Measured: 0.364
#   and 0.223, off by 0.086 and 0.073. The tolerance is not a precision:
#   both targets met within one uncertainty leave a quarter of the box
#   (sliding friction 0.28-0.60), because the two lab contours run nearly
#   parallel in this reduced rig (docs/calibrate.md); it guards against a
#   study that lands in another part of that band or outside it;
# - each target alone leaves a ridge: its 1-uncertainty band covers more
#   than a fifth of the box and spans the whole rolling-friction range.
# Label calibration (opt-in): 22 runs, about 2.5 min on one core.
set -u
grist=$(realpath "${1:?usage: two_friction_study.sh path/to/grist examples/studies}")
studies=$(realpath "${2:?}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
python=${GRIST_PYTHON:-/usr/bin/python3}
here=$(dirname "$(realpath "$0")")

"$grist" calibrate "$studies/two_friction_study.yaml" --out "$tmp/study" --jobs "${JOBS:-1}" --quiet \
  > "$tmp/log" 2>&1 || fail "the study failed: $(tail "$tmp/log")"
for f in target_flow target_pile.angle_from_height objective_map; do
  [[ -s $tmp/study/plots/$f.png ]] || fail "plots: true did not draw plots/$f.png: $(tail "$tmp/log")"
done
PYTHONPATH="$here/../../python" MPLBACKEND=Agg "$python" - "$tmp/study" <<'PY' || fail "the frictions are not recovered"
import sys
import numpy as np
from grist_plot.study import Study
from grist_plot.study_map import grid

s = Study(sys.argv[1])
mu_s, mu_r = "interactions[grain,grain].static_friction", "interactions[grain,grain].rolling_friction"
assert s.paths == [mu_s, mu_r], s.paths
truth = [np.array(0.45), np.array(0.15)]
at_truth = float(s.objective([s.predict(l, truth) for l in s.labels]))
opt = s.calibration["surrogate_optimum"]["parameters"]
print(f"objective at the truth {at_truth:.3g}; optimum mu_s {opt[mu_s]:.4f}, mu_r {opt[mu_r]:.4f}")
assert at_truth < 4.5, at_truth
assert abs(opt[mu_s] - 0.45) < 0.1, opt
assert abs(opt[mu_r] - 0.15) < 0.1, opt
at = grid(s)
for label, t in zip(s.labels, s.targets):
    band = np.abs(s.predict(label, at) - t["value"]) <= t["uncertainty"]
    rolling = at[1][band]
    print(f"{label} alone: band {band.mean():.3f} of the box, mu_r {rolling.min():.3f}-{rolling.max():.3f}")
    assert band.mean() > 0.2, band.mean()
    assert rolling.min() <= 0.05 + 1e-9 and rolling.max() >= 0.35 - 1e-9, (rolling.min(), rolling.max())
PY
echo "two-friction study: all checks passed"
