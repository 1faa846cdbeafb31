#!/usr/bin/env bash
# The layout rule of docs/architecture.md: every tracked C++ file is as clang-format (Debian's
# clang-format 14, the repository's .clang-format) writes it. Checks the whole tree, a superset
# of any change's files, in a few seconds; with FILEs, only those.
# Usage: format.sh ROOT [FILE...]   (CLANG_FORMAT names another clang-format)
#   exit 0: clean; 1: each file that differs named, with the command that fixes it;
#   2: no clang-format; 77: ROOT is not a git checkout (nothing to list; ctest: skipped).
set -uo pipefail
root="${1:?usage: format.sh ROOT [FILE...]}"
shift
tool="${CLANG_FORMAT:-clang-format}"
cd "$root" || exit 2
command -v "$tool" >/dev/null || { echo "format.sh: $tool not found (apt-get install clang-format)"; exit 2; }
if [ $# -gt 0 ]; then
  files=$(printf '%s\n' "$@")
else
  git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "format.sh: $root is not a git checkout"; exit 77; }
  files=$(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc' | grep -v -e '^tests/arch/bad/' -e '^tests/data/')
fi
status=0
while IFS= read -r f; do
  if ! "$tool" --style=file:"$PWD/.clang-format" --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "$f: not clang-formatted (clang-format -i $f)"
    status=1
  fi
done <<<"$files"
exit "$status"
