#!/usr/bin/env bash
# Installs what is missing, then configures and builds wisp (Release) in build/.
# Arguments are passed to the CMake configure step (for example -DWISP_NATIVE=ON).
# The compiler's output goes to build/build.log and is shown only if the build fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
mkdir -p build
echo "wisp: building in build/ (compiler output in build/build.log)" >&2
if ! { cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" && cmake --build build -j"$(nproc)"; } >build/build.log 2>&1; then
  tail -n 60 build/build.log >&2
  echo "wisp: the build failed; the whole log is in build/build.log" >&2
  exit 1
fi
