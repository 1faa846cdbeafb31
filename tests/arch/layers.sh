#!/usr/bin/env bash
# The layering rules of docs/architecture.md, checked on the #include lines of a source tree:
#   core/      no VTK, yaml-cpp, CLI11, fmt, nlohmann-json; nothing of render/ or studio/
#   render/    no yaml-cpp, CLI11; nothing of studio/
#   plugins/, patterns/, examples/   only the public API (core/include/oristudio), never the
#              core's private headers (core/include_private, core/src) or the render/studio layers
# Usage: layers.sh ROOT   (exit 0: clean; 1: each violation printed as file:line: include: rule)
set -uo pipefail
root="${1:?usage: layers.sh ROOT}"
# The headers of core/include_private/oristudio (the core's API for render, studio and tests), by
# name: they are spelled <oristudio/...> like the public ones. Listed from this script's tree.
here="$(cd "$(dirname "$0")/../.." && pwd)"
private_api=$(cd "$here/core/include_private/oristudio" && ls *.h | sed 's/\.h$//' | paste -sd'|')
cd "$root" || exit 2
status=0
# check FOLDER REGEX RULE: every #include in FOLDER matching REGEX is a violation of RULE.
check() {
  local folder="$1" regex="$2" rule="$3"
  [ -d "$folder" ] || return 0
  local hits
  hits=$(grep -rnE --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.in' \
           "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($regex)" "$folder" || true)
  if [ -n "$hits" ]; then
    while IFS= read -r h; do echo "$h: $rule"; done <<<"$hits"
    status=1
  fi
}
core_private='solve_context\.h|newton\.h|stability\.h|stable_tracking\.h|critical_point\.h|calibration\.h|model_check\.h'
check core 'vtk|yaml-cpp/|CLI/|fmt/|nlohmann/|oristudio/render/|render/|studio/' \
  "core/ is mechanics and solvers: it knows nothing of VTK, YAML, the CLI or JSON"
check render 'yaml-cpp/|CLI/|studio/|\.\./studio' "render/ knows VTK, not the workflow or the CLI"
for f in plugins patterns examples; do
  check "$f" "\\.\\./|core/src|include_private|($core_private)|oristudio/($private_api)\\.h|oristudio/render/|vtk|yaml-cpp/|CLI/" \
    "a plugin sees only the public API headers (core/include/oristudio)"
done
exit "$status"
