#!/usr/bin/env bash
# run_fuzzer.sh FUZZER CORPUS ARTIFACTS: one bounded libFuzzer run, as ctest runs it.
#
# Fuzzes for NDRENDER_FUZZ_SECONDS (default 30) from a temporary copy of CORPUS (the committed
# seeds stay as they are), with one job, a 10 s limit per input and a 6 GiB memory limit (above the
# cost model's 2 GiB plus ASan's overhead). A failing input is kept in ARTIFACTS/<fuzzer>/ and the
# run fails; rerun it with `FUZZER ARTIFACTS/<fuzzer>/crash-…`.
set -euo pipefail
fuzzer=$1 corpus=$2 artifacts=$3/$(basename "$1")
seconds=${NDRENDER_FUZZ_SECONDS:-30}
work=$(mktemp -d "${TMPDIR:-/tmp}/ndr_fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp -R "$corpus/." "$work/"
mkdir -p "$artifacts"
status=0
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=6144 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "$work" || status=$?
if [ $status != 0 ]; then
  echo "run_fuzzer.sh: $(basename "$fuzzer") failed (exit $status); the input is in $artifacts/" >&2
fi
exit $status
