#!/bin/sh
# test_map_nd.sh: sphstab-map in 2D/3D: the zone and direction maps and the 2D/3D words of every map, against committed baselines; their option checks, widths and threads.
#
# The baselines tests/expected/map_nd_*.{txt,csv} are the program's own
# output (tests/expected/README.md says how to regenerate them), compared by
# tests/numdiff.awk as in tests/test_map.sh (numbers to 1e-6 + 1e-9 |x|,
# words exactly; that script's header says why).  The numbers themselves
# are checked cell by cell against the long-double ND oracle by
# tests/test_map_nd.c.  The fastest mode's theta components (CSV fields 11,
# 20, 21) are compared only where a mode grows: elsewhere they are the
# place of the largest round-off (or the largest of several neutral modes).
set -u
B=${B:-build}
M=$B/sphstab-map
E=tests/expected
RTOL=1e-9
ATOL=1e-6
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

numdiff() { # name expected actual
  awk -v rtol=$RTOL -v atol=$ATOL -v name="$1" -f tests/numdiff.awk "$2" "$3"
}
no_theta() { # blank the fastest-mode theta of the cells where nothing grows (max maps only)
  awk -F, 'BEGIN { OFS = "," } NR > 1 && $2 == "max" && $12 != "unstable" && $12 != "unstable-dt" {
             $11 = "-"; if (NF >= 20) $20 = "-"; if (NF >= 21) $21 = "-" } { print }' "$1"
}

S2="--dim 2 --density summation --form symmetric"
# --full (make check-deep): the one statement of guide question 4 that costs
# most, the kernel table in tension (184 zone searches that each find
# growth: 4.5 s), alone; make test runs the rest.
case "${1:-}" in
--full)
  t=$("$M" --dim 2 --lattice hexagonal --form symmetric --density summation --map kernel --at-strain -0.02 \
        --hdx 0.8:3 --cols 23 --format csv | awk -F, 'NR > 1 && $12 != "unstable" { n++ } END { print n + 0 }')
  if [ "$t" = 0 ]; then
    echo "PASS: docs: guide question 4: in 2% tension every kernel is unstable at every h/dx on the hexagonal lattice"
  else
    echo "FAIL: docs: guide question 4: $t cells of the hexagonal kernel table in tension are not unstable"
  fi
  exit 0 ;;
"") ;;
*) echo "usage: $0 [--full]" >&2; exit 2 ;;
esac
regress() { # name baseline args...
  name=$1 base=$2
  shift 2
  if ! "$M" "$@" > "$tmp/out" 2> "$tmp/err"; then
    echo "FAIL: baseline $name: sphstab-map $* exited with an error: $(cat "$tmp/err")"
    return
  fi
  case "$base" in
  *.csv)
    no_theta "$E/$base" > "$tmp/want"
    no_theta "$tmp/out" > "$tmp/got"
    numdiff "baseline $name (sphstab-map $*)" "$tmp/want" "$tmp/got" ;;
  *) numdiff "baseline $name (sphstab-map $*)" "$E/$base" "$tmp/out" ;;
  esac
}
# 1. Regression against the baselines.
regress "square zone map, terminal" map_nd_square_zone.txt $S2 --map zone --color never
regress "hexagonal zone map, growth, terminal" map_nd_hex_zone_growth.txt \
  --dim 2 --lattice hexagonal --density summation --form symmetric --map zone --show growth --color never
regress "square zone map, CSV" map_nd_square_zone.csv $S2 --map zone --cols 13 --rows 7 --format csv
regress "FCC zone plane (1,1,0) x (0,0,1), terminal" map_nd_fcc_zone.txt \
  --dim 3 --lattice fcc --density summation --form symmetric --map zone --plane 1,1,0:0,0,1 \
  --zone-x 0:2 --zone-y 0:2 --cols 41 --rows 21 --color never
regress "square direction (1,1), terminal" map_nd_square_direction.txt $S2 --map direction \
  --direction 1,1 --k-range 0:1.4 --color never
regress "square direction (1,1), CSV" map_nd_square_direction.csv $S2 --map direction \
  --direction 1,1 --cols 9 --rows 11 --format csv
regress "square strain map, terminal" map_nd_square_strain.txt $S2 --cols 12 --rows 5 --color never
regress "square kernel map, terminal" map_nd_square_kernel.txt $S2 --map kernel --cols 12 --color never
regress "square criterion, terminal" map_nd_square_criterion.txt $S2 --show criterion --cols 12 \
  --rows 5 --color never
regress "BCC strain column, CSV" map_nd_bcc_strain.csv --dim 3 --lattice bcc --density summation \
  --form symmetric --hdx 1.3 --cols 1 --strain -0.02:0.02 --rows 3 --format csv

