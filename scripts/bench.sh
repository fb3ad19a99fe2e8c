#!/usr/bin/env bash
# Runs the whole benchmark suite on this machine and writes
#   bench/results/<machine>.csv          every figure (native build)
#   bench/results/<machine>-x86-64.csv   the block again, portable build
#   docs/performance.md                  the tables, between its bench markers
#   docs/images/perf_*.png               the plots
# Usage: bash scripts/bench.sh [--repeats R]   (default 5; the run takes a while:
# about 10 minutes on 2 cores). Run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=5
if [ "${1:-}" = "--repeats" ]; then repeats="$2"; fi

bash scripts/install-deps.sh --bench
bash scripts/build.sh
WISP_BUILD_DIR=build-native bash scripts/build.sh -DWISP_NATIVE=ON -DWISP_BUILD_TESTS=OFF -DWISP_BUILD_BENCH=OFF

cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | tr -cs 'A-Za-z0-9' '-' | sed 's/^-//; s/-$//' | tr 'A-Z' 'a-z')
machine="${cpu:-cpu}-$(nproc)cores"
csv="bench/results/$machine.csv"
csv_portable="bench/results/$machine-x86-64.csv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

build-native/wisp bench --suite all --repeats "$repeats" --csv "$csv" --markdown "$tmp/native.md"
build/wisp bench --suite block --repeats "$repeats" --csv "$csv_portable" --markdown "$tmp/portable.md"

# The tables go between the markers in docs/performance.md; the text around them stays.
{
  echo "### Native build (-march=native)"
  echo
  cat "$tmp/native.md"
  echo
  echo "### Portable build (x86-64), block only"
  echo
  cat "$tmp/portable.md"
} >"$tmp/tables.md"
awk -v tables="$tmp/tables.md" '
  /<!-- bench:begin -->/ { print; while ((getline line < tables) > 0) print line; skip = 1; next }
  /<!-- bench:end -->/   { skip = 0 }
  !skip
' docs/performance.md >"$tmp/performance.md"
mv "$tmp/performance.md" docs/performance.md

# Plots. Columns: see the CSV header.
awk -F, '$1 == "scaling" && $5 == 1' "$csv" >"$tmp/scaling1.dat"
awk -F, '$1 == "scaling" && $5 != 1' "$csv" >"$tmp/scaling2.dat"
awk -F, '($1 == "block" && $3 == "exact" && $4 == "1.00") || ($1 == "scaling" && $2 == "block 1000k") {
  printf "\"%s, %s thr\" %s %s %s %s\n", $2, $5, $12, $13, $15, $11 + $16 + $17 + $18 }' "$csv" >"$tmp/stages.dat"
threads=$(awk -F, '$1 == "scaling" && $5 != 1 { print $5; exit }' "$csv")
gnuplot <<GNUPLOT
set terminal pngcairo size 900,540 font "Sans,11"
set output "docs/images/perf_scaling.png"
set title "Block at ratio 1.0 (about 30 neighbours): time per particle-step"
set logscale x
set xlabel "particles"
set ylabel "ns per particle-step"
set yrange [0:*]
set grid
set key top left
set datafile separator ","
plot "$tmp/scaling1.dat" using 7:22 with linespoints lw 2 pt 7 title "1 thread", \
     "$tmp/scaling2.dat" using 7:22 with linespoints lw 2 pt 7 title "${threads:-2} threads"
set output "docs/images/perf_stages.png"
set datafile separator whitespace
unset logscale x
set title "Where a step's time goes (block, exact, ratio 1.0)"
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border -1
set boxwidth 0.6
set ylabel "ms per step"
set xlabel ""
set xtics rotate by -20
set key outside right
plot "$tmp/stages.dat" using 2:xtic(1) title "grid + sort", "" using 3 title "density", \
     "" using 4 title "forces", "" using 5 title "emit, integrate, collide, retire"
GNUPLOT
echo "wisp: wrote $csv, $csv_portable, docs/performance.md and docs/images/perf_*.png" >&2
