#!/usr/bin/env bash
# setup.sh: install what is missing (Debian 12, as root), then configure and build ndrender.
#
#   renderer/tools/setup.sh            packages to build and run ndrender (and its Python module,
#                                      renderer/python), then build it
#   renderer/tools/setup.sh --tests    also what the test suite needs (GoogleTest, Benchmark,
#                                      cairo, POV-Ray, Slurm, pytest and Jupyter's nbconvert,
#                                      rsvg-convert and pdftoppm for the SVG and PDF cross-checks,
#                                      the pinned npm packages, Chromium for the HTML viewer's
#                                      checks)
#   renderer/tools/setup.sh --sanitize build into build-asan/ with clang, ASan + UBSan instead,
#                                      and the libFuzzer harnesses of tests/fuzz
#   renderer/tools/setup.sh --sanitize --quick
#                                      the same without what the sanitizer pass's quick part
#                                      does not run (tests/run_tests.sh): the glTF checks by the
#                                      real tools and their programs (NDRENDER_GLTF_TOOL_CHECKS)
#
# It is idempotent: packages already installed are not touched, apt-get update runs only when
# something has to be installed, and the build is incremental.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
want_tests=0
sanitize=0
quick=0
for arg in "$@"; do
  case $arg in
    --tests) want_tests=1 ;;
    --sanitize) sanitize=1; want_tests=1 ;;
    --quick) quick=1 ;;
    *) echo "setup.sh: unknown option '$arg' (expected --tests, --sanitize or --quick)" >&2; exit 2 ;;
  esac
done
if [ $quick = 1 ] && [ $sanitize = 0 ]; then
  echo "setup.sh: --quick goes with --sanitize" >&2; exit 2
fi

say() { printf '[setup] %s\n' "$*" >&2; }

packages=(cmake g++ ninja-build ccache pkg-config libeigen3-dev libopenimageio-dev openimageio-tools
          libtinygltf-dev nlohmann-json3-dev zlib1g-dev libcli11-dev fonts-dejavu-core povray
          python3-dev pybind11-dev python3-numpy python3-venv ffmpeg libcairo2-dev libfreetype-dev libfontconfig-dev libdeflate-dev
          libcpp-httplib-dev texlive-latex-base dvisvgm)
if [ $want_tests = 1 ]; then
  packages+=(googletest libgtest-dev libgmock-dev libbenchmark-dev slurm-wlm munge python3-jsonschema
             clang-format python3-pytest jupyter-nbconvert python3-ipykernel librsvg2-bin poppler-utils
             hyperfine python3-pil chromium python3-build time)
fi
# libFuzzer and the sanitizer runtimes are in libclang-rt-14-dev, only a recommended package of
# clang's (and recommends are not installed): named here.
if [ $sanitize = 1 ]; then packages+=(clang libclang-rt-14-dev); fi
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" != 0 ]; then
    say "missing packages: ${missing[*]}; run this script as root to install them"; exit 1
  fi
  say "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q >/dev/null
  apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
fi

# npm packages, pinned by package-lock.json: the glTF checks' (validator, three.js) and the HTML
# viewer checks' (playwright-core, which drives Debian's Chromium and downloads no browser).
for node_dir in "$root/tests/export/node" "$root/tests/viewer/node"; do
  if [ $want_tests = 1 ] && [ -f "$node_dir/package-lock.json" ]; then
    stamp=$node_dir/node_modules/.package-lock.json
    if [ ! -f "$stamp" ] || [ "$node_dir/package-lock.json" -nt "$stamp" ]; then
      say "installing the pinned npm packages in ${node_dir#"$root"/}"
      (cd "$node_dir" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
    fi
  fi
done

build=$root/build
flags=(-DCMAKE_BUILD_TYPE=Release)
if [ $sanitize = 1 ]; then
  build=$root/build-asan
  # -O1 -g1: fast enough to run the whole suite, line tables for the sanitizers' stack traces;
  # no NDEBUG, so Eigen's assertions and the project's debug checks are on as well.
  # clang++, for libFuzzer: the fuzzers link the objects of this same build (tests/fuzz).
  # SIMD compiled out (-DNDRENDER_SIMD=OFF, core/simd.h): this pass is also the test command's
  # build without intrinsics, the one any CPU runs, so its portable kernels are checked under the
  # sanitizers; the release pass checks the SSE2 and AVX2 kernels against them bit for bit.
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
         -DCMAKE_CXX_COMPILER=clang++ -DNDRENDER_SANITIZE=ON -DNDRENDER_BUILD_BENCHMARKS=OFF
         -DNDRENDER_SIMD=OFF)
  # A build-asan/ configured with another compiler (g++, before the fuzzers) cannot switch: start
  # its configuration afresh (the objects come back from ccache).
  cache=$build/CMakeCache.txt
  if [ -f "$cache" ] && ! grep -q '^CMAKE_CXX_COMPILER:[^=]*=.*clang++' "$cache"; then
    say "build-asan/ was configured with another compiler; configuring it again for clang++"
    rm -rf "$cache" "$build/CMakeFiles"
  fi
fi
[ $want_tests = 1 ] || flags+=(-DNDRENDER_BUILD_TESTS=OFF -DNDRENDER_BUILD_BENCHMARKS=OFF)
# Given every time, so that a build-asan/ configured by --quick gets them back without it.
if [ $quick = 1 ]; then
  flags+=(-DNDRENDER_GLTF_TOOL_CHECKS=OFF)
else
  flags+=(-DNDRENDER_GLTF_TOOL_CHECKS=ON)
fi
if [ $want_tests = 1 ] && [ $sanitize = 0 ]; then
  flags+=(-DNDRENDER_BUILD_TESTS=ON -DNDRENDER_BUILD_BENCHMARKS=ON)
fi

# NDRENDER_UNITY=1 (tests/run_tests.sh sets it, so CI has it): CMake unity builds, each target's
# sources compiled NDRENDER_UNITY_BATCH (default 8) at a time in one translation unit, so the
# headers (Eigen, nlohmann/json, GoogleTest) are parsed and their templates instantiated once per
# batch instead of once per file: less compiling from an empty ccache (README, Performance). The
# default, 0, compiles each file alone: an edit rebuilds one file, not its batch.
if [ "${NDRENDER_UNITY:-0}" = 1 ]; then
  flags+=(-DCMAKE_UNITY_BUILD=ON "-DCMAKE_UNITY_BUILD_BATCH_SIZE=${NDRENDER_UNITY_BATCH:-8}")
else
  flags+=(-DCMAKE_UNITY_BUILD=OFF)
fi

cmake -S "$root" -B "$build" -G Ninja "${flags[@]}" >/dev/null
jobs=${NDRENDER_JOBS:-$(nproc)}
say "building in ${build#"$root"/} with $jobs jobs"
cmake --build "$build" -j "$jobs"

# The Python module, where Debian's /usr/bin/python3 finds it (README, Python): release builds,
# as root. Only the package (install component "python"; `cmake --install build` alone installs
# the executable, the library and its CMake config too, README, "Using the library").
if [ $sanitize = 0 ] && [ "$(id -u)" = 0 ] && [ -d "$build/python" ]; then
  cmake --install "$build" --component python >/dev/null
  say "installed the Python module for /usr/bin/python3 (import ndrender)"
fi
