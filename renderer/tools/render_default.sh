#!/usr/bin/env bash
# The README's main command: install what is missing, build, render the default scene
# (the paper's Fig. 1) into out/paper_fig1/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/renderer/tools/setup.sh"
cd "$root"
build/renderer/ndrender render scenes/paper_fig1.json -o out/paper_fig1 "$@"
