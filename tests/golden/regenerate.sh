#!/usr/bin/env bash
# Regenerate the golden references: build the golden test program, then render every case's
# frames into tests/golden/<case>/reference/ (replacing the old ones). Look at the new frames
# (and `git diff --stat tests/golden`) before committing them.
#   tests/golden/regenerate.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
cmake --build "$build" --target golden_tests
NDRENDER_UPDATE_GOLDEN=1 ctest --test-dir "$build" -R Golden --output-on-failure
