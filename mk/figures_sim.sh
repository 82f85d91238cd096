#!/bin/sh
# figures_sim.sh: the integrator's 2D figures: examples/clump2d's particle snapshots and its measured against predicted growth.
# Usage: sh mk/figures_sim.sh BUILD_DIR OUT_DIR   (from mk/figures.sh, and alone by
# `make figure-clump2d`; it needs $BUILD_DIR/examples/clump2d built, and gnuplot: mk/need_gnuplot.sh)
set -eu
B=$1
OUT=$2
D=$B/figures/sim
mkdir -p "$D" "$OUT"
sh mk/need_gnuplot.sh
"$B/examples/clump2d" "$D" > "$D/clump2d.txt"
cat "$D/clump2d.txt"
gnuplot -e "out='$OUT/clump2d_particles.png'; dir='$D'" docs/gp/clump.gp
echo "figures: $OUT/clump2d_particles.png"
gnuplot -e "out='$OUT/clump2d_growth.png'; dir='$D'" docs/gp/clump_growth.gp
echo "figures: $OUT/clump2d_growth.png"
