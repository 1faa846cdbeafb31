#!/usr/bin/env bash
# Each plugin kind's header includes only what its kind needs (docs/plugins.md, "What a plugin
# includes"). Compiled with the public include folder alone (nothing private is reachable):
#   every kind's header and plugin.h: no Eigen/Sparse (no solver, no sparse matrices);
#   law_plugin.h: no Eigen at all; pattern_plugin.h: no law or objective header;
#   objective_plugin.h: no pattern or law header.
# The figures of docs/plugins.md come from scripts/include-cost.sh, which compiles the same way.
# Usage: plugin_headers.sh CXX [-I dir ...]   (folders searched before core/include)
# Exit 0: clean; 1: each violation printed as header: what it pulls in.
set -uo pipefail
cxx="${1:?usage: plugin_headers.sh CXX [-I dir ...]}"
shift
root="$(cd "$(dirname "$0")/../.." && pwd)"
incs=("$@" "-I$root/core/include")
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
# The headers HEADER pulls in, one a line (g++ -H), in $tmp/<name>.
for h in plugin pattern_plugin law_plugin objective_plugin; do
  echo "#include \"oristudio/$h.h\"" >"$tmp/$h.cpp"
  # shellcheck disable=SC2086
  if ! "$cxx" -std=c++17 -H -fsyntax-only "${incs[@]}" $eigen "$tmp/$h.cpp" 2>"$tmp/$h.err"; then
    echo "oristudio/$h.h: does not compile with the public include folder alone:"
    cat "$tmp/$h.err"
    status=1
  fi
  grep -E '^\.+ ' "$tmp/$h.err" | awk '{print $2}' >"$tmp/$h" || true
done
# check NAME REGEX WHAT: a violation when a header NAME pulls in matches REGEX.
check() {
  if grep -qE "$2" "$tmp/$1"; then
    echo "oristudio/$1.h: pulls in $3"
    status=1
  fi
}
for h in plugin pattern_plugin law_plugin objective_plugin; do check "$h" "Eigen/src/Sparse" "Eigen/Sparse"; done
check law_plugin "Eigen/(Core|Dense)$" "Eigen"
check pattern_plugin "oristudio/(law|objective[a-z_]*)\\.h$" "a law or objective header"
check objective_plugin "oristudio/(law|pattern)\\.h$" "a pattern or law header"
exit "$status"
