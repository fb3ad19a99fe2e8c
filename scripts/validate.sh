#!/usr/bin/env bash
# Runs the validation experiments (scenes/validation/) and draws the plots of
# docs/validation.md: builds wisp-validation, writes its CSV files and
# summary.json to docs/data/validation/, and the plots to
# docs/images/validation_*.png (gnuplot: scripts/install-deps.sh --bench).
# About 3 minutes on 2 cores. Pass --quick for shorter runs (not for the docs).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${WISP_BUILD_DIR:-build}"
out=docs/data/validation
command -v gnuplot >/dev/null || { echo "wisp: gnuplot is needed for the plots: scripts/install-deps.sh --bench" >&2; exit 1; }
bash scripts/build.sh >/dev/null
mkdir -p "$out" docs/images
"$build/wisp-validation" --out "$out" "$@"
# The table of checks at the top of docs/validation.md, between its markers.
awk -v table="$out/checks.md" '
  /^<!-- checks: begin -->$/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /^<!-- checks: end -->$/ { skip = 0 }
  !skip' docs/validation.md >docs/validation.md.tmp && mv docs/validation.md.tmp docs/validation.md
build_names() { "$build/wisp" presets | sed -n 's/^  \([a-z_]*\): .*/\1/p' | head -10 | tr '\n' ' '; }

gnuplot <<GNUPLOT
set terminal pngcairo size 800,500 font "Sans,11" noenhanced
set datafile separator ","
set grid
set key top left

set output "docs/images/validation_settling.png"
set title "Settling speed of an aerosol cloud in still air (droplets of 1000 kg/m^3)"
set logscale xy
set xlabel "particle diameter (um)"
set ylabel "settling speed (m/s)"
plot "$out/settling.csv" using (\$1*1e6):3 with lines lw 2 title "Stokes-Cunningham with Schiller-Naumann drag", \
     "" using (\$1*1e6):2 with points pt 7 ps 1.3 title "wisp: cloud centroid"
unset logscale

set output "docs/images/validation_density.png"
set title "Density of each preset's parcel at emission: p M / (R T) (1 + loading)"
set xlabel "temperature (K)"
set ylabel "density (kg/m^3)"
set key top right
names = "$(build_names)"
plot for [i=0:9] "$out/density.csv" index i using 1:3 with lines lw 1 lc i+1 notitle, \
     for [i=0:9] "$out/density.csv" index i using 1:2 with points pt 7 ps 0.8 lc i+1 title word(names, i+1)

set output "docs/images/validation_mixing.png"
set title "Fog and wood smoke stirred in a closed box"
set xlabel "time (s)"
set ylabel "relative drift of the total mass"
set logscale y
set yrange [1e-12:1e-5]
set y2label "fog droplets in smoke particles / in fog at the start"
set y2range [0:1]
set y2tics
set key top left
plot "$out/mixing.csv" using 1:(\$2 > 0 ? \$2 : 1e-12) with lines title "CO2", \
     "" using 1:(\$3 > 0 ? \$3 : 1e-12) with lines title "air", \
     "" using 1:(\$4 > 0 ? \$4 : 1e-12) with lines title "H2O", \
     "" using 1:(\$5 > 0 ? \$5 : 1e-12) with lines title "fog droplets", \
     "" using 1:(\$6 > 0 ? \$6 : 1e-12) with lines title "smoke particles", \
     "" using 1:7 axes x1y2 with lines lw 2 dt 2 lc "black" title "mixed share (right axis)"
unset logscale y
unset y2tics
unset y2label
set autoscale y
set key top left

set output "docs/images/validation_buoyancy.png"
set title "A lone parcel of each preset at its source temperature"
set xlabel "theory g (1 - rho_a / rho_p) (m/s^2)"
set ylabel "wisp (m/s^2)"
plot x with lines lw 1 lc "grey" title "equal", \
     "$out/buoyancy.csv" using 4:3 with points pt 7 ps 1.3 title "presets"

set output "docs/images/validation_gravity_current.png"
set title "Dry-ice fog released from a lock: front position"
set xlabel "time (s)"
set ylabel "front (m)"
set key top left
plot "$out/gravity_current.csv" using 1:2 with linespoints pt 7 ps 0.6 title "wisp", \
     "$out/gravity_current_theory.csv" using 1:2 with lines lw 2 dt 2 title "Ritter: 2 sqrt(g' H) into vacuum"

set output "docs/images/validation_composite_slabs.png"
set title "Heat across two slabs of diffusivity 8e-3 and 8e-4 m^2/s after 1 s"
set xlabel "x (m)"
set ylabel "temperature (K)"
set key top right
plot "$out/composite_slabs.csv" using 1:2 with points pt 7 ps 0.8 title "wisp", \
     "" using 1:3 with lines lw 2 dt 2 title "Carslaw & Jaeger, two semi-infinite media"

set output "docs/images/validation_two_layer.png"
set title "Heavy fog under warm smoke at rest"
set xlabel "time (s)"
set ylabel "m"
set yrange [0:*]
plot "$out/two_layer.csv" using 1:2 with lines lw 2 title "furthest any particle crossed the interface", \
     "" using 1:3 with lines lw 2 title "largest displacement of any particle", \
     0.04 with lines dt 2 lc "grey" title "2 spacings"
set autoscale y

set output "docs/images/validation_plume.png"
set title "Plume from a hot source: top-hat radius against height"
set xlabel "height above the source (m)"
set ylabel "radius b (m)"
plot "$out/plume.csv" using 1:2 with linespoints pt 7 title "wisp", \
     "$out/plume_theory.csv" using 1:2 with lines lw 2 dt 2 title "MTT, alpha = 0.1: db/dz = 0.12"

set output "docs/images/validation_thermal.png"
set title "Thermal (mushroom_burst): radius against height"
set xlabel "height of the centroid (m)"
set ylabel "radius (m)"
plot "$out/thermal.csv" using 2:3 with linespoints pt 7 ps 0.6 title "wisp", \
     "$out/thermal_theory.csv" using 1:2 with lines lw 2 dt 2 title "r = 0.25 (z - z0)"

set output "docs/images/validation_gravity_current_air.png"
set title "Air mode: a lock of air 20 K colder, front position"
set xlabel "time (s)"
set ylabel "front (m)"
set key top left
plot "$out/gravity_current_air.csv" using 1:2 with linespoints pt 7 ps 0.6 title "wisp", \
     "$out/gravity_current_air_theory.csv" using 1:2 with lines lw 2 dt 2 title "Fr_H = 0.42", \
     "" using 1:3 with lines lw 2 dt 2 title "Fr_H = 0.52"

set output "docs/images/validation_thermal_air.png"
set title "Air mode: a thermal's rise (log-log)"
set xlabel "time (s)"
set ylabel "rise of the centroid z - z0 (m)"
set logscale xy
plot "$out/thermal_air.csv" every ::1 using 1:(\$2 - $(sed -n 2p "$out/thermal_air.csv" | cut -d, -f2)) with linespoints pt 7 ps 0.6 title "wisp", \
     "$out/thermal_air_theory.csv" using 1:2 with lines lw 2 dt 2 title "t^(1/2) (Turner 1973)"
unset logscale
GNUPLOT
echo "wisp: wrote $out/ and docs/images/validation_*.png" >&2
