#!/usr/bin/env bash
# Configures the sanitizer build folder ($1, default build-asan) used by scripts/sanitize.sh and
# scripts/fuzz.sh: clang, RelWithDebInfo at -O2 -g1 (line tables for the reports), ASan + UBSan
# on every target, and the libFuzzer harnesses. Installs what it needs first (setup-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/setup-deps.sh
B="${1:-build-asan}"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DORISTUDIO_SANITIZE=address,undefined -DORISTUDIO_FUZZ=ON "${launcher[@]}" >/dev/null
