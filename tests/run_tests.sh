#!/usr/bin/env bash
# The README's test command: install what is missing, build, run every test.
#   tests/run_tests.sh             the whole suite (GoogleTest, CLI, golden images, exports, Slurm)
#                                  on the release build, then the sanitizer pass's quick part:
#                                  the same sources built with clang, ASan + UBSan (build-asan/),
#                                  the tests below, and each libFuzzer harness of tests/fuzz for
#                                  NDRENDER_FUZZ_SECONDS (default 30) from its seed corpus
#   tests/run_tests.sh --release   the release suite alone (a quicker local run)
#   tests/run_tests.sh --sanitize  the sanitizer pass alone, with its whole suite
#
# The sanitizer pass's quick part (setup.sh --sanitize --quick: without the programs of the glTF
# tool checks, which it does not run) leaves out, to keep CI well under 20 minutes, the tests that
# exercise other programs more than ndrender's memory (three.js and the glTF validator under node,
# the HTML viewer in Chromium,
# Slurm, POV-Ray, rsvg and poppler, ffmpeg, clang-format, Python) and the numerical tests of the
# rotation powers, decompositions and Gaussian methods at large n and of the experiment (Eigen
# at -O1 under ASan: each takes 10-35 s there), and the bit-for-bit check of a 17-cube drawn in
# two passes (9 s there; its one-colour twin, which runs the same passes, stays). The release
# pass runs them all, and --sanitize
# runs them under the sanitizers too.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${NDRENDER_JOBS:-$(nproc)}
# Unity builds for both passes (renderer/tools/setup.sh), for builds from an empty ccache, as on a
# new machine (tests/bench/RESULTS.md, CI from an empty ccache); NDRENDER_UNITY=0 builds file by file.
export NDRENDER_UNITY=${NDRENDER_UNITY:-1}
mode=${1:-all}
case "$mode" in
  all | --release | --sanitize) ;;
  *) echo "run_tests.sh: unknown option '$mode' (expected --release or --sanitize)" >&2; exit 2 ;;
esac

release_pass() {
  "$root/renderer/tools/setup.sh" --tests
  ctest --test-dir "$root/build" --output-on-failure -j "$jobs"
}

# sanitizer_pass [--quick] [CTEST_ARGS…]
sanitizer_pass() {
  local setup_args=(--sanitize)
  if [ "${1:-}" = --quick ]; then setup_args+=(--quick); shift; fi
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
  # intercept_tls_get_addr=0: LeakSanitizer's tracking of __tls_get_addr crashes its own tracer at
  # exit ("Tracer caught signal 11", exit 1, no leak report) in processes that dlopen the image I/O
  # module (OpenImageIO's libraries use dynamic TLS): every `experiment gaussian` run here, and
  # intermittently others; google/sanitizers#1322. Leaks are still reported.
  export LSAN_OPTIONS=suppressions=$root/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  "$root/renderer/tools/setup.sh" "${setup_args[@]}"
  ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" "$@"
}

quick_exclude='^(ExportGltf|ViewerBrowser|FarmSlurm|PovCrossCheck|VectorCrossCheck|CliExportPovRenders|MediaTest|python_|format$'
quick_exclude+='|Dimensions/|RotationPower|RotationDecomposition|GaussianMethods|GaussianInterpolation'
quick_exclude+='|ExperimentGaussian|ExperimentMatches|GaussianExperiment|GaussianCliMatches|CliExportGltfTooLarge'
quick_exclude+='|FrameRenderer\.PassesOf)'

case "$mode" in
  all) release_pass; sanitizer_pass --quick -E "$quick_exclude" ;;
  --release) release_pass ;;
  --sanitize) sanitizer_pass ;;
esac
