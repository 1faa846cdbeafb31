#!/usr/bin/env bash
# Builds OriStudio with AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer at exit)
# in its own folder, build-asan/ (clang, RelWithDebInfo: -O2 -g1, -DORISTUDIO_SANITIZE=
# address,undefined; also the libFuzzer harnesses, -DORISTUDIO_FUZZ=ON, for scripts/fuzz.sh),
# and runs the whole ctest suite under them (or, with --subset, what CI runs: the tests labelled
# `sanitize`, see below). Passes only if every test passes and no process
# made a sanitizer report (reports are collected in build-asan/sanitizer-logs/). Reports from
# libraries outside OriStudio are suppressed in scripts/sanitizers/*.supp, one commented entry
# per cause. docs/reliability.md, "Sanitizers".
#   bash scripts/sanitize.sh               # build, whole suite
#   bash scripts/sanitize.sh -R loader     # build, the tests matching a ctest regex
#   bash scripts/sanitize.sh --subset      # CI (scripts/test.sh): build only the target
#       oristudio_sanitize_subset (core_tests, plugin_tests, loader_tests, the fuzz harnesses and
#       their replays, the CLI, every plugin) and run the tests labelled `sanitize`
# ORISTUDIO_ASAN_BUILD names another build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
B="${ORISTUDIO_ASAN_BUILD:-build-asan}"
case "$B" in /*) ;; *) B="$PWD/$B" ;; esac
targets=()
tests=()
if [ "${1:-}" = --subset ]; then
  shift
  targets=(--target oristudio_sanitize_subset)
  tests=(-L sanitize)
fi
bash scripts/sanitizers/configure.sh "$B"
cmake --build "$B" -j2 "${targets[@]}"
if [ ${#targets[@]} -eq 0 ]; then
  # The whole suite renders: keep GL drivers mapped so their leaks can be named
  # (scripts/sanitizers/keep_libraries.c says why).
  cc -shared -fPIC -O2 -o "$B/libkeep_libraries.so" scripts/sanitizers/keep_libraries.c
  export LD_PRELOAD="$B/libkeep_libraries.so${LD_PRELOAD:+:$LD_PRELOAD}"
fi
export SANITIZER_LOG_DIR="$B/sanitizer-logs"
rm -rf "$SANITIZER_LOG_DIR"
source scripts/sanitizers/env.sh
status=0
ctest --test-dir "$B" --output-on-failure -j2 "${tests[@]}" "$@" || status=$?
reports=("$SANITIZER_LOG_DIR"/report.*)
if [ -e "${reports[0]}" ]; then
  echo "sanitize: ${#reports[@]} sanitizer report(s):"
  for r in "${reports[@]}"; do echo "--- $r"; cat "$r"; done
  exit 1
fi
[ "$status" -eq 0 ] && echo "sanitize: no sanitizer report"
exit "$status"
