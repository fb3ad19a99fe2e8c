#!/usr/bin/env bash
# The live viewer's draw rate at about 20k, 100k and 500k particles: the
# lattice scene (scenes/lattice_at_rest.json) at finer spacings, drawn with
# the simulation paused and the camera turning, under a virtual display.
#   bash scripts/viewer-fps.sh [SECONDS] [wisp view flags...]
# SECONDS per size (default 10); WISP names the wisp program (default build/wisp).
set -euo pipefail
cd "$(dirname "$0")/.."
wisp=${WISP:-build/wisp}
seconds=${1:-10}
shift || true
command -v xvfb-run >/dev/null || { echo "wisp: xvfb-run is missing (install xvfb and xauth)" >&2; exit 1; }
[ -x "$wisp" ] || { echo "wisp: $wisp is not built (bash scripts/build.sh, or set WISP)" >&2; exit 1; }
grep -q '"particle_spacing": 0.02' scenes/lattice_at_rest.json ||
  { echo "wisp: scenes/lattice_at_rest.json no longer has the spacing this script replaces" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The burst fills the 0.4 m box on a lattice: 27^3, 47^3 and 80^3 particles.
for spacing in 0.0148 0.0085 0.005; do
  sed "s/\"particle_spacing\": 0.02/\"particle_spacing\": $spacing/" scenes/lattice_at_rest.json >"$tmp/lattice.json"
  xvfb-run -a -s "-screen 0 1280x800x24" "$wisp" view "$tmp/lattice.json" --paused --benchmark "$seconds" "$@"
done
