#!/usr/bin/env bash
# make_face_dataset.sh [OUT_DIR]: renders the face data set of the Gaussian experiment
# (`ndrender experiment gaussian`, paper §4.2), a stand-in for Yale Face Database B, which cannot
# be fetched here.
#
# face_relief.pov (beside this script) is rendered with POV-Ray under its 45 light directions from
# three camera angles about the vertical axis, θ₀, (θ₀+θ₁)/2 and θ₁, at 28×32 pixels, 8-bit
# greyscale, into
#   OUT_DIR/a/light00.png … light44.png        camera at θ₀   (default 0°, frontal)
#   OUT_DIR/middle/light00.png … light44.png   camera at (θ₀+θ₁)/2
#   OUT_DIR/b/light00.png … light44.png        camera at θ₁   (default 24°)
# The default angles follow Yale Face Database B's poses: frontal, 12° and 24° off the camera axis.
# OUT_DIR defaults to tests/data/faces. Set THETA0 / THETA1 (degrees) to change the angles.
# The PNGs are rewritten by oiiotool without POV-Ray's render-date chunks, so a re-render gives
# byte-identical files (POV-Ray's pixels are deterministic).
#
# Needs povray and oiiotool (renderer/tools/setup.sh installs both). Takes a few seconds.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/tests/data/faces}
theta0=${THETA0:-0}
theta1=${THETA1:-24}
middle=$(awk -v a="$theta0" -v b="$theta1" 'BEGIN { printf "%.10g", (a + b) / 2 }')

for tool in povray oiiotool; do
  command -v "$tool" >/dev/null || { echo "make_face_dataset.sh: $tool is missing (run renderer/tools/setup.sh as root)" >&2; exit 1; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/face_relief.pov" "$work/"

render_set() {  # render_set NAME ANGLE
  local name=$1 angle=$2
  mkdir -p "$work/$name" "$out/$name"
  # One POV-Ray run per set: an animation whose frame_number is the light index 0..44.
  # +A0.1 +AM2 +R3: adaptive anti-aliasing, so that 28×32 pixels average the relief smoothly.
  if ! (cd "$work" && povray +Iface_relief.pov "+O$name/light.png" +W28 +H32 -D -V +FN8 Grayscale_Output=on \
          +A0.1 +AM2 +R3 +KFI0 +KFF44 "Declare=Camera_Angle=$angle" >"$work/$name.log" 2>&1); then
    echo "make_face_dataset.sh: povray failed for set $name; its log:" >&2
    tail -20 "$work/$name.log" >&2
    exit 1
  fi
  rm -f "$out/$name"/light*.png
  # One oiiotool run over the 45 frames: drop the date, software and comment chunks.
  oiiotool --nosoftwareattrib --frames 0-44 "$work/$name/light%02d.png" --eraseattrib Comment \
    --eraseattrib DateTime --eraseattrib Software -d uint8 -o "$out/$name/light%02d.png"
  echo "[faces] $name: camera at $angle degrees, $(ls "$out/$name" | wc -l) images in ${out#"$root"/}/$name" >&2
}

render_set a "$theta0"
render_set middle "$middle"
render_set b "$theta1"
