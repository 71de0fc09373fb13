#!/usr/bin/env bash
# `terrapod record` on a machine without a display (DISPLAY unset: it must start its own under
# xvfb-run): two seconds of a scenario at 10 frames per second, 160x120, checked frame by frame.
# usage: record_headless.sh TERRAPOD CHECK_VIDEO
set -u
terrapod=$1 check=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
env -u DISPLAY -u WAYLAND_DISPLAY "$terrapod" record stand-flat --out "$dir/stand.mp4" --fps 10 \
  --size 160x120 --duration 2 || { echo "terrapod record failed with status $?"; exit 1; }
"$check" "$dir/stand.mp4" 20 160x120
