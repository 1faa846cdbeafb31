#!/usr/bin/env bash
# The layering rules of docs/architecture.md, checked on the #include lines of a source tree:
#   core/        no VTK, yaml-cpp, CLI11, fmt, nlohmann-json; nothing of render/ or studio/
#   core/src/F/  only the core folders below F (core/CMakeLists.txt's ORISTUDIO_CORE_FOLDERS,
#                lowest first: base linalg plugin model path design)
#   render/      no yaml-cpp, CLI11; nothing of studio/
#   studio/F/    only the studio folders below F (studio/CMakeLists.txt's _studio_folders,
#                lowest first); studio/main.cpp, the CLI, may include them all
#   plugins/, patterns/, examples/   only the public API (core/include/oristudio), never the
#                core's implementation headers (core/src) or the render/studio layers
#   bench/, fuzz/  may include every layer, never a test's file; nothing includes them
# Usage: layers.sh ROOT   (exit 0: clean; 1: each violation printed as file:line: include: rule)
set -uo pipefail
root="${1:?usage: layers.sh ROOT}"
# The folder orders are read from this script's own tree, so ROOT may be a planted bad tree.
here="$(cd "$(dirname "$0")/../.." && pwd)"
folders_of() {  # CMAKE_FILE VARIABLE: the folder list the file sets
  sed -nE "s/^set\\($2 ([a-z ]+)\\)$/\\1/p" "$1"
}
core_folders=($(folders_of "$here/core/CMakeLists.txt" ORISTUDIO_CORE_FOLDERS))
studio_folders=($(folders_of "$here/studio/CMakeLists.txt" _studio_folders))
[ ${#core_folders[@]} -gt 0 ] && [ ${#studio_folders[@]} -gt 0 ] ||
  { echo "layers.sh: cannot read the folder lists from $here/core and $here/studio CMakeLists.txt"; exit 2; }
core_any=$(IFS='|'; echo "${core_folders[*]}")
studio_any=$(IFS='|'; echo "${studio_folders[*]}")
cd "$root" || exit 2
status=0
include_re='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]'
# check FOLDER REGEX RULE: every #include in FOLDER matching REGEX is a violation of RULE.
check() {
  local folder="$1" regex="$2" rule="$3"
  [ -d "$folder" ] || return 0
  local hits
  hits=$(grep -rnE --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.in' \
           "$include_re($regex)" "$folder" || true)
  if [ -n "$hits" ]; then
    while IFS= read -r h; do echo "$h: $rule"; done <<<"$hits"
    status=1
  fi
}
# check_order BASE FOLDER...: a file in BASE/<F> may include "<G>/..." only for a G listed before F.
check_order() {
  local base="$1"
  shift
  local order=("$@") i j
  for ((i = 0; i < ${#order[@]}; i++)); do
    local above=()
    for ((j = i + 1; j < ${#order[@]}; j++)); do above+=("${order[j]}"); done
    [ ${#above[@]} -gt 0 ] || continue
    local below="${order[*]:0:i}"
    check "$base/${order[i]}" "($(IFS='|'; echo "${above[*]}"))/" \
      "$base/${order[i]}/ may include only the folders below it (${below:-none})"
  done
}
check core "vtk|yaml-cpp/|CLI/|fmt/|nlohmann/|oristudio/render/|render/|($studio_any)/|studio/" \
  "core/ is mechanics and solvers: it knows nothing of VTK, YAML, the CLI, JSON or the studio"
check_order core/src "${core_folders[@]}"
check render "yaml-cpp/|CLI/|($studio_any)/|studio/|\\.\\./studio" "render/ knows VTK, not the workflow or the CLI"
check_order studio "${studio_folders[@]}"
for f in plugins patterns examples; do
  check "$f" "\\.\\./|core/src|($core_any)/|oristudio/render/|($studio_any)/|vtk|yaml-cpp/|CLI/" \
    "a plugin sees only the public API headers (core/include/oristudio)"
done
for f in bench fuzz; do
  check "$f" "(\\.\\./)+tests/|support/" "bench/ and fuzz/ use the layers, never a test's files"
done
for f in core render studio plugins patterns examples; do
  check "$f" "(\\.\\./)*(bench|fuzz)/" "nothing includes bench/ or fuzz/"
done
exit "$status"
