#!/bin/sh
# figures.sh: generate the figures' data with the project's programs and render docs/figures/*.png with gnuplot.
# Usage: sh mk/figures.sh BUILD_DIR OUT_DIR   (called by `make figures`)
# The data come from sphstab-map, examples/remedy_figdata,
# tools/figdata and tools/kick (all on the public API); docs/gp/*.gp turn them into PNGs.  gnuplot (Debian package
# gnuplot-nox) is installed with apt-get when missing and run as root.
set -eu
B=$1
OUT=$2
D=$B/figures
M=$B/sphstab-map
F=$B/tools/figdata
K=$B/tools/kick
GP=docs/gp
mkdir -p "$D" "$OUT"

sh mk/need_gnuplot.sh

plot() { # script output [gnuplot assignments]
  script=$1 png=$2
  shift 2
  gnuplot -e "out='$OUT/$png'; dir='$D'; $*" "$GP/$script"
  echo "figures: $OUT/$png"
}

# Maps on a finer grid than the terminal's: h/dx in steps of 0.01, strain in
# steps of 0.0025.
fine="--cols 221 --rows 81"
kernels=$("$F" kernels)
ytics=""
i=0
for k in $kernels; do
  ytics="$ytics${ytics:+, }'$k' $i"
  i=$((i + 1))
done

# The default scene: the library's verdict and the 2 dx mode alone.
"$M" $fine --format matrix > "$D/map_default.dat"
"$M" $fine --format matrix --theta pi > "$D/map_default_pi.dat"
"$M" $fine --format matrix --show growth > "$D/growth_default.dat"
plot map.gp map_default.png "data='$D/map_default.dat'; ttl='cubic, paper form, neighbour density: maximum over {/Symbol q} (the library verdict)'"
plot map.gp map_default_pi.png "data='$D/map_default_pi.dat'; ttl='cubic, paper form, neighbour density: the 2 dx mode only ({/Symbol q} = {/Symbol p})'"
plot growth_map.gp growth_default.png "data='$D/growth_default.dat'; ttl='cubic, paper form, neighbour density: fastest growth at c dt/h = 0.1'"

# Every kernel of the table.
for k in $kernels; do
  "$M" $fine --format matrix --kernel "$k" > "$D/map_$k.dat"
  plot map.gp "map_$k.png" "data='$D/map_$k.dat'; ttl='$k, paper form, neighbour density: maximum over {/Symbol q}'"
done
"$M" --map kernel --cols 221 --at-strain -0.01 --format matrix > "$D/map_kernels_t.dat"
"$M" --map kernel --cols 221 --at-strain 0.01 --format matrix > "$D/map_kernels_c.dat"
plot kernel_map.gp map_kernels.png "tens='$D/map_kernels_t.dat'; comp='$D/map_kernels_c.dat'; set ytics ($ytics)"

# The summed-W'' criterion of every kernel.
for k in $kernels; do
  "$F" sigma "$k" > "$D/sigma_$k.dat"
done
# The Gaussian truncated at 8h instead of 3h: the sign of its sum shows
# that the table Gaussian's negative values are its truncation.
"$F" gaussian 8 > "$D/sigma_gaussian8.dat"
plot sigma.gp sigma_kernels.png "kernels='$kernels'"

# The paper's figures 3.1, 4.1, 4.2 and 5.1 (cubic kernel).
"$F" kernel cubic > "$D/kernel_cubic.dat"
"$F" effstress cubic > "$D/effstress_cubic.dat"
for e in 1 1.5 2 2.6; do
  "$F" shells cubic "$e" > "$D/shells_cubic_$e.dat"
done
plot fig31.gp fig31_cubic_regimes.png ""
plot fig41.gp fig41_effective_stress.png ""
plot fig42.gp fig42_min_wavelength.png ""
plot fig51.gp fig51_interactions.png ""

# Growth rate against theta for several h/dx, in tension and compression.
hs="1 1.3 1.8 2.2 2.8"
for e in $hs; do
  "$M" --map theta --hdx "$e:$e" --cols 1 --rows 361 --at-strain -0.05 --format csv > "$D/theta_t_$e.csv"
  "$M" --map theta --hdx "$e:$e" --cols 1 --rows 361 --at-strain 0.05 --format csv > "$D/theta_c_$e.csv"
done
plot growth_theta.gp growth_theta.png "hs='$hs'"

# The paper's Fig. 1.3 needs the integrator's example (examples/fig13.c,
# CSV time,strain,velocity with one block per strain).
if [ -x "$B/examples/fig13" ]; then
  "$B/examples/fig13" > "$D/fig13.csv"
  awk -F, 'NR > 1 && NF == 3 { if (n++ && $2 != last) printf "\n\n"; last = $2; print $1, $2, $3 }' \
    "$D/fig13.csv" > "$D/fig13.dat"
  # When two particles first pass through each other at the first strain
  # (tools/kick runs fig13's scene; "none" if they never do).
  first=$(awk -F, 'NR == 2 { print $2 }' "$D/fig13.csv")
  cross=$("$K" --strain "$first" | awk '/^first_crossing/ { print $2 }')
  case $cross in
  none | "") plot fig13.gp fig13_kick.png "data='$D/fig13.dat'" ;;
  *) plot fig13.gp fig13_kick.png "data='$D/fig13.dat'; cross=$cross" ;;
  esac
