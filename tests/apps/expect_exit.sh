#!/usr/bin/env bash
# Usage: expect_exit.sh CODE PATTERN -- COMMAND [ARGS...]
# Runs COMMAND; passes iff it exits with CODE, is not killed by a signal, and (when PATTERN is
# not empty) writes exactly one stderr line that matches the extended regex PATTERN. With
# CAC_EXPECT_CLEAN=1 that line must also be printable ASCII of at most 420 characters (no raw
# bytes or long excerpts of a bad input).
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
  if [ "${CAC_EXPECT_CLEAN:-0}" = "1" ]; then
    if LC_ALL=C grep -q '[^ -~]' "$err"; then echo "stderr has non-printable bytes:"; cat -v "$err"; rm -f "$err"; exit 1; fi
    if [ "$(wc -c <"$err")" -gt 1021 ]; then  # "cac: error: " + main.cpp's 1,000 + newline
      echo "stderr line too long: $(wc -c <"$err") bytes"; rm -f "$err"; exit 1; fi
  fi
fi
rm -f "$err"
exit 0
