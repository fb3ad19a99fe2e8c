#!/usr/bin/env bash
# Installs the Debian 12 packages that wisp's build, tests and benchmarks need,
# and only those that are missing. Quiet when everything is already there.
# With --bench, also what scripts/bench.sh needs to draw its plots; with
# --checks, what the sanitizer, fuzzing and static checks need
# (scripts/ci-checks.sh, scripts/fuzz.sh, scripts/lint.sh).
set -euo pipefail

packages=(
  g++ cmake make pkg-config      # toolchain
  ccache                         # compiler cache: rebuilds of unchanged sources (CI, presets, clones)
  nlohmann-json3-dev             # scene files (JSON with insertion order kept)
  libcli11-dev                   # command line
  libfmt-dev                     # formatting of messages and stats
  libpng-dev                     # PNG previews and rendered frames
  zlib1g-dev                     # checkpoints' checksum
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libblosc-dev libimath-dev  # VDB export
  libglfw3-dev libepoxy-dev libimgui-dev  # the live viewer: window, OpenGL loader, panel
  xvfb xauth libgl1-mesa-dri libglx-mesa0 xdotool  # the viewer's tests: a virtual display, software OpenGL, keys and mouse
  ffmpeg                         # videos of rendered frames (wisp render --video)
  libgtest-dev libgmock-dev      # tests
  libbenchmark-dev               # benchmarks
  bsdutils                       # script(1): the progress-bar test runs wisp on a terminal
  blender                        # the Blender add-on's tests (blender/wisp_import): import, render, install
  pybind11-dev python3-dev python3-numpy  # the wisp Python module (python/)
  python3-pytest python3-matplotlib python3-pandas  # its tests and examples; read_run's DataFrame
  libopenmpi-dev openmpi-bin     # one run spread over processes and machines (mpirun; src/mpi/)
)
for arg in "$@"; do
  case $arg in
    --bench) packages+=(gnuplot-nox) ;;  # the benchmark plots in docs/images/
    --checks) packages+=(
      clang libomp-dev             # sanitizer and fuzzing builds; OpenMP runtime ThreadSanitizer understands
      llvm                         # llvm-symbolizer: sanitizer reports with file and line
      clang-tidy cppcheck          # static checks
      python3                      # scripts/lint_keys.py: what the static checks may skip
    ) ;;
    *) echo "install-deps: unknown option $arg (--bench, --checks)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "wisp: missing packages: ${missing[*]}; run this script as root (or: sudo apt-get install ${missing[*]})" >&2
  exit 1
fi
echo "wisp: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >/dev/null
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
