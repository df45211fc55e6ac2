#!/usr/bin/env bash
# Issue 13, acceptance 2: examples/studies/sphere_heap_optimise.yaml
# (docs/calibrate.md, "Example: one friction from a heap angle"). The
# lifted-cylinder heap's angle from its mass moments was measured at static friction 0.40,
# the mean over the study's three common seeds; BOBYQA, started at 0.25 in
# the range 0.1-0.9 with rolling friction fixed at 0.8, must recover
# 0.40 +/- 0.03 from that angle in at most 30 runs. Asserted from
# calibration.json (the optimiser's best point) and runs.csv (every run it
# started, one a line). Label calibration (opt-in): about 50 s a run on one
# core, up to 30 runs. Measured: 0.3924 in 30 runs (docs/calibrate.md,
# "Example: one friction from a heap angle"); the assertion is the issue's.
set -u
grist=$(realpath "${1:?usage: sphere_heap_optimise.sh path/to/grist examples/studies}")
studies=$(realpath "${2:?}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$grist" calibrate "$studies/sphere_heap_optimise.yaml" --out "$tmp/study" --jobs "${JOBS:-1}" --quiet \
  > "$tmp/log" 2>&1 || fail "the study failed: $(tail "$tmp/log")"
python3 - "$tmp/study" <<'PY' || fail "the heap study did not recover static friction 0.40 +/- 0.03 in 30 runs"
import csv, json, sys
d = sys.argv[1]
o = json.load(open(d + "/calibration.json"))["optimise"]
mu = o["best"]["parameters"]["interactions[glass,glass].static_friction"]
rows = list(csv.DictReader(open(d + "/runs.csv", newline="")))
print(f"recovered mu = {mu:.4f} in {len(rows)} runs ({o['runs_used']} evaluations, stopped by {o['stopped_by']})")
assert all(r["status"] == "ok" for r in rows), [r for r in rows if r["status"] != "ok"]
assert len(rows) <= 30 and o["runs_used"] <= 30, (len(rows), o["runs_used"])
assert abs(mu - 0.40) <= 0.03, mu
PY
echo PASS