# 2. Invalid options of the new maps and of 2D/3D: a message naming the
# option, a non-zero exit, nothing on stdout.
bad=0 nbad=0
badopt() { # option-named-in-message args...
  want=$1
  shift
  nbad=$((nbad + 1))
  "$M" "$@" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ "$rc" -eq 0 ] || [ -s "$tmp/out" ] || ! grep -q -- "$want" "$tmp/err"; then
    echo "  sphstab-map $*: exit $rc, $(wc -c < "$tmp/out") bytes on stdout, stderr: $(cat "$tmp/err")"
    bad=$((bad + 1))
  fi
}
badopt "--map theta" $S2 --map theta
badopt "--theta pi" $S2 --theta pi
badopt "--map zone" --map zone
badopt "--hdx" $S2 --map zone --hdx 1:2
badopt "--plane" $S2 --map zone --plane 1,0,0:0,1,0
badopt "--plane" --dim 3 --density summation --map zone --plane 1,1,0:1,0,0
badopt "--plane" --dim 3 --density summation --map zone --plane 1,1:0,0,1
badopt "--plane" --dim 3 --density summation --map zone --plane 1,0,0
badopt "--direction" $S2 --map direction --direction 1,1,1
badopt "--direction" $S2 --map direction --direction 0,0
badopt "--direction" $S2 --map direction --direction 1,x
badopt "--direction" --direction 1
badopt "--zone-x" $S2 --map direction --zone-x 0:1
badopt "--zone-x" $S2 --map zone --zone-x 1:0
badopt "--zone-x" $S2 --map zone --zone-x 1:1
badopt "--zone-y" $S2 --map zone --zone-y 0:2e6
badopt "--k-range" --map direction --k-range -1:1
badopt "--k-range" $S2 --map zone --k-range 0:1
badopt "--show criterion" $S2 --map zone --show criterion
badopt "--show criterion" $S2 --map direction --show criterion
badopt "--strain" $S2 --map zone --strain -0.1:0
badopt "--theta-range" $S2 --map direction --theta-range 0:1
badopt "--stress" $S2 --map zone --stress 0.1
badopt "--at-theta" --report $S2 --at-theta 1,0,1
badopt "--plane" --report --dim 3 --density summation --plane 1,0,0:0,1,0
badopt "--density" --dim 3 --map zone --density neighbour
if [ "$bad" -eq 0 ]; then
  echo "PASS: $nbad invalid 2D/3D option sets: each names its option, exits non-zero, prints no map"
else
  echo "FAIL: $bad of $nbad invalid 2D/3D option sets not rejected properly"
fi

# 3. 80 columns: the terminal views of the zone and direction maps' default
# grids, legends and headers included, and --help.
wide=0 n=0
for v in "--map zone" "--map zone --show growth" "--map zone --show dtmax" "--map zone --cfl 3" \
         "--map direction" "--map direction --show growth" "--map direction --direction 1,1"; do
  n=$((n + 1))
  w=$("$M" $S2 $v --color never | awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }')
  [ "$w" -gt 80 ] && { echo "  sphstab-map $S2 $v: a line of $w characters"; wide=$((wide + 1)); }
done
n=$((n + 1))
w=$("$M" --dim 3 --lattice fcc --density summation --kernel wendland-c2 --map zone --plane 1,1,0:0,0,1 --color never |
    awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }')
[ "$w" -gt 80 ] && { echo "  3D zone plane: a line of $w characters"; wide=$((wide + 1)); }
if [ "$wide" -eq 0 ]; then
  echo "PASS: the terminal zone and direction maps of the default grids fit in 80 columns ($n outputs)"
else
  echo "FAIL: $wide of $n outputs wider than 80 columns"
fi

# 4. Words: 2D/3D maps speak of the Brillouin zone and its zone-boundary
# modes, never of "the 2 dx mode" or theta in (0, pi]; 1D maps keep theirs.
"$M" $S2 --cols 5 --rows 3 --color never > "$tmp/s2"
"$M" $S2 --show criterion --cols 5 --rows 3 --color never > "$tmp/c2"
"$M" $S2 --cols 5 --rows 3 --format matrix > "$tmp/m2"
"$M" --dim 3 --density summation --report --hdx 1.3 > "$tmp/r3"
if grep -q "maximum over the Brillouin zone" "$tmp/s2" && grep -q "zone-boundary mode" "$tmp/s2" &&
   grep -q "zone-boundary mode" "$tmp/c2" && grep -q "max over the Brillouin zone" "$tmp/m2" &&
   grep -q "zone-boundary" "$tmp/m2" && grep -q "^# dim 2, lattice square" "$tmp/m2" &&
   ! grep -q "2 dx\|(0, pi\]\|sum_odd" "$tmp/s2" "$tmp/c2" "$tmp/m2" &&
   grep -q "^fastest_theta: .* .* .* (theta_a" "$tmp/r3" && grep -q "zone-boundary" "$tmp/r3" &&
   ! grep -q "2 dx" "$tmp/r3"; then
  echo "PASS: 2D/3D terminal, matrix and report say 'maximum over the Brillouin zone' and 'zone-boundary modes', not '2 dx mode'"
