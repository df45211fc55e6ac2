#!/usr/bin/env bash
# A user's OpenMP binding (OMP_PROC_BIND) keeps every core of the run:
# grist re-executes itself to set passive waiting (docs/performance.md,
# "Threads on a shared machine"), and libgomp had already pinned the first
# thread to one core, which the new image inherited, so --threads 2 ran on
# one thread with a warning. Needs two cores (skipped, exit 77, on one).
set -u
grist=$1
cores=$(nproc)
if (( cores < 2 )); then echo "one core: nothing to show"; exit 77; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$(dirname "$0")/small_bin.sh"
small_bin_scenario bind 100 0.002 "{interval: 0.001, series: [energy]}" > "$tmp/s.yaml"
for bind in true spread close; do
  out=$tmp/out-$bind
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_PROC_BIND=$bind "$grist" run "$tmp/s.yaml" --out "$out" --threads 2 --quiet \
    > "$tmp/log" 2>&1 || { cat "$tmp/log"; fail "OMP_PROC_BIND=$bind: the run failed"; }
  grep -q "more than the" "$tmp/log" && { cat "$tmp/log"; fail "OMP_PROC_BIND=$bind: --threads 2 was capped"; }
  grep -q '"threads": 2' "$out/run.json" || { grep threads "$out/run.json"; fail "OMP_PROC_BIND=$bind: run.json does not say 2 threads"; }
done
echo "OMP_PROC_BIND true, spread, close: 2 threads each"
