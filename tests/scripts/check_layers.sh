#!/usr/bin/env bash
# Fails if a layer includes one above it (docs/ARCHITECTURE.md, "Layers"). Each folder of
# src/ and render/ may include its own headers and those of the folders listed after it
# here; anything else is an upward (or sideways) include.
# Usage: check_layers.sh [SOURCE_ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}

# layer: the layers below it, which it may include.
declare -A below=(
  [base]=""
  [tables]="base"
  [aero]="base tables"
  [fcs]="base tables aero"
  [guidance]="base tables"
  [plant]="base tables aero"
  [sim]="base tables aero fcs guidance plant"
  [io]="base tables aero fcs guidance plant sim"
  [analysis]="base tables aero fcs guidance plant sim"
  [plot]="base tables aero fcs guidance plant sim io analysis"
  [study]="base tables aero fcs guidance plant sim io"
  [report]="base"
  [cli]="base tables aero fcs guidance plant sim io analysis plot study report render"
  [python]="base tables aero fcs guidance plant sim io study"
  [render]="base"
)

status=0
check() {  # FOLDER LAYER
  local folder=$1 layer=$2 file included
  while IFS= read -r line; do
    file=${line%%:*}
    included=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"${line#*:}")
    [ "$included" = "$layer" ] && continue
    case " ${below[$layer]} " in *" $included "*) continue ;; esac
    echo "upward include: $file ($layer) includes $included/: ${line#*:}"
    status=1
  done < <(grep -rHE '^#include "[a-z_]+/' "$folder" --include='*.h' --include='*.cpp' || true)
}

for layer in base tables aero fcs guidance plant sim io analysis plot study report cli python; do
  check "$root/src/$layer" "$layer"
done
# The renderer's own sources (its asset generator and benchmark are programs of their own).
check "$root/render" render

# Each library includes only the third-party headers of what it links (src/CMakeLists.txt):
# the flight core ODE and fmt (compiled in), never a file format, a plot or a renderer.
foreign() {  # LAYER PATTERN: third-party includes the layer must not have
  local layer=$1 pattern=$2 folder=$root/src/$1
  [ "$layer" = render ] && folder=$root/render
  if grep -rHE "^#include <($pattern)" "$folder" --include='*.h' --include='*.cpp'; then
    echo "the $layer layer includes a library it does not link (above)"
    status=1
  fi
}
# (The base reads its manifests with nlohmann's header-only JSON.)
foreign base "toml|openssl|CLI|GL|assimp|Eigen|stb|ode|fmt"
for layer in tables aero fcs guidance plant sim; do
  foreign "$layer" "toml|nlohmann|openssl|CLI|GL|assimp|Eigen|stb"
done
for layer in tables aero fcs guidance; do foreign "$layer" "ode"; done
for layer in io plot study; do foreign "$layer" "ode|CLI|GL|assimp"; done
# (The report reads JSON and writes text: nothing of the simulation's libraries.)
foreign report "toml|ode|openssl|CLI|GL|assimp|Eigen|stb"
foreign analysis "ode|toml|openssl|CLI|GL|assimp|stb"
foreign render "ode|toml|openssl|CLI"
[ "$status" = 0 ] && echo "no layer includes one above it"
exit "$status"
