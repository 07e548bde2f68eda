#!/usr/bin/env bash
# export_gltf_check.sh NDRENDER GLTF_EXPECT NODE NODE_DIR SCENE OUT_STEM EXT... [-- OPTION...]
# Exports SCENE with `ndrender export gltf` (and the OPTIONs, e.g. --faces --edges tubes) to
# OUT_STEM.EXT for each EXT (glb, gltf), works out from the scene what a client must see
# (gltf_expect, given the same OPTIONs), then runs the real-tool checks (gltf_checks.sh: Khronos
# validator, 0 errors and 0 warnings; three.js GLTFLoader).
set -uo pipefail
ndrender=$1 expect_tool=$2 node=$3 node_dir=$4 scene=$5 stem=$6; shift 6
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
exts=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do exts+=("$1"); shift; done
[ $# -gt 0 ] && shift  # the "--"
options=("$@")
files=()
for ext in "${exts[@]}"; do
  "$ndrender" export gltf "$scene" -o "$stem.$ext" "${options[@]}" || { echo "export_gltf_check: ndrender export gltf ${options[*]} failed for $scene" >&2; exit 1; }
  files+=("$stem.$ext")
done
"$expect_tool" "$scene" "$stem.expect.json" "${options[@]}" || exit 1
exec "$here/gltf_checks.sh" "$node" "$node_dir" "$stem.expect.json" "${files[@]}"
