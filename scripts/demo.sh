#!/usr/bin/env bash
# Quick start 1: builds wisp and runs the default scene (a hot plume rising
# under a plate). Results land in out/plume-under-a-plate/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/wisp run scenes/default.json --out out/plume-under-a-plate "$@"
echo "Open out/plume-under-a-plate/previews/frame_00150.png to see the last frame."
