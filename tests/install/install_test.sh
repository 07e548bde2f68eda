#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR: `cmake --install` of the build into a temporary
# prefix, then, from that prefix alone:
#   - an outside project (tests/install/consumer) configured with find_package(ndrender CONFIG),
#     built and run: it computes a rotation power through ndrender::math;
#   - the installed executable renders an EXR still, which loads the installed image I/O module
#     from PREFIX/lib/ndrender (the executable looks at ../lib/ndrender from its own folder);
#   - the installed Python package imports and renders a frame, when the build has it.
# Prints "install test: all checks passed" at the end.
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"

cmake -S "$source/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log"
cmake --build "$work/consumer" >"$work/build.log"
"$work/consumer/half_turn_power"

(cd "$work" && env -u LD_LIBRARY_PATH "$prefix/bin/ndrender" render "$source/scenes/paper_fig1.json" \
   --frame 3 --width 64 --height 48 -o still.exr -q)
test -s "$work/still.exr" || { echo "FAIL: the installed ndrender wrote no EXR"; exit 1; }
echo "ok: the installed ndrender wrote an EXR through $prefix/lib/ndrender"

site=$(find "$prefix/lib" -path '*/dist-packages/ndrender/__init__.py' 2>/dev/null | head -n 1)
if [ -n "$site" ]; then
  (cd "$work" && PYTHONPATH=$(dirname "$(dirname "$site")") /usr/bin/python3 -c "
import ndrender, numpy as np
assert ndrender.__file__.startswith('$prefix'), ndrender.__file__
image = ndrender.Scene.load('$source/scenes/paper_fig1.json').resized(64, 48).render(3, dtype=np.uint8)
assert image.shape == (48, 64, 4) and image.max() > 0
print('ok: the installed Python package renders')")
fi
echo "install test: all checks passed"
