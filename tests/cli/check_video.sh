#!/usr/bin/env bash
# Checks a video (or a PNG) as ffmpeg reads it back: the frame count, the frame size, and that
# no frame is all one colour (a black or empty picture is the usual way rendering fails).
# usage: check_video.sh FILE FRAMES WIDTHxHEIGHT
set -u
file=$1 frames=$2 size=$3
[ -s "$file" ] || { echo "no file: $file"; exit 1; }
got_size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=s=x:p=0 "$file")
[ "$got_size" = "$size" ] || { echo "expected size $size, got '$got_size'"; exit 1; }
got_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$file")
[ "$got_frames" = "$frames" ] || { echo "expected $frames frames, got '$got_frames'"; exit 1; }
# the luma range of every frame: an all-one-colour frame has YMIN = YMAX
ranges=$(ffmpeg -v error -i "$file" -vf "signalstats,metadata=print:file=-" -f null - |
  awk -F= '/YMIN=/{min=$2} /YMAX=/{print $2 - min}')
flat=$(echo "$ranges" | awk '$1 < 40' | wc -l)
counted=$(echo "$ranges" | grep -c .)
[ "$counted" = "$frames" ] || { echo "read the luma of $counted frames, expected $frames"; exit 1; }
[ "$flat" -eq 0 ] || { echo "$flat of $frames frames are (nearly) one colour"; exit 1; }
echo "ok: $file: $got_frames frames of $got_size, luma range $(echo "$ranges" | sort -n | head -1) or more"
