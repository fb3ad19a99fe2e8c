#!/usr/bin/env bash
# Quick start 2: builds wisp and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
# Warnings are errors here, so that none creeps in unseen.
bash scripts/build.sh -DWISP_WARNINGS_AS_ERRORS=ON
cd build
# As many tests at a time as there are cores. Each test's OpenMP threads then
# share the cores with another test's: threads that wait at a barrier sleep
# instead of spinning, or they take the time the other test needs.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
ctest --output-on-failure --timeout 900 -j"${WISP_TEST_JOBS:-$(nproc)}"
