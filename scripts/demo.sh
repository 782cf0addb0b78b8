#!/usr/bin/env bash
# The README's main job: install what is missing, build, and run the demo approach —
# Table 4 side by side with the report (both readings of eqs. 24-25) with its plots, the
# report's figures, the demo run's log, summary and plots, and its approach video.
# Outputs go to out/. The video takes about 2 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
vtolsim="$root/build/bin/vtolsim"
out="$root/out"
mkdir -p "$out"
"$vtolsim" table4 --json "$out/table4.json" --plots "$out/table4"
echo
"$vtolsim" table4 --trim-velocity air --json "$out/table4-air.json"
echo
"$vtolsim" plot --nominal --tables --out "$out/figures"
echo
"$vtolsim" run "$root/scenes/demo.toml" --out "$out/demo" --video "$out/demo/approach.mp4"
echo
echo "outputs in $out"
