#!/bin/sh
# figures_sim.sh: the integrator's 2D figures: examples/clump2d's particle snapshots and its measured against predicted growth; examples/seed2d's bodies and kicked particle (the seed's Figs. 1.1-1.2).
# Usage: sh mk/figures_sim.sh BUILD_DIR OUT_DIR [clump2d|seed2d]   (from mk/figures.sh with both, and alone by
# `make figure-clump2d` and `make figure-seed2d`; it needs the examples built, and gnuplot: mk/need_gnuplot.sh)
set -eu
B=$1
OUT=$2
D=$B/figures/sim
WHICH=${3:-all}
mkdir -p "$D" "$OUT"
sh mk/need_gnuplot.sh
if [ "$WHICH" != seed2d ]; then
"$B/examples/clump2d" "$D" > "$D/clump2d.txt"
cat "$D/clump2d.txt"
gnuplot -e "out='$OUT/clump2d_particles.png'; dir='$D'" docs/gp/clump.gp
echo "figures: $OUT/clump2d_particles.png"
gnuplot -e "out='$OUT/clump2d_growth.png'; dir='$D'" docs/gp/clump_growth.gp
echo "figures: $OUT/clump2d_growth.png"
fi
if [ "$WHICH" != clump2d ]; then
"$B/examples/seed2d" "$D" > "$D/seed2d.txt"
cat "$D/seed2d.txt"
gnuplot -e "out='$OUT/seed2d_particles.png'; dir='$D'" docs/gp/seed2d.gp
echo "figures: $OUT/seed2d_particles.png"
gnuplot -e "out='$OUT/seed2d_velocity.png'; dir='$D'" docs/gp/seed2d_velocity.gp
echo "figures: $OUT/seed2d_velocity.png"
fi
