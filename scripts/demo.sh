#!/usr/bin/env bash
# Install, build, and run the main demo: 4,000 beads settling in a box.
# Results land in out/settle-demo/ (results.json, CSV series, VTK frames).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/apps/grist/grist run examples/settle_demo.yaml
