#!/usr/bin/env bash
# `terrapod run --start K` reruns terrapod bench's start K: the same result, and a start other
# than the scenario's own.
# usage: run_start.sh TERRAPOD SCENARIO_FILE
set -u
T=$1
file=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir "$dir/course"
cp "$file" "$dir/course/"
"$T" bench "$dir/course" --controller terrapod --starts 2 --jobs 1 --out "$dir/bench" --quiet ||
  { echo "bench failed"; exit 1; }
"$T" run "$dir/course/$(basename "$file")" --start 1 --json "$dir/one.json" --quiet ||
  { echo "run --start 1 failed"; exit 1; }
"$T" run "$dir/course/$(basename "$file")" --json "$dir/zero.json" --quiet ||
  { echo "run failed"; exit 1; }
distance() { grep -o '"distance": *[-0-9.e+]*' "$1" | head -n "${2:-1}" | tail -n 1; }
# the bench's runs, start 0 then start 1, each with its distance
bench_zero=$(distance "$dir/bench/results.json" 1)
bench_one=$(distance "$dir/bench/results.json" 2)
[ -n "$bench_one" ] || { echo "no distance in the bench's results"; exit 1; }
[ "$(distance "$dir/one.json")" = "$bench_one" ] ||
  { echo "run --start 1: $(distance "$dir/one.json"), bench start 1: $bench_one"; exit 1; }
[ "$(distance "$dir/zero.json")" = "$bench_zero" ] ||
  { echo "run: $(distance "$dir/zero.json"), bench start 0: $bench_zero"; exit 1; }
[ "$bench_one" != "$bench_zero" ] || { echo "start 1 ran as start 0 did"; exit 1; }
echo "ok"
