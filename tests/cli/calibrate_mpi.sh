#!/usr/bin/env bash
# grist calibrate under mpirun (docs/calibrate.md, "Many machines: mpirun"):
# with 3 ranks (rank 0 scheduling, 2 workers running) the restitution study
# gives runs.csv, calibration.json and response_surfaces.csv byte for byte
# as a local --jobs 1 run, every run folder holds the files a local run
# writes, and the runs did go through the workers' temporary folders (which
# are gone afterwards); a study cut short resumes under mpirun without
# rerunning finished runs; the optimise example gives the same
# calibration.json; mpirun -np 1 runs locally; bad input exits 2 without
# leaving workers waiting. Skipped (exit 77) where grist has no MPI or
# mpirun is not installed.
set -u
grist=$(realpath "${1:?usage: calibrate_mpi.sh path/to/grist examples/studies HAVE_MPI}")
studies=$(realpath "${2:?}")
if [[ "${3:?}" != ON ]]; then echo "SKIP: grist was built without MPI (libopenmpi-dev, GRIST_MPI)"; exit 77; fi
if ! command -v mpirun > /dev/null; then echo "SKIP: mpirun is not installed (openmpi-bin)"; exit 77; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/same_study_file.sh"
cd "$tmp" || exit 1
mkdir wtmp
# --allow-run-as-root: CI runs as root; the workers' temporary folders under wtmp.
mpi() { local np=$1; shift; TMPDIR=$tmp/wtmp timeout 120 mpirun --allow-run-as-root --oversubscribe -np "$np" "$grist" "$@"; }
study=$studies/restitution_study.yaml

"$grist" calibrate "$study" --out one --jobs 1 --quiet > one.log 2>&1 || fail "local --jobs 1: $(cat one.log)"
mpi 3 calibrate "$study" --out m3 > m3.log 2>&1 || fail "mpirun -np 3: $(cat m3.log)"
for f in runs.csv calibration.json response_surfaces.csv; do same one/$f m3/$f || fail "$f differs between local and mpirun"; done
grep -q '2 at a time' m3.log || fail "3 ranks are not 2 runs at a time: $(cat m3.log)"
for d in one/runs/*; do
  r=${d##*/}
  [[ -s m3/runs/$r/results.json ]] || fail "m3/runs/$r has no results.json"
  [[ "$(ls "$d")" == "$(ls m3/runs/$r)" ]] || fail "m3/runs/$r holds $(ls m3/runs/$r), a local run $(ls "$d")"
  cmp "$d/scenario.yaml" m3/runs/$r/scenario.yaml || fail "$r: scenario.yaml differs"
  cmp "$d/energy.csv" m3/runs/$r/energy.csv || fail "$r: energy.csv differs"
  grep -q "$tmp/wtmp/grist-$r-" m3/runs/$r/run.json || fail "$r did not run in a worker's folder: $(cat m3/runs/$r/run.json)"
  seed=$(grep -o -- '--seed [0-9]*' "$d/run.json")
  [[ -n $seed && $(grep -o -- '--seed [0-9]*' m3/runs/$r/run.json) == "$seed" ]] || fail "$r: not run with $seed"
done
[[ -z "$(ls wtmp)" ]] || fail "the workers left their temporary folders: $(ls wtmp)"

# Cut short, as calibrate.sh does: runs.csv and the folders of three runs.
cp -r one part
head -n 4 one/runs.csv > part/runs.csv
rm -rf part/runs/p0003_r00 part/runs/p0004_r00 part/calibration.json
before=$(stat -c %Y.%s part/runs/p0000_r00/results.json)
sleep 1
mpi 3 calibrate "$study" --out part --resume > part.log 2>&1 || fail "mpirun --resume: $(cat part.log)"
same one/runs.csv part/runs.csv || fail "resumed runs.csv differs from the uninterrupted one"
same one/calibration.json part/calibration.json || fail "resumed calibration.json differs"
grep -q '5 runs (3 from an earlier call)' part.log || fail "resume reran finished runs: $(cat part.log)"
[[ $(grep -c 'finished, ' part.log) == 2 ]] || fail "resume ran other than the 2 missing runs: $(cat part.log)"
[[ $(stat -c %Y.%s part/runs/p0000_r00/results.json) == "$before" ]] || fail "a finished run was rewritten"
[[ -s part/runs/p0004_r00/results.json ]] || fail "the resumed run p0004_r00 has no results.json"

# One rank: rank 0 runs the study on the local cores.
mpi 1 calibrate "$study" --out m1 --jobs 2 --quiet > m1.log 2>&1 || fail "mpirun -np 1: $(cat m1.log)"
same one/calibration.json m1/calibration.json || fail "calibration.json differs between local and mpirun -np 1"
grep -q -- "--out m1/runs/p0000_r00" m1/runs/p0000_r00/run.json || fail "-np 1 did not run locally"

# optimise: one point a batch, the workers take turns.
opt=$studies/restitution_optimise.yaml
"$grist" calibrate "$opt" --out opt --quiet > opt.log 2>&1 || fail "local optimise: $(cat opt.log)"
mpi 3 calibrate "$opt" --out mopt --quiet > mopt.log 2>&1 || fail "mpirun optimise: $(cat mopt.log)"
for f in runs.csv calibration.json; do same opt/$f mopt/$f || fail "optimise $f differs between local and mpirun"; done

# Bad input on rank 0: exit 2 with the message, and the workers let go
# (timeout 120 in mpi() would end a hang with 124).
mpi 3 calibrate "$study" --out one > bad.log 2>&1
rc=$?
[[ $rc == 2 ]] || fail "a folder with a study, no --resume, under mpirun: exit $rc, not 2: $(cat bad.log)"
grep -q "holds a study" bad.log || fail "no message for the refused folder: $(cat bad.log)"
echo PASS
