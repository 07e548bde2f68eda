#!/usr/bin/env bash
# gltf_checks.sh NODE NODE_DIR EXPECT.json FILE...: the real-tool checks of exported glTF files.
#   1. the Khronos glTF-Validator: 0 errors and 0 warnings (node/validate.mjs);
#   2. three.js's GLTFLoader in Node: counts, duration and per-frame positions (node/three_check.mjs).
# It FAILS (never skips) when the pinned npm packages are missing: renderer/tools/setup.sh --tests
# installs them, so their absence in a test run is a broken setup, not an optional feature.
set -uo pipefail
node=$1 node_dir=$2 expect=$3; shift 3
if ! [ -x "$node" ]; then
  echo "gltf_checks: node not found (CMake's find_program(NODE node) found none); run renderer/tools/setup.sh --tests" >&2
  exit 1
fi
for pkg in gltf-validator three; do
  if [ ! -f "$node_dir/node_modules/$pkg/package.json" ]; then
    echo "gltf_checks: $node_dir/node_modules/$pkg is missing; run renderer/tools/setup.sh --tests (npm ci)" >&2
    exit 1
  fi
done
status=0
"$node" "$node_dir/validate.mjs" "$@" || status=1
for f in "$@"; do
  "$node" "$node_dir/three_check.mjs" "$f" "$expect" || status=1
done
exit $status
