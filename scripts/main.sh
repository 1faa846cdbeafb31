#!/usr/bin/env bash
# Sets up the machine (Debian packages), builds OriStudio and runs the main job: the paper's
# staged Miura-ori unit optimization (workflows/miura-unit-staged.yaml) into out/miura-unit-staged,
# writing summary.json, CSV, VTU/PVD series, PNG frames and plots.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
./build/studio/oristudio run workflows/miura-unit-staged.yaml -o out/miura-unit-staged
