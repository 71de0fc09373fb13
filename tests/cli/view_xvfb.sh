#!/usr/bin/env bash
# `terrapod view` in a virtual display: one simulated second in the window, then the picture it
# showed last is written as a PNG and checked.
# usage: view_xvfb.sh TERRAPOD CHECK_VIDEO
set -u
terrapod=$1 check=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 800x600x24" "$terrapod" view stand-flat \
  --size 320x240 --quit-after 1 --screenshot "$dir/view.png" ||
  { echo "terrapod view failed with status $?"; exit 1; }
"$check" "$dir/view.png" 1 320x240
