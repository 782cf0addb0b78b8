#!/usr/bin/env bash
# The render speed benchmark (issue 18), never a test: timings are not pass/fail.
#
#   scripts/render_speed.sh [BUILD_DIR] [REPEATS]
#
# Flies the demo approach once (its log only), then REPEATS times (default 1): the bare
# OSMesa anchor (build/bin/bench_anchor, OSMesa and OpenGL only, 3 s steady loop), the
# whole demo approach end to end (`vtolsim render` of that log to an mp4 with the default
# options: chase, 1280x720, 30 fps, --threads 2), and the anchor again. Each repeat prints
# the end-to-end frames/s, the mean of the two anchor readings and their ratio; the ratio
# is what compares between runs and machines, since the VM's speed drifts and its cores
# are shared (docs/RENDER.md, "Performance"). Writes only into a temporary directory,
# removed on exit.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
repeats=${2:-1}
vtolsim="$build/bin/vtolsim"
anchor="$build/bin/bench_anchor"
for program in "$vtolsim" "$anchor"; do
  if [[ ! -x "$program" ]]; then
    echo "render_speed.sh: error: $program is missing (build first: scripts/build.sh)" >&2
    exit 2
  fi
done
if ! [[ "$repeats" =~ ^[1-9][0-9]*$ ]]; then
  echo "render_speed.sh: error: REPEATS must be a positive integer, got '$repeats'" >&2
  exit 2
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/render_speed.XXXXXX")
trap 'rm -rf "$work"' EXIT

# The anchor's frames/s (Google Benchmark's "fps" counter, JSON output).
anchor_fps() {
  "$anchor" --benchmark_format=json 2>/dev/null |
    python3 -c 'import json, sys; print("%.2f" % json.load(sys.stdin)["benchmarks"][0]["fps"])'
}

"$vtolsim" run "$root/scenes/demo.toml" --out "$work/demo" >/dev/null
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-6s %12s %12s %12s %8s\n' repeat anchor_before end_to_end anchor_after ratio
for ((i = 1; i <= repeats; ++i)); do
  before=$(anchor_fps)
  # Its last line: "vtolsim render: N frames in S s (F fps; GL)" (-q would drop it too).
  line=$("$vtolsim" render "$work/demo" --video "$work/approach.mp4" 2>&1 | tail -1)
  frames=$(sed -n 's/.*: \([0-9]*\) frames in \([0-9.]*\) s.*/\1/p' <<<"$line")
  seconds=$(sed -n 's/.*: \([0-9]*\) frames in \([0-9.]*\) s.*/\2/p' <<<"$line")
  if [[ -z "$frames" || -z "$seconds" ]]; then
    echo "render_speed.sh: error: unexpected output of vtolsim render: $line" >&2
    exit 1
  fi
  after=$(anchor_fps)
  python3 - "$i" "$before" "$frames" "$seconds" "$after" <<'EOF'
import sys
i, before, frames, seconds, after = sys.argv[1], *map(float, sys.argv[2:])
fps = frames / seconds
anchor = 0.5 * (before + after)
print(f"{i:<6} {before:12.2f} {fps:12.2f} {after:12.2f} {fps / anchor:8.3f}"
      f"   ({frames:.0f} frames in {seconds:.1f} s; ratio = end to end / mean anchor)")
EOF
done
