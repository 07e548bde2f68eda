#!/usr/bin/env bash
# expect_one_line.sh CODE CMD ARGS...: run CMD and fail unless it exits with CODE and its stderr is
# exactly one line (one '\n', at the end) that starts with "ndrender: error: " and holds no other
# control character. Echoes that line, then "[exit CODE]", for the test's PASS regex.
expected=$1; shift
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" >/dev/null 2>"$err"
code=$?
text=$(cat "$err"; printf x)  # the x keeps a trailing newline from being stripped
text=${text%x}
line=${text%$'\n'}
fail() {
  printf 'expect_one_line: %s; stderr was:\n' "$1" >&2
  cat -A "$err" >&2
  exit 1
}
[ "$code" = "$expected" ] || fail "exit code $code, expected $expected"
[ "$text" = "$line"$'\n' ] || fail "stderr does not end in a newline"
[[ "$line" == "ndrender: error: "* ]] || fail "stderr does not start with 'ndrender: error: '"
LC_ALL=C
[[ "$line" =~ [[:cntrl:]] ]] && fail "stderr is more than one line or holds a control character"
printf '%s\n[exit %s]\n' "$line" "$code"
