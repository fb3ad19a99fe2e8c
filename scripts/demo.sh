#!/usr/bin/env bash
# Quick start 1: builds wisp, runs the default scene (a hot plume rising under
# a plate) and renders every 10th frame of it as a volume. Results land in
# out/plume-under-a-plate/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/wisp run scenes/default.json --out out/plume-under-a-plate "$@"
./build/wisp render out/plume-under-a-plate --every 10 --quiet
echo "Open out/plume-under-a-plate/render/frame_00060.png to see the smoke at 2 s"
echo "(previews/ has the particles); watch it live with: build/wisp view scenes/default.json"
