#!/usr/bin/env bash
# Configures and builds into build/ (Release, warnings on). Used by test.sh and demo.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# A new build directory is made for Ninja, which starts compiling a target before the libraries
# it links are done (5 % off a whole build here); one made before keeps the generator it has.
generator=()
[ -f "$root/build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S "$root" -B "$root/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)"
