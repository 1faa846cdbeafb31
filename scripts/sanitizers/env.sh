# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: the sanitizer run-time options.
# Every report ends the process with exit code 86 (no test expects that code). With
# SANITIZER_LOG_DIR set, reports go to $SANITIZER_LOG_DIR/report.<pid> instead of stderr, so a
# report from a child process (the tests run the oristudio CLI) is found even when the test that
# ran it only looked at its exit code. The suppression files are next to this one.
_sdir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
_common="exitcode=86:handle_abort=1"
if [ -n "${SANITIZER_LOG_DIR:-}" ]; then
  mkdir -p "$SANITIZER_LOG_DIR"
  _common="$_common:log_path=$SANITIZER_LOG_DIR/report"
fi
export ASAN_OPTIONS="$_common:halt_on_error=1:detect_leaks=1:check_initialization_order=1"
export UBSAN_OPTIONS="$_common:halt_on_error=1:print_stacktrace=1:suppressions=$_sdir/ubsan.supp"
export LSAN_OPTIONS="$_common:suppressions=$_sdir/lsan.supp:print_suppressions=0"
command -v llvm-symbolizer >/dev/null && export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer)"
unset _sdir _common
