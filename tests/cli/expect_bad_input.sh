#!/usr/bin/env bash
# Runs a terrapod command that must be refused as bad input: exit status 2 and exactly one
# line on stderr that contains the given text.
# usage: expect_bad_input.sh TEXT COMMAND [ARGS...]
set -u
text=$1
shift
err=$(mktemp)
"$@" >/dev/null 2>"$err"
status=$?
lines=$(wc -l <"$err")
message=$(cat "$err")
rm -f "$err"
if [ "$status" -ne 2 ]; then echo "expected exit status 2, got $status: $message"; exit 1; fi
if [ "$lines" -ne 1 ]; then echo "expected one line on stderr, got $lines: $message"; exit 1; fi
case "$message" in
  *"$text"*) echo "ok: $message" ;;
  *) echo "expected the message to contain '$text', got: $message"; exit 1 ;;
esac
