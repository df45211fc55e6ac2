#!/usr/bin/env bash
# CLI contract for bad input: `grist check` and `grist run` exit with code 2,
# print "error: FILE:LINE: key 'KEY': ..." to stderr, and `run --out DIR`
# leaves no DIR behind. A good file checks (exit 0, prints the time step) and
# runs (exit 0, writes DIR), so the "no DIR" checks are not vacuous.
# Usage: bad_input.sh path/to/grist
set -u
GRIST=${1:?usage: bad_input.sh path/to/grist}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# A small valid scenario (20 beads, 2 ms); every bad file differs from it in one place.
good="simulation: {name: cli-good, seed: 3, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  steel: {density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.5, static_friction: 0.5}
  - {between: [glass, steel], restitution: 0.5, static_friction: 0.3}
particles:
  bead: {material: glass, shape: sphere, diameter: 1.0e-3}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.02], material: steel}
insert:
  - {particles: bead, count: 20, region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.02]}}
stages:
  - {name: fall, duration: 0.002}
output: {directory: $tmp/scenario_out, interval: 0.001, series: [energy]}
"

# mutate NAME FROM TO: write $tmp/NAME.yaml = good with FROM (must occur once) replaced by TO.
mutate() {
  local name=$1 from=$2 to=$3 rest
  rest=${good#*"$from"}
  if [[ $rest == "$good" || $rest == *"$from"* ]]; then
    fail "test bug: '$from' must occur exactly once in the good scenario"
  fi
  printf '%s' "${good/"$from"/"$to"}" >"$tmp/$name.yaml"
}

# line_of FILE NEEDLE: the 1-based line of the single line containing NEEDLE.
line_of() {
  local lines
  lines=$(grep -nF -- "$2" "$1" | cut -d: -f1)
  if [[ $(printf '%s\n' "$lines" | grep -c .) != 1 ]]; then
    fail "test bug: '$2' must occur on exactly one line of $1"
  fi
  printf '%s' "$lines"
}

# expect_bad NAME LINE KEY TEXT: both commands refuse $tmp/NAME.yaml as described.
expect_bad() {
  local name=$1 line=$2 key=$3 text=$4 cmd rc
  local f="$tmp/$name.yaml"
  for cmd in check run; do
    local out="$tmp/out_${name}_$cmd"
    if [[ $cmd == check ]]; then
      "$GRIST" check "$f" >"$tmp/stdout" 2>"$tmp/stderr"
    else
      "$GRIST" run "$f" --out "$out" --quiet >"$tmp/stdout" 2>"$tmp/stderr"
    fi
    rc=$?
    local err
    err=$(cat "$tmp/stderr")
    [[ $rc == 2 ]] || fail "$name: grist $cmd exited $rc, expected 2 (stderr: $err)"
    [[ $err == *"error: $f:$line: key '$key'"* ]] ||
      fail "$name: grist $cmd stderr lacks \"error: $f:$line: key '$key'\": $err"
    [[ $err == *"$text"* ]] || fail "$name: grist $cmd stderr lacks \"$text\": $err"
    [[ ! -e $out ]] || fail "$name: grist run --out left $out behind"
  done
}

# --- bad files ---------------------------------------------------------------
mutate typo "glass: {density:" "glass: {densty:"
expect_bad typo "$(line_of "$tmp/typo.yaml" densty)" materials.glass.densty "did you mean 'density'"

mutate restitution "[glass, steel], restitution: 0.5" "[glass, steel], restitution: 1.2"
expect_bad restitution "$(line_of "$tmp/restitution.yaml" 1.2)" "interactions[1].restitution" "(0, 1]"

mutate wallbox "max: [0.01, 0.01, 0.02], material" "max: [0.01, 0.0, 0.02], material"
expect_bad wallbox "$(line_of "$tmp/wallbox.yaml" "max: [0.01, 0.0, 0.02]")" walls.bin.max "component y"

# Bonds: a grain whose gap leaves its spheres apart, and bonds on a sphere.
mutate bondgap "bead: {material: glass, shape: sphere, diameter: 1.0e-3}" "bead: {material: glass, shape: multisphere, spheres: [[0, 0, 0, 5.0e-4], [1.5e-3, 0, 0, 5.0e-4]],
         bonds: {normal_stiffness: 1.0e13, shear_stiffness: 5.0e12, gap: 1.0e-4, tensile_strength: 2.4e6, shear_strength: 2.4e6}}"
