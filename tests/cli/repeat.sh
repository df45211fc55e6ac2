#!/usr/bin/env bash
# Repeats (docs/output.md, "Repeats"): `grist run FILE --repeat 4` gives the
# same summary.json, byte for byte, on 1 and on 2 processes; run k's seed is
# the documented SplitMix64 derivation (recomputed here) and the seeds really
# change the runs; the summary's statistics are those of the runs'
# results.json. Bad --repeat/--jobs exit 2 leaving nothing; a failed run fails
# the repeat (exit 3) naming it and its console; Ctrl-C reaches the runs,
# which stop with a checkpoint (exit 130), and no summary is written.
set -u
grist=$(realpath "${1:?usage: repeat.sh path/to/grist}")
tmp=$(mktemp -d)
pids=()
# On the way out also the runs of a repeat (each in its own process group),
# by the process id their folder lock holds.
cleanup() {
  for p in "${pids[@]}" $(cat "$tmp"/*/repeat_*/.grist.lock 2>/dev/null); do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$tmp" || exit 1

scenario() {  # $1 = duration; 40 beads dropped at seed-dependent places into a 10 mm box
cat <<YAML
simulation: {name: repeat-bed, seed: 7, gravity: [0, 0, -9.81], timestep: {auto: 0.2}}
materials:
  glass: {density: 2500, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
interactions:
  - {between: [glass, glass], restitution: 0.3, static_friction: 0.5}
particles:
  bead: {material: glass, shape: sphere, diameter: 2.0e-3}
walls:
  bin: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.03], material: glass}
insert:
  - {particles: bead, count: 40, region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.012]}}
stages:
  - {name: settle, duration: $1}
output: {interval: 0.01, series: [energy], checkpoint: {interval: 0.01, keep: 1}}
measure:
  - {name: phi, type: packing_fraction, region: {type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.003]}}
  - {name: height, type: bed_height}
YAML
}
scenario 0.05 > bed.yaml
scenario 100 > long.yaml

"$grist" run bed.yaml --repeat 4 --jobs 1 --out one --quiet > one.log 2>&1 || fail "--jobs 1: $(cat one.log)"
"$grist" run bed.yaml --repeat 4 --jobs 2 --out two > two.log 2>&1 || fail "--jobs 2: $(cat two.log)"
cmp one/summary.json two/summary.json || fail "summary.json differs between 1 and 2 processes"
[[ $(grep -c '^repeat: repeat_0[0-3] (seed [0-9]*) finished' two.log) == 4 ]] || fail "no progress line per run: $(cat two.log)"
grep -q '^repeat:' one.log && fail "--quiet printed progress lines"
python3 - one 7 <<'PY' || fail "summary.json is not the runs' statistics"
import json, math, sys
d, seed = sys.argv[1], int(sys.argv[2])
M, G = (1 << 64) - 1, 0x9E3779B97F4A7C15
def splitmix64(state):  # output 1 of SplitMix64 from `state` (Vigna's splitmix64.c)
    z = (state + G) & M
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    return z ^ (z >> 31)
seeds = [splitmix64((seed + k * G) & M) >> 11 for k in range(4)]
s = json.load(open(d + "/summary.json"))
assert s["repeats"] == 4 and s["runs"] == ["repeat_%02d" % k for k in range(4)] and s["name"] == "repeat-bed", s
assert s["seeds"] == seeds, (s["seeds"], seeds)
runs = [json.load(open("%s/repeat_%02d/results.json" % (d, k))) for k in range(4)]
for k, r in enumerate(runs):
    assert r["seed"] == seeds[k], (k, r["seed"])
    assert json.load(open("%s/repeat_%02d/run.json" % (d, k)))["seed"] == seeds[k]
for name, unit in (("phi", "-"), ("height", "m")):
    m = s["measurements"][name]
    assert m["unit"] == unit and m["type"] == runs[0]["measurements"][name]["type"], m
    for field in ("value",) + (("slice", "bottom", "solid_volume") if name == "height" else ()):
        v = [r["measurements"][name][field] for r in runs]
        st = m[field]
        assert st["values"] == v and st["count"] == 4, (name, field, st)
        mean = math.fsum(v) / 4
        std = math.sqrt(math.fsum((x - mean) ** 2 for x in v) / 3)
        assert abs(st["mean"] - mean) <= 1e-14 * abs(mean) and abs(st["std"] - std) <= 1e-12 * abs(mean), (st, mean, std)
        assert st["min"] == min(v) and st["max"] == max(v)
    assert len(set(m["value"]["values"])) == 4, ("the seeds did not change the runs", name, m["value"]["values"])
