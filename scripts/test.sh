#!/usr/bin/env bash
# Sets up the machine (Debian packages), then runs the stages named by ORISTUDIO_TEST_STAGES
# (default "1 2 3": what CI runs), each only if the one before passed (the first failure ends the
# script with its exit code and names the stage):
#   1. the normal build (Release, build/) and the whole test suite (ctest);
#   2. the sanitizer subset: the clang ASan + UBSan build of the tests labelled `sanitize` and
#      those tests (scripts/sanitize.sh --subset, build-asan/);
#   3. each libFuzzer harness for 10 000 executions (scripts/fuzz.sh, the same build-asan/).
# README.md ("Build and test") and docs/reliability.md ("What CI runs") give the times.
# ORISTUDIO_TEST_STAGES=1 runs the normal suite alone (a fresh 2-core machine: ~18 minutes of
# the ~37 for all three, docs/reliability.md, "What CI runs").
set -euo pipefail
cd "$(dirname "$0")/.."
STAGES="${ORISTUDIO_TEST_STAGES:-1 2 3}"
bash scripts/setup-deps.sh

stage() {  # number, name, command...
  local n=$1 name=$2
  shift 2
  case " $STAGES " in *" $n "*) ;; *) echo "test.sh: stage $n ($name) skipped"; return 0 ;; esac
  echo "test.sh: stage $n: $name"
  local start=$SECONDS status=0
  "$@" || status=$?
  echo "test.sh: stage $n ($name): $([ $status -eq 0 ] && echo passed || echo "FAILED, exit code $status") in $(( SECONDS - start )) s"
  [ $status -eq 0 ] || exit $status
}

# Chained with &&: inside `stage` (an `||` list) set -e does not apply.
normal() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2 &&
    ctest --test-dir build --output-on-failure -j2
}
stage 1 "normal build and test suite" normal
stage 2 "sanitizer subset (ASan + UBSan)" bash scripts/sanitize.sh --subset
stage 3 "fuzz harnesses, 10000 executions each" bash scripts/fuzz.sh 10000
