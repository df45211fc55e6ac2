#!/usr/bin/env bash
# grist calibrate (docs/calibrate.md) on the example restitution study: the
# fitted surface of measured against input restitution has slope 1 (the
# Hertz-Mindlin damping is set from the input restitution) and puts the
# surrogate optimum at the lab value 0.6; --jobs 1 and --jobs 2 give the
# same files; a study cut short and resumed gives runs.csv byte for byte
# and reruns only what was missing; the optimise and bayesian methods find
# the lab value and the analytic posterior; bad input exits 2 before any run.
set -u
grist=$(realpath "${1:?usage: calibrate.sh path/to/grist examples/studies}")
studies=$(realpath "${2:?}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/same_study_file.sh"
cd "$tmp" || exit 1
study=$studies/restitution_study.yaml

"$grist" calibrate "$study" --out one --jobs 1 --quiet > one.log 2>&1 || fail "--jobs 1: $(cat one.log)"
"$grist" calibrate "$study" --out two --jobs 2 > two.log 2>&1 || fail "--jobs 2: $(cat two.log)"
for f in runs.csv calibration.json response_surfaces.csv; do same one/$f two/$f || fail "$f differs between --jobs 1 and 2"; done
[[ $(grep -c '^calibrate: p000[0-4]_r00 finished' two.log) == 5 ]] || fail "no progress line per run: $(cat two.log)"
python3 - one <<'PY' || fail "the surface does not recover the input restitution"
import json, sys
c = json.load(open(sys.argv[1] + "/calibration.json"))
s = c["surfaces"][0]
b0, b1, b2 = s["coefficients"]          # coded x = (e - 0.6) / 0.3
slope = b1 / 0.3
assert abs(slope - 1) < 0.03, slope     # d(measured)/d(input), 1 without drag
assert abs(b2) < 0.01, b2
assert s["r_squared"] > 0.9999, s
opt = c["surrogate_optimum"]["parameters"]["interactions[glass,glass].restitution"]
assert abs(opt - 0.6) < 0.01, opt       # the lab target 0.6, within the step's error
assert c["best_point"]["point"] == 2, c["best_point"]
PY

# runs.csv: a wall time per run, status ok, no reason.
python3 - one/runs.csv <<'PY' || fail "runs.csv lacks wall times or statuses"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert len(rows) == 5 and all(float(r["wall_seconds"]) > 0 for r in rows), rows
assert all(r["status"] == "ok" and r["reason"] == "" for r in rows), rows
PY

# seeds: common gives every point the same seed; the default a seed per point.
sed 's/^method:/seeds: common\nmethod:/' "$study" > "$studies/.common_$$.yaml"
"$grist" calibrate "$studies/.common_$$.yaml" --out common --quiet > common.log 2>&1 || fail "seeds: common: $(cat common.log)"
rm -f "$studies/.common_$$.yaml"
python3 - one/runs.csv common/runs.csv <<'PY' || fail "seeds: common does not share the seed, or the default does"
import csv, sys
per = [r["seed"] for r in csv.DictReader(open(sys.argv[1], newline=""))]
com = [r["seed"] for r in csv.DictReader(open(sys.argv[2], newline=""))]
assert len(set(per)) == len(per) == 5, per
assert len(set(com)) == 1 and len(com) == 5, com
PY

# Cut short: as if killed after three runs (runs.csv holds what was done).
cp -r one part
head -n 4 one/runs.csv > part/runs.csv
rm -rf part/runs/p0003_r00 part/runs/p0004_r00 part/calibration.json
before=$(stat -c %Y.%s part/runs/p0000_r00/results.json)
sleep 1
"$grist" calibrate "$study" --out part --resume > part.log 2>&1 || fail "--resume: $(cat part.log)"
same one/runs.csv part/runs.csv || fail "resumed runs.csv differs from the uninterrupted one"
same one/calibration.json part/calibration.json || fail "resumed calibration.json differs"
grep -q '5 runs (3 from an earlier call)' part.log || fail "resume reran finished runs: $(cat part.log)"
[[ $(grep -c 'finished, ' part.log) == 2 ]] || fail "resume ran other than the 2 missing runs: $(cat part.log)"
[[ $(stat -c %Y.%s part/runs/p0000_r00/results.json) == "$before" ]] || fail "a finished run was rewritten"

# optimise (BOBYQA): the restitution whose drop measures 0.6. The measured
# value equals the input within the step's error (verification), so the
# optimum is 0.6 within 0.01 and its measured value meets the target far
# inside the lab uncertainty; a study cut after four runs resumes along the
# same path without rerunning them.
opt=$studies/restitution_optimise.yaml
"$grist" calibrate "$opt" --out opt --quiet > opt.log 2>&1 || fail "optimise: $(cat opt.log)"
python3 - opt <<'PY' || fail "optimise does not find the lab value"
import json, sys
o = json.load(open(sys.argv[1] + "/calibration.json"))["optimise"]
e = o["best"]["parameters"]["interactions[glass,glass].restitution"]
assert abs(e - 0.6) < 0.01, e
assert abs(o["best"]["measured"]["bounce"] - 0.6) < 0.002, o["best"]
assert o["runs_used"] <= 15 and o["stopped_by"] in ("xtol_rel", "ftol_abs"), o
assert len(o["history"]) == o["runs_used"], o
PY
cp -r opt optpart
head -n 5 opt/runs.csv > optpart/runs.csv
n=$(($(wc -l < opt/runs.csv) - 1))
for d in optpart/runs/p*; do k=${d##*/p}; k=$((10#${k%%_*})); ((k >= 4)) && rm -rf "$d"; done
rm -f optpart/calibration.json
"$grist" calibrate "$opt" --out optpart --resume > optpart.log 2>&1 || fail "optimise --resume: $(cat optpart.log)"
same opt/runs.csv optpart/runs.csv || fail "resumed optimise runs.csv differs"
same opt/calibration.json optpart/calibration.json || fail "resumed optimise calibration.json differs"
grep -q "$n runs (4 from an earlier call)" optpart.log || fail "optimise resume reran runs: $(cat optpart.log)"

# bayesian on restitution and friction, one target: the posterior of the
# restitution is the lab value's Gaussian (mean 0.6 within 0.01, sd 0.02
# within 20 %), and the friction, which a straight drop does not feel,
# keeps its uniform prior (sd 0.8 / sqrt(12) = 0.231 within 15 %).
bay=$studies/restitution_bayesian.yaml
"$grist" calibrate "$bay" --out bay --jobs 2 --quiet > bay.log 2>&1 || fail "bayesian: $(cat bay.log)"
python3 - bay <<'PY' || fail "bayesian posterior is not the analytic one"
import json, math, sys
b = json.load(open(sys.argv[1] + "/calibration.json"))["bayesian"]
e = b["posterior"]["interactions[glass,glass].restitution"]
mu = b["posterior"]["interactions[glass,glass].static_friction"]
assert abs(e["mean"] - 0.6) < 0.01, e
assert abs(e["sd"] / 0.02 - 1) < 0.2, e
assert abs(mu["sd"] / (0.8 / math.sqrt(12)) - 1) < 0.15, mu
assert mu["upper_95"] - mu["lower_95"] > 0.7, mu
assert len(b["sample"]) == 1000 and b["points"] <= 22, b["points"]
PY

expect_bad() {  # $1 = name, $2 = expected text in the message, rest: arguments
  local name=$1 text=$2; shift 2
  "$grist" calibrate "$@" > "$name.log" 2>&1
  local rc=$?
  [[ $rc == 2 ]] || fail "$name: exit $rc, not 2: $(cat "$name.log")"
  grep -q -- "$text" "$name.log" || fail "$name: no '$text' in: $(cat "$name.log")"
}
expect_bad no_resume "holds a study" "$study" --out one
sed 's/min: 0.3/min: 0.35/' "$study" > "$studies/.changed_$$.yaml"
expect_bad other_study "digest" "$studies/.changed_$$.yaml" --out one --resume
rm -f "$studies/.changed_$$.yaml"
expect_bad resume_nothing "study.json" "$study" --out nothing --resume
[[ -e nothing/study.json ]] && fail "--resume into an empty folder wrote a study"

bad() {  # $1 = name, $2 = expected text, $3 = the study's lines after base
  printf 'base: %s\n%s\n' "$studies/sphere_drop.yaml" "$3" > "$1.yaml"
  expect_bad "$1" "$2" "$1.yaml" --out "out_$1"
  [[ -e out_$1 ]] && fail "$1: the refused study made its folder"
  grep -q "$1.yaml:" "$1.log" || fail "$1: the message does not name the study file: $(cat "$1.log")"
}
T='targets: [{measurement: bounce, value: 0.6, uncertainty: 0.02}]'
M='method: {type: grid, levels: 3}'
bad path "no key 'glas'" "parameters: [{path: materials.glas.density, min: 1, max: 2}]
$T
$M"
bad range "finite min < max" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.5, max: 0.5}]
$T
$M"
bad logmin "min > 0 on the log scale" "parameters: [{path: materials.glass.youngs_modulus, min: 0, max: 1e7, scale: log}]
$T
$M"
bad measure "a measure the base scenario defines (bounce)" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
targets: [{measurement: bouncy, value: 0.6, uncertainty: 0.02}]
$M"
bad unknown "repeat" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
$M
repeet: 2"
bad refused "the scenario is refused" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 1.5}]
$T
$M"
bad optimise "bobyqa" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
method: {type: optimise, algorithm: LN_BOBYQA}"
bad start "within its range" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
method: {type: optimise, start: [0.95]}"
bad maxpoints "at least initial_points" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
method: {type: bayesian, initial_points: 12, max_points: 8}"
bad bbk "box_behnken with 3 to 7 parameters" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
method: {type: box_behnken}"
bad seeds "one of: per_point, common, found 'sometimes'" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
$M
seeds: sometimes"
grep -q "seeds.yaml:5: key 'seeds'" seeds.log || fail "seeds: the message does not name line 5 and key seeds: $(cat seeds.log)"
expect_bad jobs "--jobs" "$study" --out j --jobs 0

# --check: the study parsed and every point's scenario validated, the number
# of runs printed, nothing run and no folder made; bad input still exits 2.
"$grist" calibrate "$study" --out chk --check > chk.log 2>&1 || fail "--check: $(cat chk.log)"
grep -q "grid, 5 points x 1 repeats = 5 runs" chk.log || fail "--check does not count the runs: $(cat chk.log)"
[[ -e chk ]] && fail "--check made the study folder"
"$grist" calibrate "$opt" --out chkopt --check > chkopt.log 2>&1 || fail "--check optimise: $(cat chkopt.log)"
grep -q "optimise, at most 15 points x 1 repeats = 15 runs" chkopt.log || fail "--check optimise: $(cat chkopt.log)"
[[ -e chkopt ]] && fail "--check made the optimise study's folder"
printf 'base: %s\n%s\n' "$studies/sphere_drop.yaml" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 1.5}]
$T
$M" > chkbad.yaml
expect_bad chkbad "the scenario is refused" chkbad.yaml --out chkbad_out --check
[[ -e chkbad_out ]] && fail "--check of a refused study made its folder"
echo PASS
