#!/usr/bin/env bash
# Sets up the machine (Debian packages), builds OriStudio and runs the main job:
# the paper's one-crease optimization (workflows/one-crease.yaml) into out/one-crease.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
./build/studio/oristudio run workflows/one-crease.yaml -o out/one-crease
