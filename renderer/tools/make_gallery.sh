#!/usr/bin/env bash
# make_gallery.sh: render the middle frame of every scene in scenes/ as a 320×240 thumbnail into
# scenes/images/<scene>.png (the pictures in the README). Run after setup.sh has built ndrender:
#   renderer/tools/make_gallery.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
ndrender=${1:-$root/build}/renderer/ndrender
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  case $name in
    hypercube_20d) continue ;;   # a benchmark scene: 10 M edges, not a thumbnail
    *.schema) continue ;;        # the JSON Schema, not a scene
  esac
  frames=$("$ndrender" render "$scene" -o "$tmp/$name" --list-frames | wc -l)
  middle=$((frames / 2))
  "$ndrender" render "$scene" -o "$tmp/$name" --frames "$middle" --width 320 --height 240 -q
  cp "$(ls "$tmp/$name"/frame_*.png | head -n 1)" "$root/scenes/images/$name.png"
  echo "scenes/images/$name.png (frame $middle)"
done