else
  echo "figures: skipping fig13_kick.png: $B/examples/fig13 does not exist (examples/fig13.c comes with the integrator)"
fi

# Artificial stress (docs/guide.md question 5; examples/remedy_figdata, on the
# public API): the cubic's map without and with it (symmetric form,
# continuity density, eps 0.3, n 4, dp = dx, R per particle), and its working
# range in tension over h/dx and eps, in PySPH's rings setting (h and dp fixed
# at dx0 while the lattice stretches) and at fixed h/dx with dp = dx, with R
# per particle and frozen (about a minute).
RF=$B/examples/remedy_figdata
rmap="--hdx 0.8:3 --cols 221 --strain -0.1:0.1 --rows 81"
"$RF" map $rmap > "$D/remedy_map_off.dat"
"$RF" map $rmap --eps 0.3 > "$D/remedy_map_as.dat"
plot remedy_map.gp remedy_map.png "off='$D/remedy_map_off.dat'; as='$D/remedy_map_as.dat'"
rrange="--hdx 1:3 --cols 81 --eps 0:1 --rows 41"
"$RF" range --pysph $rrange > "$D/remedy_range_pp.dat"
"$RF" range --pysph $rrange --frozen > "$D/remedy_range_pf.dat"
"$RF" range $rrange > "$D/remedy_range_fp.dat"
"$RF" range $rrange --frozen > "$D/remedy_range_ff.dat"
plot remedy_range.gp remedy_range.png "pp='$D/remedy_range_pp.dat'; pf='$D/remedy_range_pf.dat'; fp='$D/remedy_range_fp.dat'; ff='$D/remedy_range_ff.dat'"

# --- Two and three dimensions ---------------------------------------------
# The analysis in 2D/3D costs more per cell (a zone search over a grid of the
# Brillouin zone), so these maps use both cores and coarser grids in 3D.
S="--density summation --form symmetric"
threads="--threads 2"

# Growth of every mode over the zone of the square and hexagonal lattices
# (one mode a cell: cheap, a fine grid), in tension and compression.
for l in square hexagonal; do
  "$M" --dim 2 --lattice "$l" $S --map zone --show growth --hdx 1.3 --at-strain -0.02 \
    --cols 241 --rows 241 --format matrix > "$D/zone_${l}_t.dat"
  "$M" --dim 2 --lattice "$l" $S --map zone --show growth --hdx 1.3 --at-strain 0.02 \
    --cols 241 --rows 241 --format matrix > "$D/zone_${l}_c.dat"
done
plot zone_growth.gp zone_growth.png "ttl='cubic kernel, h/dx = 1.3, symmetric form, summation density, c dt/h = 0.1: the growth rate of each mode'; strain=0.02"

# The atlas: every kernel on every lattice, tension and compression, the
# growth rate of the fastest mode over the zone at c dt/h = 0.1 (the
# library's search).  1D: h/dx 0.8 to 3 in steps of 0.01; 2D: in steps of
# 0.025; 3D: 0.8 to 2 in steps of 0.05 (a 3D cell at h/dx 2 takes about a
# second).
h3=2
for e in t c; do
  st=-0.02
  [ "$e" = c ] && st=0.02
  "$M" --dim 1 $S --map kernel --show growth --at-strain "$st" --hdx 0.8:3 --cols 221 --format matrix > "$D/atlas_chain_$e.dat"
  for l in square hexagonal; do
    "$M" --dim 2 --lattice "$l" $S --map kernel --show growth --at-strain "$st" --hdx 0.8:3 --cols 89 $threads \
      --format matrix > "$D/atlas_${l}_$e.dat"
  done
  for l in cubic bcc fcc; do
    "$M" --dim 3 --lattice "$l" $S --map kernel --show growth --at-strain "$st" --hdx "0.8:$h3" --cols 25 $threads \
      --max-time 900 --format matrix > "$D/atlas_${l}_$e.dat"
  done
done
plot atlas.gp atlas.png "ttl='The stability atlas: every kernel on every lattice (symmetric form, summation density)'; strain=0.02; h3=$h3; set ytics ($ytics)"

# Dehnen & Aly's FCC pairing: omega^2 / (c^2 k^2), longitudinal and the lower
# transverse, against |k| d_nn and h (tools/dehnen_aly, from sphstab_rs_k).
"$B/tools/dehnen_aly" > "$D/dehnen_aly.dat"
plot dehnen_aly.gp dehnen_aly.png ""

# The 2D integrator: examples/clump2d's particles clumping, and its measured
# growth against the analysis (mk/figures_sim.sh runs it and renders both).
sh mk/figures_sim.sh "$B" "$OUT"