expect_bad bondgap "$(line_of "$tmp/bondgap.yaml" "bonds:")" particles.bead.bonds.gap "bonds no pair of spheres"
mutate bondsphere "diameter: 1.0e-3}" "diameter: 1.0e-3,
         bonds: {normal_stiffness: 1.0e13, shear_stiffness: 5.0e12, tensile_strength: 2.4e6, shear_strength: 2.4e6}}"
expect_bad bondsphere "$(line_of "$tmp/bondsphere.yaml" "bonds:")" particles.bead.bonds "sphere template"

mutate material "bead: {material: glass" "bead: {material: glas"
expect_bad material "$(line_of "$tmp/material.yaml" "material: glas,")" particles.bead.material "did you mean 'glass'"

mutate stage "{name: fall, duration: 0.002}" "{name: fall}"
expect_bad stage "$(line_of "$tmp/stage.yaml" "{name: fall}")" "stages[0]" "duration"

mutate syntax "poisson_ratio: 0.3}
  steel" "poisson_ratio: 0.3}}
  steel"
expect_bad syntax "$(line_of "$tmp/syntax.yaml" "0.3}}")" "(syntax)" "valid YAML"

# An insertion that cannot fit: 20000 beads (1.05e-5 m3) in 2e-6 m3.
mutate overfull "count: 20," "count: 20000,"
expect_bad overfull "$(line_of "$tmp/overfull.yaml" "count: 20000")" "insert[0].count" "solid fraction"

# Fits by volume (solid fraction 0.26) but one random try per particle cannot
# place 1000 beads: known only when placing, so `check` passes and `run` refuses.
mutate crowded "count: 20," "count: 1000, max_attempts: 1,"
"$GRIST" check "$tmp/crowded.yaml" >/dev/null 2>"$tmp/stderr" || fail "crowded: grist check refused it: $(cat "$tmp/stderr")"
"$GRIST" run "$tmp/crowded.yaml" --out "$tmp/out_crowded" --quiet >/dev/null 2>"$tmp/stderr"
rc=$?
err=$(cat "$tmp/stderr")
[[ $rc == 2 ]] || fail "crowded: grist run exited $rc, expected 2 (stderr: $err)"
[[ $err == *"error: $tmp/crowded.yaml:$(line_of "$tmp/crowded.yaml" "count: 1000"): key 'insert[0]'"* &&
   $err == *"no free spot"* ]] || fail "crowded: unclear message: $err"
[[ ! -e $tmp/out_crowded ]] || fail "crowded: grist run --out left its folder behind"

# --- valid key by key, meaningless to run (docs/scenario.md, "Checks before a run") ---
# Two explicit beads at one point (they flew apart at 17.6 m/s).
mutate overlap "count: 20, region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.02]}" \
  "at: [[0.005, 0.005, 0.005],
      [0.005, 0.005, 0.005]]"
expect_bad overlap "$(line_of "$tmp/overlap.yaml" "      [0.005, 0.005, 0.005]")" "insert[0].at[1]" "overlap of 0.001 m"

mutate outside "count: 20, region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.02]}" "at: [[0.02, 0.005, 0.005]]"
expect_bad outside "$(line_of "$tmp/outside.yaml" "0.02, 0.005")" "insert[0].at[0]" "outside wall 'bin'"

mutate inwall "count: 20, region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.02]}" "at: [[0.0003, 0.005, 0.005]]"
expect_bad inwall "$(line_of "$tmp/inwall.yaml" "0.0003, 0.005")" "insert[0].at[0]" "with wall 'bin'"

