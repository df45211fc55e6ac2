#!/usr/bin/env bash
# grist plot (docs/output.md, "Plots") on the folder of a real short run:
# the energy, walls and measurement figures are valid PNGs and exit 0; a
# missing folder and a missing interpreter exit 2 with a message; a run with
# output.plots: true draws them at its end, a failing plot only warns (exit
# 0), and a fresh run removes an earlier run's figures.
set -u
grist=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

source "$(dirname "$0")/small_bin.sh"
scenario() {  # $1 = output.plots
  small_bin_scenario plotted 60 0.01 "{interval: 0.002, series: [energy, walls], plots: $1}" \
    "measure:
  - {type: bed_height}"
}
is_png() { [[ -s $1 ]] && [[ $(head -c 8 "$1" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]; }
scenario false > "$tmp/off.yaml"
scenario true > "$tmp/on.yaml"
scenario maybe > "$tmp/bad.yaml"

# output.plots must be true or false.
"$grist" check "$tmp/bad.yaml" > "$tmp/log" 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "output.plots: maybe exited $rc, expected 2"
grep -q "plots" "$tmp/log" || fail "the error does not name the key: $(cat "$tmp/log")"

# plots: false (the default) draws nothing; grist plot afterwards does.
"$grist" run "$tmp/off.yaml" --out "$tmp/out" --threads 1 --quiet > /dev/null 2>&1 || fail "the run failed"
[[ ! -e $tmp/out/plots ]] || fail "plots: false wrote plots/"
"$grist" plot "$tmp/out" > "$tmp/log" 2>&1
rc=$?
[[ $rc -eq 0 ]] || fail "grist plot exited $rc: $(cat "$tmp/log")"
for f in energy walls bed_height; do
  is_png "$tmp/out/plots/$f.png" || fail "plots/$f.png is not a PNG: $(cat "$tmp/log")"
  grep -qx "$tmp/out/plots/$f.png" "$tmp/log" || fail "plots/$f.png is not in the list printed"
done

# A missing folder, a missing interpreter: exit 2 and say what is wrong.
"$grist" plot "$tmp/nowhere" > "$tmp/log" 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "grist plot on a missing folder exited $rc, expected 2"
grep -q "$tmp/nowhere" "$tmp/log" || fail "the error does not name the folder: $(cat "$tmp/log")"
GRIST_PYTHON="$tmp/no-python3" "$grist" plot "$tmp/out" > "$tmp/log" 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "grist plot without an interpreter exited $rc, expected 2"
grep -q "python3" "$tmp/log" && grep -q "$tmp/no-python3" "$tmp/log" || fail "no clear message: $(cat "$tmp/log")"

# plots: true with a failing plot: the run still exits 0, warns, says how to retry;
# the fresh run removed the earlier run's figures.
GRIST_PYTHON="$tmp/no-python3" "$grist" run "$tmp/on.yaml" --out "$tmp/out" --threads 1 --quiet > "$tmp/log" 2>&1
rc=$?
[[ $rc -eq 0 ]] || fail "a run whose plots failed exited $rc: $(cat "$tmp/log")"
[[ -s $tmp/out/results.json ]] || fail "no results.json"
grep -q "warning: the plots of $tmp/out failed" "$tmp/log" || fail "no warning naming the folder: $(cat "$tmp/log")"
grep -q "grist plot $tmp/out" "$tmp/log" || fail "the warning does not give the command to retry"
[[ ! -e $tmp/out/plots/energy.png ]] || fail "a fresh run left the earlier run's plots/energy.png"

# plots: true: the run draws them at its end.
"$grist" run "$tmp/on.yaml" --out "$tmp/out" --threads 1 --quiet > "$tmp/log" 2>&1
rc=$?
[[ $rc -eq 0 ]] || fail "the run with plots: true exited $rc: $(cat "$tmp/log")"
for f in energy walls bed_height; do
  is_png "$tmp/out/plots/$f.png" || fail "plots: true did not write plots/$f.png: $(cat "$tmp/log")"
done
echo "grist plot: all checks passed"
