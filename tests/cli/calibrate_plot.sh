#!/usr/bin/env bash
# grist plot on grist calibrate study folders (docs/calibrate.md, "Plots"):
# each example study (grid, optimise, bayesian) gets its figures as valid
# PNGs and exit 0; `plots: true` in the study draws them at the end, a
# failing plot only warns (exit 0), `plots: maybe` is refused (exit 2), and
# a rerun removes the earlier analysis's figures.
set -u
grist=$(realpath "${1:?usage: calibrate_plot.sh path/to/grist examples/studies}")
studies=$(realpath "${2:?}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
is_png() { [[ -s $1 ]] && [[ $(head -c 8 "$1" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]; }
cd "$tmp" || exit 1

declare -A figures=(
  [restitution_study]="target_bounce"
  [restitution_optimise]="target_bounce optimise"
  [restitution_bayesian]="target_bounce objective_map posterior_corner posterior_rounds"
)
for s in "${!figures[@]}"; do
  "$grist" calibrate "$studies/$s.yaml" --out "$s" --quiet > "$s.log" 2>&1 || fail "$s: $(cat "$s.log")"
  [[ ! -e $s/plots ]] || fail "$s: plots/ written without plots: true"
  "$grist" plot "$s" > "$s.plot.log" 2>&1
  rc=$?
  [[ $rc -eq 0 ]] || fail "grist plot $s exited $rc: $(cat "$s.plot.log")"
  for f in ${figures[$s]}; do
    is_png "$s/plots/$f.png" || fail "$s: plots/$f.png is not a PNG: $(cat "$s.plot.log")"
    grep -qx "$s/plots/$f.png" "$s.plot.log" || fail "$s: plots/$f.png is not in the list printed"
  done
  [[ $(ls "$s/plots" | wc -l) -eq $(wc -w <<< "${figures[$s]}") ]] || fail "$s: unexpected figures: $(ls "$s/plots")"
done

# plots: true in the study file: grist calibrate draws them at its end.
study() {  # $1 = plots
  sed "s|^base: .*|base: $studies/sphere_drop.yaml|; s|^output: .*|plots: $1|" "$studies/restitution_study.yaml"
}
study true > on.yaml
study maybe > bad.yaml
"$grist" calibrate bad.yaml --out bad --quiet > bad.log 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "plots: maybe exited $rc, expected 2"
grep -q "plots" bad.log || fail "the error does not name the key: $(cat bad.log)"
[[ ! -e bad ]] || fail "a refused study left a folder"

GRIST_PYTHON="$tmp/no-python3" "$grist" calibrate on.yaml --out on --quiet > on.log 2>&1
rc=$?
[[ $rc -eq 0 ]] || fail "a study whose plots failed exited $rc: $(cat on.log)"
[[ -s on/calibration.json ]] || fail "no calibration.json"
grep -q "warning: the plots of on failed" on.log || fail "no warning naming the folder: $(cat on.log)"

"$grist" calibrate on.yaml --out on --resume --quiet > on.log 2>&1 || fail "plots: true --resume: $(cat on.log)"
is_png on/plots/target_bounce.png || fail "plots: true did not draw plots/target_bounce.png: $(cat on.log)"
# A rerun removes the earlier analysis's figures, also when it cannot draw new ones.
GRIST_PYTHON="$tmp/no-python3" "$grist" calibrate on.yaml --out on --resume --quiet > on.log 2>&1 || fail "rerun: $(cat on.log)"
[[ ! -e on/plots ]] || fail "a rerun left the earlier figures in on/plots"
echo "grist plot on studies: all checks passed"
