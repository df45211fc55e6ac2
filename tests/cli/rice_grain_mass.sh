#!/usr/bin/env bash
# examples/rice_lifted_cylinder.yaml builds its 7.6 mm rice grain so that it
# weighs what the rice-stacking paper's grains weigh: 3,500 grains of
# 101.15 g, i.e. 28.90 mg a grain (26.6 mm3 at 1086 kg/m3). The clump's
# union volume comes from grist's exact collinear-sphere integration, so
# the mass `grist check` prints must match within 0.5 % (it prints 3
# significant digits, 0.2 %): a changed diameter, sphere count or density
# fails here.
set -euo pipefail
grist="$1"
scenario="$(dirname "$0")/../../examples/rice_lifted_cylinder.yaml"
out="$("$grist" check "$scenario")"
mass="$(echo "$out" | sed -n 's/.*mean mass \([0-9.eE+-]*\) kg.*/\1/p' | head -1)"
if [ -z "$mass" ]; then
  echo "no 'mean mass' in grist check's output:"; echo "$out"; exit 1
fi
awk -v m="$mass" 'BEGIN {
  want = 101.15e-3 / 3500
  rel = (m - want) / want; if (rel < 0) rel = -rel
  printf "grain mass %.4g kg, paper %.4g kg, off by %.2f %%\n", m, want, 100 * rel
  exit (rel < 0.005 ? 0 : 1)
}'
