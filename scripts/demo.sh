#!/usr/bin/env bash
# The README's main job: install what is missing, build, and run the demo approach —
# Table 4 side by side with the report (both readings of eqs. 24-25), the demo run's log
# and summary, its plots and its video when those parts are built. Outputs go to out/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
vtolsim="$root/build/src/cli/vtolsim"
out="$root/out"
mkdir -p "$out"
"$vtolsim" table4 --json "$out/table4.json"
echo
"$vtolsim" table4 --trim-velocity air --json "$out/table4-air.json"
echo
"$vtolsim" run "$root/scenes/demo.toml" --out "$out/demo"
echo
echo "outputs in $out"
