#!/usr/bin/env bash
# The moderate-turbulence approach (scenes/turbulence-moderate.toml) flown and filmed: the
# last 100 m before the hover from the side camera, small, as an MP4 whose frame count
# ffprobe confirms; its log has the gust columns the panel shows.
#   check_turbulence_video.sh VTOLSIM
set -euo pipefail
vtolsim=$1
scenes=$(cd "$(dirname "$0")/../../scenes" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$vtolsim" run "$scenes/turbulence-moderate.toml" --no-plots --out "$work/run" >/dev/null
head -1 "$work/run/log.csv" | tr ',' '\n' | grep -qx gust_z_mps
"$vtolsim" render "$work/run" --camera side --width 320 --height 180 --fps 10 \
  --start-x -100 --end-x -40 --video "$work/approach.mp4" --quiet
frames=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=nb_read_frames -of csv=p=0 "$work/approach.mp4")
if ! [[ $frames =~ ^[0-9]+$ ]] || ((frames < 10)); then
  echo "expected a video of at least 10 frames, got '$frames'" >&2
  exit 1
fi
echo "turbulence video: $frames frames"
