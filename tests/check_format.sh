#!/usr/bin/env bash
# Fails when a C++ file of the project differs from .clang-format (clang-format 14, Debian 12's).
# Run from the test command as the ctest test `format`; fix with
#   git ls-files '*.cpp' '*.h' | xargs clang-format -i
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
if ! command -v clang-format >/dev/null; then
  echo "check_format.sh: clang-format is missing (renderer/tools/setup.sh --tests installs it)" >&2
  exit 1
fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h')
else
  mapfile -t files < <(find renderer tests -name node_modules -prune -o \( -name '*.cpp' -o -name '*.h' \) -print)
fi
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
# One clang-format process for every file: it goes on past a file that differs and names each one
# ("<file>:<line>:<col>: error: code should be clang-formatted"). A process per file would spend
# most of its CPU starting clang-format, once for every file.
[ ${#existing[@]} -gt 0 ] || { echo "check_format.sh: no C++ files found" >&2; exit 1; }
rc=0
report=$(clang-format --dry-run -Werror "${existing[@]}" 2>&1 >/dev/null) || rc=$?
mapfile -t bad < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' \
                     <<<"$report" | uniq)
if [ $rc != 0 ] && [ ${#bad[@]} = 0 ]; then
  # Not a formatting difference (an unreadable file, a bad .clang-format): clang-format's words.
  printf '%s\n' "$report" >&2
  echo "check_format.sh: clang-format failed (exit $rc)" >&2
  exit 1
fi
if [ ${#bad[@]} -gt 0 ]; then
  echo "check_format.sh: ${#bad[@]} of ${#files[@]} files differ from .clang-format:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "fix with: clang-format -i ${bad[*]}" >&2
  exit 1
fi
echo "check_format.sh: all ${#files[@]} C++ files follow .clang-format"
