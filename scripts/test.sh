#!/usr/bin/env bash
# Install, build, and run the test suite (labels unit, verification, regression).
# The slow calibration label is opt-in: scripts/test.sh -L calibration
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
labels='unit|verification|regression'
if [ $# -gt 0 ]; then
  ctest --test-dir build --output-on-failure "$@"
else
  ctest --test-dir build --output-on-failure -L "$labels"
fi
