#!/usr/bin/env bash
# grist calibrate (docs/calibrate.md) on the example restitution study: the
# fitted surface of measured against input restitution has slope 1 (the
# Hertz-Mindlin damping is set from the input restitution) and puts the
# surrogate optimum at the lab value 0.6; --jobs 1 and --jobs 2 give the
# same files; a study cut short and resumed gives runs.csv byte for byte
# and reruns only what was missing; bad input exits 2 before any run.
set -u
grist=$(realpath "${1:?usage: calibrate.sh path/to/grist examples/studies}")
studies=$(realpath "${2:?}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$tmp" || exit 1
study=$studies/restitution_study.yaml

"$grist" calibrate "$study" --out one --jobs 1 --quiet > one.log 2>&1 || fail "--jobs 1: $(cat one.log)"
"$grist" calibrate "$study" --out two --jobs 2 > two.log 2>&1 || fail "--jobs 2: $(cat two.log)"
for f in runs.csv calibration.json response_surfaces.csv; do cmp one/$f two/$f || fail "$f differs between --jobs 1 and 2"; done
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

# Cut short: as if killed after three runs (runs.csv holds what was done).
cp -r one part
head -n 4 one/runs.csv > part/runs.csv
rm -rf part/runs/p0003_r00 part/runs/p0004_r00 part/calibration.json
before=$(stat -c %Y.%s part/runs/p0000_r00/results.json)
sleep 1
"$grist" calibrate "$study" --out part --resume > part.log 2>&1 || fail "--resume: $(cat part.log)"
cmp one/runs.csv part/runs.csv || fail "resumed runs.csv differs from the uninterrupted one"
cmp one/calibration.json part/calibration.json || fail "resumed calibration.json differs"
grep -q '5 runs (3 from an earlier call)' part.log || fail "resume reran finished runs: $(cat part.log)"
[[ $(grep -c 'finished, ' part.log) == 2 ]] || fail "resume ran other than the 2 missing runs: $(cat part.log)"
[[ $(stat -c %Y.%s part/runs/p0000_r00/results.json) == "$before" ]] || fail "a finished run was rewritten"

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
bad optimise "not available in this build yet" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
method: {type: optimise, algorithm: LN_BOBYQA}"
bad bbk "box_behnken with 3 to 7 parameters" "parameters: [{path: 'interactions[glass,glass].restitution', min: 0.3, max: 0.9}]
$T
method: {type: box_behnken}"
expect_bad jobs "--jobs" "$study" --out j --jobs 0
echo PASS
