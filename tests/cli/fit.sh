#!/usr/bin/env bash
# grist fit breakage / t10: exit codes, the output files, and bad input named
# by file, line and column (docs/fit.md). Usage: fit.sh GRIST SOURCE_DIR
set -u
grist=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect RC PATTERN cmd...: exit code and a pattern in stderr
  local rc=$1 pat=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  [ "$got" = "$rc" ] || { cat "$tmp/err"; fail "$* exited $got, expected $rc"; }
  [ -z "$pat" ] || grep -q -- "$pat" "$tmp/err" || { cat "$tmp/err"; fail "$*: no '$pat' in stderr"; }
}
edges=4e-3,4.5e-3,5e-3,5.5e-3,6e-3
expect 0 "" "$grist" fit breakage "$src/examples/data/corn_compression_tests.csv" --classes $edges --k-p 53.43e6 --out "$tmp/o"
for f in fit.json classes.csv breakage.yaml; do [ -s "$tmp/o/$f" ] || fail "no $f"; done
[ "$(grep -c . "$tmp/o/classes.csv")" = 5 ] || fail "classes.csv: expected a header and 4 classes"
grep -q "tavares: {e_inf:" "$tmp/o/breakage.yaml" || fail "breakage.yaml has no tavares block"
grep -q PLACEHOLDER "$tmp/o/breakage.yaml" || fail "breakage.yaml does not mark its placeholders"
# A force record: rises linearly to 10 N at 1 mm, drops: E = 0.5 x 10 x 1e-3 = 5 mJ per grain.
printf 'displacement,force\n0,0\n0.0005,5\n0.001,10\n0.0011,2\n' >"$tmp/c.csv"
printf 'displacement,force\n0,0\n0.001,10\n0.002,12\n' >"$tmp/never.csv"
printf 'grain,mass,size,curve\n' >"$tmp/t.csv"
for k in 1 2 3; do echo "g$k,1e-4,5e-3,c.csv" >>"$tmp/t.csv"; done
expect 0 "" "$grist" fit breakage "$tmp/t.csv"
/usr/bin/python3 -c "import json,sys; e=json.load(open(sys.argv[1]))['classes'][0]['specific_energies']; assert all(abs(v-50)<1e-12 for v in e), e" "$tmp/t_fit/fit.json" || fail "curve energy: expected e50 = 5e-3 J / 1e-4 kg = 50 J/kg"
# Bad input: exit 2 with the place.
printf 'grain,mass,size,energy\ng1,-1,5e-3,0.01\n' >"$tmp/neg.csv"
expect 2 "neg.csv:2.*mass" "$grist" fit breakage "$tmp/neg.csv"
printf 'grain,mass,size,energy\ng1,1e-4,abc,0.01\n' >"$tmp/nan.csv"
expect 2 "nan.csv:2.*column 3" "$grist" fit breakage "$tmp/nan.csv"
printf 'grain,mass,energy\ng1,1e-4,0.01\n' >"$tmp/miss.csv"
expect 2 "column 'size'" "$grist" fit breakage "$tmp/miss.csv"
printf 'grain,mass,size,curve\ng1,1e-4,5e-3,nothere.csv\n' >"$tmp/nofile.csv"
expect 2 "nofile.csv:2.*nothere.csv" "$grist" fit breakage "$tmp/nofile.csv"
printf 'grain,mass,size,curve\ng1,1e-4,5e-3,never.csv\n' >"$tmp/nodrop.csv"
expect 2 "never drops" "$grist" fit breakage "$tmp/nodrop.csv"
printf 'grain,mass,size,energy\ng1,1e-4,5e-3,0.01\ng2,1e-4,5e-3,0.02\n' >"$tmp/few.csv"
expect 2 "at least 3 tests" "$grist" fit breakage "$tmp/few.csv"
expect 2 "no such file" "$grist" fit breakage "$tmp/absent.csv"
# t10: exact data of A = 0.4, b = 0.01 kg/J.
printf 'energy,t10\n' >"$tmp/dw.csv"
for E in 20 50 100 200 400; do awk -v E=$E 'BEGIN{printf "%d,%.15g\n", E, 0.4*(1-exp(-0.01*E))}' >>"$tmp/dw.csv"; done
expect 0 "" "$grist" fit t10 "$tmp/dw.csv" --out "$tmp/t10"
/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert abs(j['A']['value']-0.4)<1e-8 and abs(j['b']['value']-0.01)<1e-10, j" "$tmp/t10/t10_fit.json" || fail "t10 fit"
printf 'energy,t10\n20,1.5\n' >"$tmp/dwbad.csv"
expect 2 "dwbad.csv:2.*t10" "$grist" fit t10 "$tmp/dwbad.csv"
echo "fit: ok"