else
  echo "FAIL: 2D/3D words: $(cat "$tmp/s2" "$tmp/c2" "$tmp/m2" "$tmp/r3" | grep -n '2 dx\|(0, pi\]\|sum_odd\|zone' | head -5)"
fi

# 5. Threads: the zone map's cells do not depend on the thread count.
"$M" $S2 --map zone --format csv --threads 1 > "$tmp/z1"
"$M" $S2 --map zone --format csv --threads 3 > "$tmp/z3"
if cmp -s "$tmp/z1" "$tmp/z3" && [ "$(wc -l < "$tmp/z1")" -eq 1892 ]; then
  echo "PASS: a 61 x 31 zone map is the same with 1 and 3 threads"
else
  echo "FAIL: zone map with 1 and 3 threads: $(wc -l < "$tmp/z1") and $(wc -l < "$tmp/z3") lines, cmp $(cmp "$tmp/z1" "$tmp/z3" 2>&1)"
fi

# 6. The 2D/3D statements of docs/guide.md (question 4) and docs/theory.md
# (sections 7 and 17), rerun with the commands the docs show and compared with the
# output they quote (numdiff: numbers to 1e-12 relative, words exactly; the
# quoted numbers are the program's shortest exact forms, so only a change
# of the analysis moves them by more).
docs() { # name expected-file actual-file
  awk -v rtol=1e-12 -v atol=0 -v name="docs: $1" -f tests/numdiff.awk "$2" "$3"
}
for l in "1 chain" "2 square" "2 hexagonal"; do set -- $l
  "$M" --dim $1 --lattice $2 --hdx 1.3 --cols 1 --strain -0.02:0.02 --rows 3 --form symmetric \
    --density summation --alpha 1 --epsilon 0.01 --format csv | tail -3 | cut -d, -f10,12,14,15,16,19
done > "$tmp/g1"
cat > "$tmp/w1" <<'EOF'
-0.02,unstable,1,0.011100032892111674,0,chain
0,marginal,0,0,0.783871812802582,chain
0.02,stable,-1,0,0.7792888493114405,chain
-0.02,unstable,1,0.022271943761514295,0,square
0,marginal,0,0,1.0150721597581203,square
0.02,unstable,1,0.0010548326549251865,0,square
-0.02,unstable,1,0.0027451142540082804,0,hexagonal
0,marginal,0,0,1.0808140613089097,hexagonal
0.02,unstable,1,0.012316746146536413,0,hexagonal
EOF
docs "guide question 4: chain stable, square and hexagonal unstable in 2% compression" "$tmp/w1" "$tmp/g1"
"$M" --dim 2 --lattice hexagonal --form symmetric --density summation --map kernel \
  --at-strain 0.02 --hdx 0.8:3 --cols 23 --color never | sed -n 6,16p > "$tmp/g2"
cat > "$tmp/w2" <<'EOF'
kernel
      cubic |....UUUUuuUUUUUUuuuuUUU
    quartic |.UUUu..UUUuuuUUUUUUUUUU
    quintic |....UUUUuuUUUUUUuuuuuuU
wendland-c2 |.Uu...Uu..uU..uuu..uu..
wendland-c4 |........u...uu...u...uu
wendland-c6 |.......................
   gaussian |..uUUUUUUUUUUUUUUUUUUUU
  quadratic |Uu..UU..uUU.uUu..uuU.uU
            +--+----+----+----+----+
               1   1.5   2   2.5   3  h/dx
EOF
docs "guide question 4: the kernel table on the hexagonal lattice in compression, Wendland C6 stable" "$tmp/w2" "$tmp/g2"
for c in 0.6 0.7; do
  "$M" --dim 2 --lattice hexagonal --form symmetric --density summation --kernel wendland-c6 --hdx 1.3 \
    --cols 1 --strain 0.02:0.02 --rows 1 --alpha 1 --epsilon 0.01 --cfl $c --format csv | tail -1 | cut -d, -f8,12,15,16,17
