#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) in the sanitizer build folder, build-asan/ (ASan +
# UBSan + LeakSanitizer, the same configuration as scripts/sanitize.sh), and runs each for a
# given number of executions from its seed corpus: workflows/ and tests/data/ (the inputs the
# tests use), fuzz/seeds/<harness>/ and fuzz/regressions/<harness>/ (every input that once broke
# a reader). New coverage accumulates in build-asan/fuzz-corpus/<harness>/ between runs.
# docs/reliability.md, "Fuzzing".
#   bash scripts/fuzz.sh                    # every harness, 10000 executions each (CI)
#   bash scripts/fuzz.sh 1000000 fuzz_fold  # one harness, 1e6 executions
# Fails on a crash, a leak, a timeout (20 s for one input), more than 2 GiB of memory or any
# sanitizer report; the input is saved in build-asan/fuzz-out/<harness>/. Prints one line per
# harness with the executions done and their rate.
# Environment: ORISTUDIO_FUZZ_SECONDS=T also stops each harness after T seconds (libFuzzer's
# -max_total_time; the line then says how many executions were done); ORISTUDIO_FUZZ_NO_BUILD=1
# uses the harnesses as built (for a run beside a build of other targets in the same folder);
# ORISTUDIO_FUZZ_JOBS=N runs N worker processes on one shared corpus (libFuzzer's -fork=N; the N
# executions are counted over all of them), each stopping the run on a crash, leak, timeout or
# out-of-memory as a single process does (fork mode ignores the last two unless told not to);
# its workers skip LeakSanitizer's exit-time check (below).
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS="${1:-10000}"
shift || true
ALL=(fuzz_workflow fuzz_fold fuzz_svg fuzz_obj fuzz_plugin_manifest)
HARNESSES=("$@")
[ ${#HARNESSES[@]} -eq 0 ] && HARNESSES=("${ALL[@]}")
B="${ORISTUDIO_ASAN_BUILD:-build-asan}"
case "$B" in /*) ;; *) B="$PWD/$B" ;; esac
if [ -z "${ORISTUDIO_FUZZ_NO_BUILD:-}" ]; then
  [ -f "$B/CMakeCache.txt" ] && grep -q "ORISTUDIO_FUZZ:BOOL=ON" "$B/CMakeCache.txt" || bash scripts/sanitizers/configure.sh "$B"
  cmake --build "$B" -j2 --target "${HARNESSES[@]}"
fi
limit=()
[ -n "${ORISTUDIO_FUZZ_SECONDS:-}" ] && limit=(-max_total_time="$ORISTUDIO_FUZZ_SECONDS")
[ -n "${ORISTUDIO_FUZZ_JOBS:-}" ] &&
  limit+=(-fork="$ORISTUDIO_FUZZ_JOBS" -ignore_crashes=0 -ignore_timeouts=0 -ignore_ooms=0)

# Seeds per harness (folders; libFuzzer reads them recursively and writes only to the first).
seeds() {
  case "$1" in
    fuzz_workflow) echo workflows tests/data/workflows ;;
    fuzz_fold) echo tests/data/fold ;;
    fuzz_svg) echo tests/data/svg ;;
    fuzz_obj) echo tests/data/obj ;;
    fuzz_plugin_manifest)
      # Real plugin libraries, the small test ones: a good one, a bad version, a non-plugin.
      local d="$B/fuzz-seeds/fuzz_plugin_manifest"
      mkdir -p "$d"
      cp "$B"/test-plugins/good/ori-test-good.so "$B"/test-plugins/badver/ori-test-badver.so \
        "$B"/test-plugins/noentry/ori-test-noentry.so "$d"/ 2>/dev/null || true
      echo "$d" ;;
  esac
  for extra in "fuzz/seeds/$1" "fuzz/regressions/$1"; do [ -d "$extra" ] && echo "$extra"; done
  return 0
}

# libFuzzer reports problems itself, on stderr, and keeps the input: no SANITIZER_LOG_DIR.
unset SANITIZER_LOG_DIR
source scripts/sanitizers/env.sh
# Fork mode: a worker's exit-time leak check is off. Three times (2026-12-16 and 2026-12-17, after
# 0.9e6, 0.44e6 and 0.75e6 executions) LeakSanitizer's own tracer took a segmentation fault in that
# check as a worker exited ("Tracer caught signal 11"; the saved unit is empty and replays
# clean), which ends the run as a crash. Leaks an input causes are still found: libFuzzer checks
# for them after any input whose mallocs and frees do not balance (-detect_leaks, on by default).
[ -n "${ORISTUDIO_FUZZ_JOBS:-}" ] && export LSAN_OPTIONS="$LSAN_OPTIONS:leak_check_at_exit=0"
status=0
for h in "${HARNESSES[@]}"; do
  corpus="$B/fuzz-corpus/$h"
  out="$B/fuzz-out/$h"
  mkdir -p "$corpus" "$out"
  dict=()
  [ -f "fuzz/$h.dict" ] && dict=(-dict="fuzz/$h.dict")
  log="$out/log.txt"
  start=$(date +%s)
  # shellcheck disable=SC2046
  if "$B/fuzz/$h" -runs="$RUNS" "${limit[@]}" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
       -artifact_prefix="$out/" "$corpus" $(seeds "$h") >"$log" 2>&1; then
    result="clean"
  else
    result="FAILED (see $log)"
    status=1
  fi
  secs=$(( $(date +%s) - start ))
  if [ -z "${ORISTUDIO_FUZZ_JOBS:-}" ]; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
    rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  else  # fork mode: the stat:: lines are one worker's; the parent's "#N:" lines count them all
    runs=$(grep -a -o 'INFO: fuzzed for [0-9]* iterations' "$log" | tail -1 | grep -o '[0-9][0-9]*' || true)
    [ -z "$runs" ] && runs=$(grep -a -o '^#[0-9]*: cov' "$log" | tail -1 | grep -o '[0-9][0-9]*' || true)
    [ -n "$runs" ] && rate=$(( runs / (secs > 0 ? secs : 1) ))
  fi
  echo "fuzz: $h: ${runs:-?} executions in $secs s (${rate:-?} exec/s): $result"
  [ "$result" = clean ] || tail -40 "$log"
done
exit "$status"