mutate late "count: 20," "count: 20, start: 0.002,"
expect_bad late "$(line_of "$tmp/late.yaml" "start: 0.002")" "insert[0].start" "before the last stage ends (0.002 s)"

mutate nodomain "timestep: {auto: 0.2}}" "timestep: {auto: 0.2}, domain: {min: [1, 1, 1], max: [2, 2, 2]}}"
expect_bad nodomain "$(line_of "$tmp/nodomain.yaml" "count: 20")" "insert[0].region" "all outside the domain"

mutate offwalls "region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.02]}" \
  "region: {type: box, min: [0.02, 0, 0], max: [0.03, 0.01, 0.02]}"
expect_bad offwalls "$(line_of "$tmp/offwalls.yaml" "count: 20")" "insert[0].region" "wholly outside wall 'bin'"

# 1 ms against a Rayleigh step of 6.1e-5 s (the run blew up).
mutate bigstep "timestep: {auto: 0.2}" "timestep: 1.0e-3"
expect_bad bigstep 1 simulation.timestep "x Rayleigh"

mutate rolling "[glass, glass], restitution: 0.5, static_friction: 0.5}" \
  "[glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 1.5}"
expect_bad rolling "$(line_of "$tmp/rolling.yaml" "rolling_friction: 1.5")" "interactions[0].rolling_friction" "from 0 to 1"

mutate twodocs "stages:" "---
stages:"
expect_bad twodocs "$(line_of "$tmp/twodocs.yaml" "stages:")" "(top level)" "one YAML document"

# A folder as the scenario file.
for cmd in check run; do
  "$GRIST" $cmd "$tmp" >/dev/null 2>"$tmp/stderr"
  rc=$?
  [[ $rc == 2 && $(cat "$tmp/stderr") == *"expected a scenario file, found a directory"* ]] ||
    fail "directory: grist $cmd rc $rc, stderr: $(cat "$tmp/stderr")"
done

# --- bad command line: --out "" and --threads ---------------------------------
printf '%s' "$good" >"$tmp/good.yaml"
"$GRIST" run "$tmp/good.yaml" --out "" --quiet >/dev/null 2>"$tmp/stderr"
rc=$?
[[ $rc == 2 && $(cat "$tmp/stderr") == *"key '--out': expected a folder name, found an empty string"* ]] ||
  fail "--out '': rc $rc, stderr: $(cat "$tmp/stderr")"
