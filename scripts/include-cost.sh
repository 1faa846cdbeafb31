#!/usr/bin/env bash
# What including one OriStudio header costs a plugin: the OriStudio headers it pulls in (count and
# lines), all headers (system and Eigen included), the preprocessed lines, and whether Eigen/Sparse
# is among them. The figures of docs/plugins.md ("What a plugin includes") come from this script.
# Usage: include-cost.sh HEADER [CXX] [-I dir ...]     e.g. include-cost.sh oristudio/plugin.h
# Only the public include folder (core/include) is on the path, after the folders given.
set -euo pipefail
header="${1:?usage: include-cost.sh HEADER [CXX] [-I dir ...]}"
shift
cxx="${1:-g++}"
[ $# -gt 0 ] && shift
root="$(cd "$(dirname "$0")/.." && pwd)"
incs=("$@" "-I$root/core/include")
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "#include \"$header\"" >"$tmp/inc.cpp"
# shellcheck disable=SC2086
"$cxx" -std=c++17 -H -fsyntax-only "${incs[@]}" $eigen "$tmp/inc.cpp" 2>"$tmp/h" || { cat "$tmp/h"; exit 1; }
grep -E '^\.+ ' "$tmp/h" | awk '{print $2}' | sort -u >"$tmp/all"
grep '/oristudio/' "$tmp/all" >"$tmp/ori" || true
ori_n=$(wc -l <"$tmp/ori")
ori_lines=$( [ "$ori_n" -gt 0 ] && xargs cat <"$tmp/ori" | wc -l || echo 0)
# shellcheck disable=SC2086
pp=$("$cxx" -std=c++17 -E "${incs[@]}" $eigen "$tmp/inc.cpp" | grep -vc '^[[:space:]]*$\|^#' || true)
sparse=no
grep -q 'Eigen/src/Sparse' "$tmp/all" && sparse=yes
echo "$header: $ori_n OriStudio headers ($ori_lines lines), $(wc -l <"$tmp/all") headers in all," \
  "$pp preprocessed lines, Eigen/Sparse: $sparse"
sed 's|.*/include[^/]*/||' "$tmp/ori" | tr '\n' ' '
echo
