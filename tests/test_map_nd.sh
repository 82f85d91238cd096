#!/bin/sh
# test_map_nd.sh: stability_map in 2D/3D: the zone and direction maps and the 2D/3D words of every map, against committed baselines; their option checks, widths and threads.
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
M=$B/examples/stability_map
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
regress() { # name baseline args...
  name=$1 base=$2
  shift 2
  if ! "$M" "$@" > "$tmp/out" 2> "$tmp/err"; then
    echo "FAIL: baseline $name: stability_map $* exited with an error: $(cat "$tmp/err")"
    return
  fi
  case "$base" in
  *.csv)
    no_theta "$E/$base" > "$tmp/want"
    no_theta "$tmp/out" > "$tmp/got"
    numdiff "baseline $name (stability_map $*)" "$tmp/want" "$tmp/got" ;;
  *) numdiff "baseline $name (stability_map $*)" "$E/$base" "$tmp/out" ;;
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
    echo "  stability_map $*: exit $rc, $(wc -c < "$tmp/out") bytes on stdout, stderr: $(cat "$tmp/err")"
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
badopt "--density" --dim 3 --map zone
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
  [ "$w" -gt 80 ] && { echo "  stability_map $S2 $v: a line of $w characters"; wide=$((wide + 1)); }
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
