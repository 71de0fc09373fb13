#!/usr/bin/env bash
# terrapod bench on a small course, with one job and with two: both write the table, the JSON,
# the CSV and the chart, the runs are all there, and every run's result is the same whatever the
# job count (the CSV holds no timing).
# usage: bench_check.sh TERRAPOD COURSE_DIR OUT_DIR
set -eu
terrapod=$1 course=$2 out=$3
rm -rf "$out"
fail() { echo "FAIL: $*"; exit 1; }

"$terrapod" bench "$course" --jobs 1 --out "$out/j1" >"$out.j1.txt" 2>/dev/null || fail "jobs 1"
"$terrapod" bench "$course" --jobs 2 --out "$out/j2" >"$out.j2.txt" 2>/dev/null || fail "jobs 2"
scenarios=$(find "$course" -name '*.yaml' | wc -l)
runs=$((2 * scenarios))
for j in j1 j2; do
  for f in results.json results.csv success-by-difficulty.svg; do
    [ -s "$out/$j/$f" ] || fail "$j: no $f"
  done
  [ "$(($(wc -l <"$out/$j/results.csv") - 1))" -eq "$runs" ] || fail "$j: CSV rows != $runs"
  [ "$(grep -c '"outcome"' "$out/$j/results.json")" -eq "$runs" ] || fail "$j: JSON runs != $runs"
  [ "$(grep -c '<polyline' "$out/$j/success-by-difficulty.svg")" -eq 2 ] || fail "$j: SVG lines"
  # the table: a row per family and controller, and the whole course
  for family in flat steps all; do
    for controller in terrapod fixed-tripod; do
      grep -Eq "^$family +$controller " "$out.$j.txt" || fail "$j: no row $family $controller"
    done
  done
done
cmp "$out/j1/results.csv" "$out/j2/results.csv" || fail "results differ between --jobs 1 and 2"
# the table's success counts agree with the CSV
for controller in terrapod fixed-tripod; do
  csv=$(grep -c ",$controller,[0-9]*,success," "$out/j1/results.csv" || true)
  pct=$(grep -E "^all +$controller " "$out.j1.txt" | awk '{print $4}' | tr -d '%')
  want=$(awk -v s="$csv" -v n="$scenarios" 'BEGIN { printf "%.0f", 100 * s / n }')
  [ "$pct" = "$want" ] || fail "$controller: table says $pct%, CSV $csv of $scenarios"
done
echo "ok: $runs runs, identical with 1 and 2 jobs"
cat "$out.j1.txt"
