# Sourced by the out-of-tree example tests (pattern_plugin.sh, objective_plugin.sh): reads their
# arguments, checks that what they need was built, and configures and builds the example in WORK.
#   SCRIPT CLI EXAMPLE_SRC ORISTUDIO_DIR WORK CMAKE GENERATOR CXX CC [NEEDED_FILE...]
#   CLI            the oristudio executable
#   EXAMPLE_SRC    the example's folder (examples/pattern-plugin, examples/objective-plugin)
#   ORISTUDIO_DIR  folder holding OriStudioConfig.cmake (a build tree or <prefix>/lib/cmake/OriStudio)
#   WORK           scratch folder (wiped first)
#   NEEDED_FILE    files that must exist first (the core, the built-in plugins the workflows use)
# Afterwards: $cli $src $pkg $work, fail() and step(); the example is built in $work/build.
if [ $# -lt 8 ]; then
  echo "usage: $0 CLI EXAMPLE_SRC ORISTUDIO_DIR WORK CMAKE GENERATOR CXX CC [NEEDED_FILE...]" >&2
  exit 2
fi
cli=$1 src=$2 pkg=$3 work=$4 cmake=$5 gen=$6 cxx=$7 cc=$8
shift 8
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo; echo "=== $*"; }
for f in "$cli" "$@"; do
  [ -e "$f" ] || fail "$f does not exist: build OriStudio first (cmake --build <build folder>), then run ctest"
done
[ -f "$pkg/OriStudioConfig.cmake" ] || [ -f "$pkg/oristudio-config.cmake" ] || fail "no OriStudioConfig.cmake in $pkg"
unset ORISTUDIO_PLUGIN_PATH
rm -rf "$work"
mkdir -p "$work"
# The workflows' `plugin_paths: [build/plugins]` is relative to the workflow file: build next to copies.
for y in "$src"/*.yaml; do cp "$y" "$work/" || fail "cannot copy $y"; done
step "configure and build $src against $pkg"
"$cmake" -S "$src" -B "$work/build" -G "$gen" -DOriStudio_DIR="$pkg" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" || fail "configuring $src against $pkg failed"
"$cmake" --build "$work/build" -j2 || fail "building $src failed"
