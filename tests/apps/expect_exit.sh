#!/usr/bin/env bash
# Usage: expect_exit.sh CODE PATTERN -- COMMAND [ARGS...]
# Runs COMMAND; passes iff it exits with CODE, is not killed by a signal, and (when PATTERN is
# not empty) writes exactly one stderr line that matches the extended regex PATTERN.
set -u
want=$1; pattern=$2; shift 2
[ "$1" = "--" ] && shift
err=$(mktemp)
"$@" >/dev/null 2>"$err" </dev/null
code=$?
lines=$(wc -l <"$err")
if [ "$code" -ne "$want" ]; then
  echo "expected exit $want, got $code from: $*"; cat "$err"; rm -f "$err"; exit 1
fi
if [ -n "$pattern" ]; then
  if [ "$lines" -ne 1 ]; then echo "expected one stderr line, got $lines:"; cat "$err"; rm -f "$err"; exit 1; fi
  if ! grep -Eq -- "$pattern" "$err"; then echo "stderr does not match /$pattern/:"; cat "$err"; rm -f "$err"; exit 1; fi
fi
rm -f "$err"
exit 0
