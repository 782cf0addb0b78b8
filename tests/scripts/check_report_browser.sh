#!/usr/bin/env bash
# `vtolsim report` pages as a real browser shows them (docs/REPORT.md): a run's (its scene
# named with markup and script) and a small study's, each opened from file:// by headless
# Chromium. Each page must load with no console message (an error, a blocked resource, a
# policy violation), every figure must be an <img> that decoded and that the screenshot
# shows drawn (tests/scripts/report_page_check.py decodes it), and no script from the
# scene's name may be in the page or run, even with the page's Content-Security-Policy
# taken away (the probe copy), so the escaping alone keeps it out.
#
# Usage: check_report_browser.sh VTOLSIM [SCREENSHOT_DIR]
#   VTOLSIM         the vtolsim binary
#   SCREENSHOT_DIR  where to keep the screenshots (run.png, study.png); default: not kept
# Environment: CHROMIUM, the browser (default: chromium, chromium-browser or google-chrome on
# PATH; Debian package chromium). Without one it fails when CI=true and is skipped (exit 77)
# otherwise. The work directory (mktemp) is removed on success and kept on failure.
set -euo pipefail
me=$(basename "${BASH_SOURCE[0]}")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
{ [ $# -ge 1 ] && [ $# -le 2 ]; } || { echo "usage: $me VTOLSIM [SCREENSHOT_DIR]" >&2; exit 2; }
vtolsim=$(realpath -- "$1")
keep=${2:-}
[ -x "$vtolsim" ] || { echo "$me: '$1' is not an executable" >&2; exit 2; }

browser=${CHROMIUM:-}
if [ -z "$browser" ]; then
  for b in chromium chromium-browser google-chrome; do
    if command -v "$b" >/dev/null; then browser=$b; break; fi
  done
fi
if [ -z "$browser" ]; then
  if [ "${CI:-}" = true ]; then
    echo "$me: FAIL: CI=true but no chromium (apt-get install chromium, scripts/deps.txt)"
    exit 1
  fi
  echo "$me: skipped: no chromium on PATH (Debian package chromium; or set CHROMIUM)"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/report-browser.XXXXXX")
ok=0
trap '[ "$ok" = 1 ] && rm -rf "$work" || echo "$me: work directory kept: $work"' EXIT

# One headless browser per page, its profile in the work directory, its log on stderr
# (console messages are "INFO:CONSOLE" lines). As root Chromium needs --no-sandbox.
flags=(--headless --disable-gpu --hide-scrollbars --no-first-run --user-data-dir="$work/profile"
       --enable-logging=stderr --v=0 --window-size=1280,2000)
[ "$(id -u)" = 0 ] && flags+=(--no-sandbox)
browse() {  # LOG ARGS...: the browser with ARGS, its stderr into LOG
  local log=$1
  shift
  timeout 120 "$browser" "${flags[@]}" "$@" 2>"$log"
}

# The probe appended to a copy of a page: on load it writes into the title every image's
# box (in page coordinates) and whether it decoded, the number of <script> elements, and
# what an injected script set.
probe='<script>
window.addEventListener("load", () => {
  const images = [...document.images].map(i => {
    const r = i.getBoundingClientRect();
    return {alt: i.alt, decoded: i.complete && i.naturalWidth > 0,
            box: [r.x + window.scrollX, r.y + window.scrollY, r.width, r.height]};
  });
  document.title = JSON.stringify({images, scripts: document.scripts.length,
                                   injected: window.pwned ? String(window.pwned) : ""});
});
</script>'

failed=0
check_page() {  # NAME DIR: DIR/report.html as the browser shows it
  local name=$1 dir=$2 page=$2/report.html figures
  figures=$(find "$dir" -maxdepth 1 -name '*.svg' | wc -l)
  browse "$work/$name-console.txt" --screenshot="$work/$name.png" "file://$page" >/dev/null
  if grep -q 'INFO:CONSOLE' "$work/$name-console.txt"; then
    echo "FAIL: $name: console messages:"
    grep 'INFO:CONSOLE' "$work/$name-console.txt"
    failed=1
  fi
  # The probe copy, beside the page (a linked video's relative name resolves the same),
  # without the page's policy, which would block the probe and any injected script alike.
  # (The page's last lines are its own "</body>" and "</html>": text from a file is escaped.)
  { grep -v -e 'http-equiv="Content-Security-Policy"' -e '^</body>$' -e '^</html>$' "$page"
    printf '%s\n</body>\n</html>\n' "$probe"; } >"$dir/probe.html"
  browse "$work/$name-probe.txt" --virtual-time-budget=10000 --dump-dom "file://$dir/probe.html" \
    >"$work/$name-dom.html"
  if ! python3 "$here/report_page_check.py" "$work/$name-dom.html" "$work/$name.png" "$figures"; then
    echo "FAIL: $name: the page as the browser showed it (above)"
    failed=1
  fi
  rm -f "$dir/probe.html"
  [ -z "$keep" ] || cp "$work/$name.png" "$keep/$name.png"
}

# The check sees a console error when there is one: a page that throws.
printf '<!DOCTYPE html><title>t</title><script>throw new Error("self-test")</script>\n' \
  >"$work/throws.html"
browse "$work/throws.txt" --dump-dom "file://$work/throws.html" >/dev/null
if ! grep -q 'INFO:CONSOLE.*self-test' "$work/throws.txt"; then
  echo "FAIL: $browser does not log a page's console on stderr: the check could not see one"
  exit 1
fi

# A run whose scene's name is markup: a script, an image's error handler, a broken title.
sed 's|^name = .*|name = "</title><script>window.pwned=\\"script\\"</script><img src=x onerror=\\"window.pwned=\x27img\x27\\">run 11"|' \
  "$root/scenes/run11-high50.toml" >"$work/hostile.toml"
"$vtolsim" run "$work/hostile.toml" --out "$work/run" >/dev/null
"$vtolsim" report "$work/run"
check_page run "$work/run"

# A small study: its statistics and dispersion figures.
cat >"$work/small.toml" <<SPEC
base = "$root/scenes/run10-nominal.toml"
runs = 12
seed = 5
[vary]
"initial.altitude_offset_m" = { dist = "normal", mean = 0.0, sd = 10.0 }
SPEC
"$vtolsim" sweep "$work/small.toml" --set sim.dt_s=0.02 --out "$work/study" >/dev/null
"$vtolsim" report "$work/study"
check_page study "$work/study"

if [ "$failed" = 0 ]; then
  echo "$me: both pages load without console messages and show every figure"
  ok=1
fi
exit "$failed"
