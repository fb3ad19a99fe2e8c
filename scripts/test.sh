#!/usr/bin/env bash
# Quick start 2: builds wisp and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
# Warnings are errors here, so that none creeps in unseen.
bash scripts/build.sh -DWISP_WARNINGS_AS_ERRORS=ON
cd build
ctest --output-on-failure --timeout 900