done > "$tmp/g3"
printf '0.6,stable,0,0.6498098270209037,stable\n0.7,unstable-dt,0.16585567107713525,0.6498098270209037,stable\n' > "$tmp/w3"
docs "guide question 4: Wendland C6 on the hexagonal lattice, c dt_max/h = 0.650, unstable-dt at 0.7" "$tmp/w3" "$tmp/g3"
for k in cubic wendland-c4 wendland-c6; do for h in 1.1 1.3 1.6; do printf "%s %s " $k $h
  "$M" --dim 3 --lattice fcc --form symmetric --density summation --kernel $k --hdx $h:$h --cols 1 \
    --strain 0.375:0.375 --rows 1 --format csv | tail -1 | cut -d, -f12,13,15; done; done > "$tmp/g4"
cat > "$tmp/w4" <<'EOF'
cubic 1.1 unstable,0.02844551372996081,0.36004051119859143
cubic 1.3 unstable,0.034982168828565134,0.3970604665094686
cubic 1.6 unstable,0.00034082863212688577,0.1604436166868175
wendland-c4 1.1 stable,-0.005978571213484991,0
wendland-c4 1.3 unstable,-0.004068906636015796,0.057087765660736964
wendland-c4 1.6 unstable,-0.000675280573401479,0.0014370220497577095
wendland-c6 1.1 unstable,-0.02221091407003945,0.07715523509488258
wendland-c6 1.3 stable,-0.004565570180921068,0
wendland-c6 1.6 stable,-0.000542379102733986,0
EOF
docs "guide question 4: Dehnen & Aly's gas on FCC, the cubic pairs, the Wendland kernels do not" "$tmp/w4" "$tmp/g4"
for l in "2 square 1,0" "2 hexagonal 1,0" "3 cubic 1,0,0" "3 bcc 1,0,0" "3 fcc 1,0,0"; do set -- $l
  for e in -0.01 0.01; do printf "%s %s " $2 $e
    "$M" --dim $1 --lattice $2 --density summation --form symmetric --map direction --direction $3 \
      --hdx 1.3 --cols 1 --k-range 0.05:0.05 --rows 1 --at-strain $e --format csv | tail -1 | cut -d, -f12,15
  done
done > "$tmp/g5"
cat > "$tmp/w5" <<'EOF'
square -0.01 unstable,0.004143413062062727
square 0.01 stable,0
hexagonal -0.01 stable,0
hexagonal 0.01 unstable,0.005235603283608293
cubic -0.01 unstable,0.0037949902403810994
cubic 0.01 stable,0
bcc -0.01 stable,0
bcc 0.01 unstable,0.004214560354286838
fcc -0.01 stable,0
fcc 0.01 unstable,0.0047217821855825405
EOF
docs "theory 17.1: long transverse waves grow in tension on square and cubic, in compression on hexagonal, BCC, FCC" "$tmp/w5" "$tmp/g5"
for l in "1 chain" "2 square" "2 hexagonal" "3 cubic" "3 bcc" "3 fcc"; do set -- $l
  "$M" --dim $1 --lattice $2 --density summation --form symmetric --hdx 1.6 --cols 1 \
    --strain -0.005:-0.005 --rows 1 --format csv | tail -1 | cut -d, -f12,19
done > "$tmp/g6"
printf 'marginal,chain\nunstable,square\nunstable,hexagonal\nunstable,cubic\nunstable,bcc\nunstable,fcc\n' > "$tmp/w6"
docs "theory 17.2: cubic h/dx 1.6, strain -0.005: marginal on the chain, unstable on every 2D/3D lattice" "$tmp/w6" "$tmp/g6"
"$M" --dim 2 --density summation --form symmetric --hdx 3 --cols 1 --strain 0.1:0.1 --rows 1 --format csv |
  cut -d, -f9-15,20 > "$tmp/g7"
printf 'h_over_dx,strain,theta,verdict,criterion,criterion_sign,growth,theta_y\n3,0.1,1.9654349001416411,unstable,-5.330298888430591e-06,-1,0.028270827016774587,1.5070535876528652\n' > "$tmp/w7"
docs "theory 7: the criterion is negative and the square lattice unstable (h/dx 3, strain +0.1)" "$tmp/w7" "$tmp/g7"
"$M" --dim 2 --lattice hexagonal --form symmetric --density summation --alpha 1 --epsilon 0.01 \
  --map zone --at-strain 0.02 --zone-x 0:1.4 --zone-y 0:1.2 --cols 29 --rows 13 --show growth --color never > "$tmp/g8"
sed -n '/^```$/,/^```$/p' docs/guide.md | awk '/--map zone --at-strain 0.02 --zone-x 0:1.4/ { on = 1; next } on && /^```$/ { exit } on' > "$tmp/w8"
docs "guide question 4: the growth over the hexagonal zone in compression, as quoted" "$tmp/w8" "$tmp/g8"