PY

# Bad input: exit 2, the key named, no folder.
for bad in "--repeat 0|--repeat" "--repeat 1001|--repeat" "--repeat 2 --jobs x|--jobs" "--repeat 2 --jobs 0|--jobs" \
           "--repeat x|--repeat" "--repeat 2 --resume|--repeat" "--seed -1|--seed"; do
  args=${bad%|*} key=${bad#*|}
  # shellcheck disable=SC2086
  "$grist" run bed.yaml --out badout $args > bad.log 2>&1
  rc=$?
  [[ $rc == 2 ]] || fail "$args exited $rc, expected 2: $(cat bad.log)"
  grep -q "key '$key'" bad.log || fail "$args: the message does not name $key: $(cat bad.log)"
  [[ ! -e badout ]] || fail "$args left an output folder"
done

# A failed run fails the repeat: run 1's folder is held by another run, so it is refused.
"$grist" run long.yaml --out held/repeat_01 --threads 1 --quiet > /dev/null 2>&1 &
blocker=$!
pids+=("$blocker")
for _ in $(seq 300); do [[ -s held/repeat_01/run.json ]] && break; sleep 0.1; done
"$grist" run bed.yaml --repeat 3 --out held --quiet > held.log 2>&1
rc=$?
[[ $rc == 3 ]] || fail "a failed run gave exit $rc, expected 3: $(cat held.log)"
grep -q "run repeat_01 (seed [0-9]*) failed with exit code 2" held.log || fail "the failed run is not named: $(cat held.log)"
grep -q "grist process $blocker" held.log || fail "the run's own message is not shown: $(cat held.log)"
[[ -f held/repeat_00/results.json && ! -e held/repeat_02 && ! -e held/summary.json ]] ||
  fail "after the failure: run 0 complete, run 2 not started, no summary expected: $(ls held)"
kill -INT "$blocker"; wait "$blocker"

# Ctrl-C: forwarded to both runs, each stops with a checkpoint; exit 130, no summary.
"$grist" run long.yaml --repeat 3 --jobs 2 --out stop --quiet > stop.log 2>&1 &
parent=$!
pids+=("$parent")
for _ in $(seq 300); do [[ -s stop/repeat_00/run.json && -s stop/repeat_01/run.json ]] && break; sleep 0.1; done
[[ -s stop/repeat_01/run.json ]] || fail "the two runs did not start: $(cat stop.log)"
sleep 0.3
kill -INT "$parent"
for _ in $(seq 300); do kill -0 "$parent" 2>/dev/null || break; sleep 0.1; done
kill -0 "$parent" 2>/dev/null && fail "the repeat did not stop within 30 s of Ctrl-C"
wait "$parent"
rc=$?
[[ $rc == 130 ]] || fail "Ctrl-C gave exit $rc, expected 130: $(cat stop.log)"
grep -q "interrupted: 0 of 3 runs finished" stop.log || fail "no interrupt message: $(cat stop.log)"
for k in 00 01; do
  ls stop/repeat_$k/checkpoints/checkpoint_*.grist > /dev/null 2>&1 || fail "repeat_$k wrote no checkpoint"
  grep -q "interrupted at t" stop/repeat_$k/console.log || fail "repeat_$k was not interrupted: $(cat stop/repeat_$k/console.log)"
done
[[ ! -e stop/repeat_02 && ! -e stop/summary.json ]] || fail "a third run started or a summary was written"

# Resuming one of them without its seed is refused (the checkpoint does not hold it; run.json does).
seed0=$(python3 -c 'import json; print(json.load(open("stop/repeat_00/run.json"))["seed"])')
timeout 30 "$grist" run long.yaml --out stop/repeat_00 --resume --quiet > resume.log 2>&1
rc=$?
[[ $rc == 2 ]] || fail "a resume with the scenario's seed exited $rc, expected 2: $(cat resume.log)"
grep -q "key '--seed'.*add --seed $seed0" resume.log || fail "the refusal does not give the seed: $(cat resume.log)"
echo "ok"