for bad in 0 -1 abc 2.5 99999999999999999999999; do
  "$GRIST" run "$tmp/good.yaml" --out "$tmp/out_threads" --threads "$bad" --quiet >/dev/null 2>"$tmp/stderr"
  rc=$?
  err=$(cat "$tmp/stderr")
  [[ $rc == 2 && $err == *"key '--threads': expected a whole number"*"found '$bad'"* && ${#err} -lt 200 ]] ||
    fail "--threads $bad: rc $rc, stderr: $err"
  [[ ! -e $tmp/out_threads ]] || fail "--threads $bad: left $tmp/out_threads behind"
done
# More threads than cores: capped with a warning, and the run completes.
"$GRIST" run "$tmp/good.yaml" --out "$tmp/out_many" --threads 4096 --quiet >/dev/null 2>"$tmp/stderr"
rc=$?
[[ $rc == 0 && $(cat "$tmp/stderr") == *"warning: --threads 4096 is more than the"*"cores"* ]] ||
  fail "--threads 4096: rc $rc, stderr: $(cat "$tmp/stderr")"

# --- warned, not refused -------------------------------------------------------
# A plan of billions of steps: `check` warns with the estimated wall time.
mutate billions "{name: fall, duration: 0.002}" "{name: fall, duration: 2.0e+5}"
"$GRIST" check "$tmp/billions.yaml" >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
[[ $rc == 0 ]] || fail "billions: grist check exited $rc: $(cat "$tmp/stderr")"
grep -q "^warning: the stages plan .* steps .*: about .* on one thread" "$tmp/stdout" ||
  fail "billions: no warning with the wall time: $(cat "$tmp/stdout")"
# A rate insertion: `check` says how many particles it adds (5000 /s for the 0.002 s stage: 10).
mutate rate "count: 20," "rate: {particles_per_second: 5000},"
"$GRIST" check "$tmp/rate.yaml" >"$tmp/stdout" 2>"$tmp/stderr"
grep -q "^  insert\[0\] *rate of bead, from t = 0 s: about 10 particles" "$tmp/stdout" ||
  fail "rate: check does not count the rate insertion: $(cat "$tmp/stdout")"
grep -q "^particles .* at start, about 10 over the run" "$tmp/stdout" || fail "rate: no total over the run"
grep -q "^wall time  *about .* on one thread" "$tmp/stdout" || fail "rate: no wall-time estimate"
# A measurement region that holds nothing at the end: null with a reason, not 0.
mutate emptymeasure "stages:" "measure:
  - {type: packing_fraction, name: air, region: {type: box, min: [0, 0, 0.05], max: [0.01, 0.01, 0.06]}}
stages:"
"$GRIST" run "$tmp/emptymeasure.yaml" --out "$tmp/out_empty" --quiet >/dev/null 2>"$tmp/stderr" ||
  fail "emptymeasure: run failed: $(cat "$tmp/stderr")"
{ grep -q '"value": null' "$tmp/out_empty/results.json" &&
  grep -q '"reason": "no particle in the region at the end of the run"' "$tmp/out_empty/results.json"; } ||
  fail "emptymeasure: value not null with a reason: $(grep -A3 '"air"' "$tmp/out_empty/results.json")"

# A measurement taken at a stage that does not exist, and one on a wall that
# does not move: refused by check and run (exit 2) with the line and key
# (every measure error is in tests/unit/test_measure_errors.cpp).
mutate measureat "stages:" "measure:
  - {type: bed_height, at: fal}
stages:"
expect_bad measureat "$(line_of "$tmp/measureat.yaml" "at: fal")" "measure[0].at" "did you mean 'fall'?"
mutate measurewall "stages:" "measure:
  - {type: sliding_angle, wall: bin}
stages:"
expect_bad measurewall "$(line_of "$tmp/measurewall.yaml" "wall: bin")" "measure[0].wall" "'bin', which does not move"

# A file that does not exist.
"$GRIST" check "$tmp/nope.yaml" >/dev/null 2>"$tmp/stderr"
rc=$?
[[ $rc == 2 && $(cat "$tmp/stderr") == *"error: $tmp/nope.yaml"* ]] ||
  fail "missing file: rc $rc, stderr: $(cat "$tmp/stderr")"

# Bad command line.
"$GRIST" run >/dev/null 2>&1
rc=$?
[[ $rc == 2 ]] || fail "no file argument: exited $rc, expected 2"

# None of the bad runs wrote the scenario's own output folder either.
[[ ! -e $tmp/scenario_out ]] || fail "a bad run created the scenario's output.directory"

# --- the good file -----------------------------------------------------------
printf '%s' "$good" >"$tmp/good.yaml"
"$GRIST" check "$tmp/good.yaml" >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
[[ $rc == 0 ]] || fail "good: grist check exited $rc: $(cat "$tmp/stderr")"
grep -Eq '^time step +[0-9.e+-]+ s' "$tmp/stdout" || fail "good: grist check printed no time step: $(cat "$tmp/stdout")"
"$GRIST" run "$tmp/good.yaml" --out "$tmp/out_good" --quiet >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
[[ $rc == 0 ]] || fail "good: grist run exited $rc: $(cat "$tmp/stderr")"
[[ -f $tmp/out_good/results.json ]] || fail "good: grist run --out wrote no results.json"

if ((failures > 0)); then
  echo "bad_input.sh: $failures failure(s)" >&2
  exit 1
fi
echo "bad_input.sh: all checks passed"
