#!/usr/bin/env bash
# Installs the build into a temporary prefix, builds examples/ against the installed package
# (find_package(vtolsim), linking vtolsim::io for the vehicle file and the core beneath it)
# and runs it; then runs the installed
# vtolsim, which must find its tables in the prefix and nothing of the source tree.
# With PYTHON (the interpreter the build's Python package is for), the installed package
# imports from the moved prefix and from a virtual environment installed into, as
# docs/PYTHON.md says.
# Usage: check_installed_package.sh SOURCE_DIR BUILD_DIR [PYTHON]
set -euo pipefail
src=$1 build=$2 python=${3:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/vtolsim-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$src/examples" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/example" >/dev/null
out=$("$work/example/fly_high_start")
echo "example: $out"
[[ $out == reached-stop* ]] || { echo "the example did not reach start-flare" >&2; exit 1; }

# The example links the flight core, the base and io (the vehicle file), nothing of plot or
# the renderer.
nm -C "$work/example/fly_high_start" >"$work/symbols"  # (grep -q on a pipe would SIGPIPE nm)
grep -q 'vtol::sim::RunScene' "$work/symbols" || {
  echo "the example's symbols are not readable" >&2; exit 1; }
if grep -qE 'vtol::(plot|render|study)::' "$work/symbols"; then
  echo "the example linked more than vtolsim::io and the core" >&2
  exit 1
fi

# The installed tool runs from the prefix with the source tree out of sight: its data is
# $prefix/share/vtolsim. Moving the prefix moves the data with it.
mv "$prefix" "$work/moved"
cd "$work"
env -u VTOLSIM_DATA "$work/moved/bin/vtolsim" run "$work/moved/share/vtolsim/scenes/run11-high50.toml" \
  --no-plots --out "$work/run" >/dev/null
grep -q "\"data_dir\": \"$work/moved/share/vtolsim\"" "$work/run/summary.json" || {
  echo "the installed vtolsim did not read the installed tables:" >&2
  grep data_dir "$work/run/summary.json" >&2
  exit 1
}
strings "$work/moved/bin/vtolsim" >"$work/strings"
grep -F "$src" "$work/strings" >"$work/source-paths" || true
# A sanitizer build names its source files for its reports (AddressSanitizer's globals,
# UBSan's locations and its types, "(lambda at SRC/src/cli/cmd_gains.cpp:89:17)"): names of
# .cpp, .h and .inc files, not paths vtolsim reads. Whatever else names the source tree fails.
if [[ ${CXXFLAGS:-} == *-fsanitize=* ]]; then
  src_pattern=$(printf '%s' "$src" | sed 's/[][\.*^$#+?(){}|]/\\&/g')
  sed -E "s#${src_pattern}/[^ :)']*\.(cpp|h|inc)##g" "$work/source-paths" |
    { grep -F "$src" || true; } >"$work/data-paths"
  mv "$work/data-paths" "$work/source-paths"
fi
if [ -s "$work/source-paths" ]; then
  echo "the installed vtolsim has the source path $src compiled in:" >&2
  head -5 "$work/source-paths" >&2
  exit 1
fi
[ -z "$python" ] && {
  echo "installed package: example built and run, installed vtolsim reads $work/moved/share/vtolsim"
  exit 0
}

# The Python package: from the moved prefix's site-packages, and from a virtual environment
# (--system-site-packages, for Debian's numpy) that the build was installed into.
fly='import vtolsim; r = vtolsim.run(vtolsim.load_scene(vtolsim.data_dir() + "/scenes/run11-high50.toml")); print(r.status, vtolsim.data_dir(), r.summary["provenance"]["schedule_flown"]["label"])'
site=$(ls -d "$work"/moved/lib/python3*/site-packages)
py_out=$(env -u VTOLSIM_DATA PYTHONPATH="$site" "$python" -c "$fly")
echo "python from the prefix: $py_out"
[[ $py_out == "reached-stop $work/moved/share/vtolsim nominal (Table 3)" ]] || {
  echo "the installed Python package did not fly on the installed tables" >&2; exit 1; }
"$python" -m venv --system-site-packages "$work/venv"
cmake --install "$build" --prefix "$work/venv" >/dev/null
venv_out=$(env -u VTOLSIM_DATA "$work/venv/bin/python" -c "$fly")
echo "python from a virtual environment: $venv_out"
[[ $venv_out == "reached-stop $work/venv/share/vtolsim nominal (Table 3)" ]] || {
  echo "the Python package installed into a virtual environment did not fly" >&2; exit 1; }
echo "installed package: example built and run, installed vtolsim and Python package read the prefix's data"
