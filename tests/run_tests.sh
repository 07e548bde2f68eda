#!/usr/bin/env bash
# The README's test command: install what is missing, build, run every test.
#   tests/run_tests.sh             the whole suite (GoogleTest, CLI, golden images, exports, Slurm)
#   tests/run_tests.sh --sanitize  the same suite built with clang, ASan + UBSan (in build-asan/),
#                                  and each libFuzzer harness of tests/fuzz for
#                                  NDRENDER_FUZZ_SECONDS (default 30) from its seed corpus
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build
setup_flags=(--tests)
if [ "${1:-}" = --sanitize ]; then
  build=$root/build-asan
  setup_flags=(--sanitize)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
  export LSAN_OPTIONS=suppressions=$root/tests/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
elif [ -n "${1:-}" ]; then
  echo "run_tests.sh: unknown option '$1' (expected --sanitize)" >&2; exit 2
fi
"$root/renderer/tools/setup.sh" "${setup_flags[@]}"
ctest --test-dir "$build" --output-on-failure -j "${NDRENDER_JOBS:-$(nproc)}"
