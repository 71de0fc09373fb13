#!/usr/bin/env bash
# `terrapod run --check`: exit status 0 for a run that meets its scenario's expectations, 3 for
# one that misses one, and the verdict lines in the summary.
# usage: run_check.sh TERRAPOD EXPECT_DIR
set -u
T=$1
dir=$2
"$T" run "$dir/met.yaml" --check >/tmp/run_check_met.$$ 2>&1
status=$?
if [ "$status" -ne 0 ]; then echo "met.yaml: expected status 0, got $status"; cat /tmp/run_check_met.$$; exit 1; fi
grep -q "expected settled_time below 2: .*, met" /tmp/run_check_met.$$ || { echo "no verdict line"; cat /tmp/run_check_met.$$; exit 1; }
"$T" run "$dir/unmet.yaml" --check >/tmp/run_check_unmet.$$ 2>&1
status=$?
if [ "$status" -ne 3 ]; then echo "unmet.yaml: expected status 3, got $status"; cat /tmp/run_check_unmet.$$; exit 1; fi
grep -q "EXPECTATIONS NOT MET" /tmp/run_check_unmet.$$ || { echo "no outcome line"; exit 1; }
grep -q "expected settled_time below 0.5: .*, NOT MET" /tmp/run_check_unmet.$$ || { echo "no verdict"; exit 1; }
# without --check the same run exits 0: it ran
"$T" run "$dir/unmet.yaml" --quiet || { echo "without --check: status $?"; exit 1; }
rm -f /tmp/run_check_met.$$ /tmp/run_check_unmet.$$
echo "ok"
