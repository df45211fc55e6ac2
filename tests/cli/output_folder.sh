#!/usr/bin/env bash
# Output folders (docs/output.md): a run holds a lock on its folder and a
# second run into it is refused (exit 2) naming the holder's process id; a
# fresh run removes what an earlier run wrote there (grist's names only) and
# writes run.json; --resume of a finished run says so and does nothing, and
# continues when the last stage was lengthened.
set -u
grist=$1
tmp=$(mktemp -d)
pid=
trap '[[ -n $pid ]] && kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

source "$(dirname "$0")/small_bin.sh"
scenario() {  # $1 = duration of the last stage
  small_bin_scenario folder 100 "$1" "{interval: 0.005, series: [energy], checkpoint: {interval: 0.01, keep: 2}}"
}
scenario 100 > "$tmp/long.yaml"
scenario 0.02 > "$tmp/short.yaml"
scenario 0.03 > "$tmp/longer.yaml"

# A run that holds the folder; a second one is refused naming its pid.
"$grist" run "$tmp/long.yaml" --out "$tmp/out" --threads 1 --quiet > /dev/null 2>&1 &
pid=$!
for _ in $(seq 300); do [[ -s $tmp/out/run.json ]] && break; sleep 0.1; done
[[ -s $tmp/out/run.json ]] || fail "the first run wrote no run.json"
"$grist" run "$tmp/short.yaml" --out "$tmp/out" --threads 1 --quiet > "$tmp/second" 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "a second run into a locked folder exited $rc, expected 2: $(cat "$tmp/second")"
grep -q "grist process $pid" "$tmp/second" || fail "the refusal does not name process $pid: $(cat "$tmp/second")"
kill -INT $pid
wait $pid
pid=

# A fresh run removes the earlier run's output, and only grist's.
echo "mine" > "$tmp/out/notes.txt"
touch "$tmp/out/results.json" "$tmp/out/checkpoints/checkpoint_999999999999.grist"
"$grist" run "$tmp/short.yaml" --out "$tmp/out" --threads 1 --quiet > /dev/null 2>&1 || fail "the fresh run failed"
[[ -f $tmp/out/notes.txt ]] || fail "a fresh run removed a file grist did not write"
[[ ! -e $tmp/out/checkpoints/checkpoint_999999999999.grist ]] || fail "an earlier run's checkpoint is still there"
python3 - "$tmp/out" "$tmp/short.yaml" <<'PY' || fail "run.json or results.json is not this run's"
import json, sys
d, scenario = sys.argv[1:3]
run = json.load(open(d + "/run.json"))
for key in ("scenario", "scenario_hash", "start_time", "grist_version", "grist_commit", "threads", "command"):
    assert key in run, key
assert run["scenario"] == scenario and run["threads"] == 1 and "--out" in run["command"], run
assert abs(json.load(open(d + "/results.json"))["time"] - 0.02) < 1e-4
PY

# --resume of the finished run: nothing to do, exit 0, files untouched.
before=$(md5sum "$tmp/out/energy.csv" "$tmp/out/results.json")
"$grist" run "$tmp/short.yaml" --out "$tmp/out" --threads 1 --quiet --resume > "$tmp/again" 2>&1 || fail "resume of a finished run failed: $(cat "$tmp/again")"
grep -q "finished" "$tmp/again" || fail "no 'finished' message: $(cat "$tmp/again")"
[[ $before == "$(md5sum "$tmp/out/energy.csv" "$tmp/out/results.json")" ]] || fail "a finished resume changed the output"

# Lengthened: it continues to the new end, and the series goes on without a repeated row.
"$grist" run "$tmp/longer.yaml" --out "$tmp/out" --threads 1 --quiet --resume > "$tmp/ext" 2>&1 || fail "extended resume failed: $(cat "$tmp/ext")"
python3 - "$tmp/out" <<'PY' || fail "the extended run did not reach the new end"
import json, sys
d = sys.argv[1]
assert abs(json.load(open(d + "/results.json"))["time"] - 0.03) < 1e-4
times = [float(l.split(",")[0]) for l in open(d + "/energy.csv").read().splitlines()[1:]]
assert times == sorted(set(times)) and len(times) == 7, times  # 0, 0.005, ..., 0.03
assert len(json.load(open(d + "/run.json"))["resumes"]) == 1
PY
echo "output folder: ok"
