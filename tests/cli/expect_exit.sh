#!/usr/bin/env bash
# expect_exit.sh CODE CMD ARGS...: run CMD, echo everything it printed, and fail unless it exited
# with CODE. Used by ndrender_add_cli_test, whose PASS regex then checks the message.
expected=$1; shift
"$@" 2>&1
code=$?
if [ "$code" != "$expected" ]; then
  echo "expect_exit: exit code $code, expected $expected" >&2
  exit 1
fi
echo "[exit $code]"
