#!/usr/bin/env bash
# examples/studies/one_target_bayesian.yaml (docs/calibrate.md, "Example:
# two targets, two frictions"): the bayesian method on the wedge hopper's
# sliding and rolling friction against the mass-flow rate alone. One target
# cannot identify two frictions that trade against each other: asserted,
# the posterior is a ridge, the two frictions correlated negatively (more
# sliding friction needs less rolling friction for the same flow; measured
# r = -0.60) with r < -0.3, and each 95 % interval wider than half its
# parameter's range (measured 0.34 of 0.4 and 0.28 of 0.3); the synthetic
# truth (0.45, 0.15) lies inside both intervals. Label calibration (opt-in):
# 20 runs, about 2.5 min on one core.
set -u
grist=$(realpath "${1:?usage: one_target_bayesian.sh path/to/grist examples/studies}")
studies=$(realpath "${2:?}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$grist" calibrate "$studies/one_target_bayesian.yaml" --out "$tmp/study" --jobs "${JOBS:-1}" --quiet \
  > "$tmp/log" 2>&1 || fail "the study failed: $(tail "$tmp/log")"
[[ -s $tmp/study/plots/posterior_corner.png ]] || fail "no posterior corner plot: $(tail "$tmp/log")"
python3 - "$tmp/study/calibration.json" <<'PY' || fail "the one-target posterior is not a ridge"
import json, sys
b = json.load(open(sys.argv[1]))["bayesian"]
ms = b["posterior"]["interactions[grain,grain].static_friction"]
mr = b["posterior"]["interactions[grain,grain].rolling_friction"]
r = b["correlation"][0][1]
assert r < -0.3, r
assert ms["upper_95"] - ms["lower_95"] > 0.5 * 0.4, ms
assert mr["upper_95"] - mr["lower_95"] > 0.5 * 0.3, mr
assert ms["lower_95"] <= 0.45 <= ms["upper_95"] and mr["lower_95"] <= 0.15 <= mr["upper_95"], (ms, mr)
PY
echo PASS
