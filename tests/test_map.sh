#!/bin/sh
# test_map.sh: sphstab-map (sphstab-map/) against committed baselines, its option checks, colour, threads and progress.
#
# The baselines in tests/expected/ are the example's own output, committed as
# a regression baseline (tests/expected/README.md says how to regenerate
# them); their correctness is checked independently by tests/test_map_csv.c
# (the library cell by cell, closed forms, eigenvalues).  Comparison:
# tests/numdiff.awk with |a - b| <= ATOL + RTOL |a| on every number.
#   RTOL = 1e-9: dt_max and the growth rates come from Brent searches that
#     converge to ~1e-14 relative, and the rest from sums of a few terms, so
#     a different libm or compiler moves them by far less; any change of the
#     analysis moves them by much more.
#   ATOL = 1e-6 (units c/dx, CFL numbers): a mode that is neutral to
#     round-off has s ~ 1e-17 and a reported growth of up to ~1e-8 c/dx
#     (5.8e-9 in the default map), which is noise, not a result.
# The theta of the fastest mode (CSV field 11) is compared only for cells
# where a mode grows (unstable, or unstable at this time step): elsewhere it
# is the place of the largest round-off.  The baselines
# hold for the default build flags; a build that contracts a*b+c into fused
# multiply-adds (e.g. -march=native -ffp-contract=fast) changes the library's
# verdict on exact band edges such as the cubic at h/dx = 1.5.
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
no_theta() { # blank the fastest-mode theta of cells that are not unstable
  awk -F, 'BEGIN { OFS = "," } NR > 1 && $12 != "unstable" && $12 != "unstable-dt" { $11 = "-" } { print }' "$1"
}

# 1. Regression against the baselines.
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
regress "default map, terminal" map_default.txt --color never
regress "default map, CSV" map_default.csv --format csv
regress "default map at theta = pi, terminal" map_default_pi.txt --theta pi --color never
regress "quartic, terminal" map_quartic.txt --kernel quartic --color never
regress "quartic, CSV" map_quartic.csv --kernel quartic --format csv --cols 23 --rows 11
regress "wendland-c2, terminal" map_wendland-c2.txt --kernel wendland-c2 --color never
regress "wendland-c2, CSV" map_wendland-c2.csv --kernel wendland-c2 --format csv --cols 23 --rows 11
regress "kernel map, terminal" map_kernel.txt --map kernel --color never
regress "theta map, terminal" map_theta.txt --map theta --color never
regress "--cfl 5 (unstable at this time step), terminal" map_cfl5.txt --cfl 5 --color never
regress "--cfl 5 (unstable at this time step), CSV" map_cfl5.csv --cfl 5 --format csv --cols 23 --rows 11

# 2. The comparison can fail: a number moved by 1e-6 relative, a verdict
# changed, a line dropped must all be caught; a move of 1e-12 must not.
"$M" --format csv > "$tmp/base.csv"
# The first stable cell: finite dt_max > 0.
n=$(awk -F, '$12 == "stable" { print NR; exit }' "$tmp/base.csv")
awk -F, -v n="$n" 'BEGIN { OFS = "," } NR == n { $16 = sprintf("%.17g", $16 * (1 + 1e-6)) } { print }' "$tmp/base.csv" > "$tmp/m1"
awk -F, -v n="$n" 'BEGIN { OFS = "," } NR == n { $16 = sprintf("%.17g", $16 * (1 + 1e-12)) } { print }' "$tmp/base.csv" > "$tmp/m2"
sed "${n}s/,stable,/,marginal,/" "$tmp/base.csv" > "$tmp/m3"
sed '500d' "$tmp/base.csv" > "$tmp/m4"
r1=$(numdiff m1 "$tmp/base.csv" "$tmp/m1" | grep -c '^FAIL')
r2=$(numdiff m2 "$tmp/base.csv" "$tmp/m2" | grep -c '^PASS')
r3=$(numdiff m3 "$tmp/base.csv" "$tmp/m3" | grep -c '^FAIL')
r4=$(numdiff m4 "$tmp/base.csv" "$tmp/m4" | grep -c '^FAIL')
if [ "$r1$r2$r3$r4" = 1111 ] && ! cmp -s "$tmp/base.csv" "$tmp/m2"; then
  echo "PASS: numdiff catches a 1e-6 change, a changed word and a missing line, and accepts 1e-12"
else
  echo "FAIL: numdiff self-test (1e-6: $r1 FAIL, 1e-12: $r2 PASS, word: $r3 FAIL, line: $r4 FAIL; want 1 each)"
fi

# 3. Invalid options: a message naming the option, a non-zero exit, nothing
# on stdout.
bad=0
badopt() { # option-named-in-message args...
  want=$1
  shift
  "$M" "$@" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ "$rc" -eq 0 ] || [ -s "$tmp/out" ] || ! grep -q -- "$want" "$tmp/err"; then
    echo "  sphstab-map $*: exit $rc, $(wc -c < "$tmp/out") bytes on stdout, stderr: $(cat "$tmp/err")"
    bad=$((bad + 1))
  fi
}
badopt --kernel --kernel nosuch
badopt --form --form lagrangian
badopt --density --density sph
badopt --alpha --alpha -1
badopt --alpha --alpha nan
badopt --epsilon --epsilon -0.1
badopt --cfl --cfl 0
badopt --hdx --hdx 3:1
badopt --hdx --hdx 0:2
badopt --hdx --hdx 1:2:3
badopt --hdx --hdx 1:3000
badopt --hdx --hdx=2:2
badopt --strain --strain -0.1:1
badopt --strain --strain 0.1:-0.1
badopt --at-strain --map theta --at-strain 2
badopt --theta-range --map theta --theta-range 0:1.5
badopt --cols --cols 0
badopt --rows --rows x
badopt --cols --cols 4000 --rows 4000
badopt --format --format json
badopt --color --color sometimes
badopt --show --show everything
badopt --map --map pressure
badopt --theta --theta 2
badopt --threads --threads 0
badopt --progress-after --progress-after -1
badopt --bogus --bogus 1
badopt --cols --cols
badopt --kernel --map kernel --kernel cubic
badopt --strain --map theta --strain -0.1:0
badopt --at-strain --at-strain -0.1
badopt --dim --dim 4
badopt --density --dim 2 --density neighbour
badopt --lattice --lattice honeycomb
badopt --lattice --lattice square
badopt --kernel --kernel wendland
badopt "--show criterion" --map theta --show criterion
badopt --stress --stress 0.1 --sound-speed 1
badopt --at-theta --at-theta 0.5
badopt --dt --dt 0.1
badopt --cols --report --cols 3
badopt --hdx --report --hdx 1:2
badopt --sound-speed --report --stress 0.1
badopt --stress --report --stress 0.1 --sound-speed 1 --at-strain 0.01
badopt --dt --report --dt 0.1 --cfl 0.2
badopt --at-theta --report --at-theta 0.5,x
badopt --max-time --max-time 0
badopt --max-time --hdx 1000:2000 --cols 400
badopt --stress --report --stress 2 --sound-speed 1
nbad=$(grep -c '^badopt ' "$0")
if [ "$bad" -eq 0 ]; then
  echo "PASS: $nbad invalid option sets: each names its option, exits non-zero, prints no map"
else
  echo "FAIL: $bad invalid option sets not rejected properly"
fi
# 80 columns: every terminal view of the default grid, legend included.
wide=0
for v in "" "--show growth" "--show dtmax" "--show criterion" "--theta pi" "--map theta" "--map kernel" \
         "--cfl 5" "--cfl 5 --show dtmax" "--cfl 5 --show growth" "--map theta --cfl 5"; do
  w=$("$M" $v --color never | awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }')
  [ "$w" -gt 80 ] && { echo "  sphstab-map $v: a line of $w characters"; wide=$((wide + 1)); }
done
w=$("$M" --help | awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }')
[ "$w" -gt 80 ] && { echo "  sphstab-map --help: a line of $w characters"; wide=$((wide + 1)); }
if [ "$wide" -eq 0 ]; then
  echo "PASS: the terminal maps of the default grid and --help fit in 80 columns (12 outputs)"
else
  echo "FAIL: $wide outputs wider than 80 columns"
fi
if "$M" --help > "$tmp/out" && grep -q -- --theta-range "$tmp/out" && grep -q wendland-c6 "$tmp/out"; then
  echo "PASS: --help exits 0 and lists the options and kernels"
else
  echo "FAIL: --help"
fi

# 4. Colour: only when asked or when stdout is a terminal.
esc=$(printf '\033')
"$M" > "$tmp/piped"
"$M" --color always > "$tmp/always"
"$M" --color never > "$tmp/never"
if ! grep -q "$esc" "$tmp/piped" && ! grep -q "$esc" "$tmp/never" && grep -q "$esc" "$tmp/always" &&
   [ "$(sed "s/$esc\[[0-9;]*m//g" "$tmp/always")" = "$(cat "$tmp/never")" ]; then
  echo "PASS: colour: none when piped or with --color never; --color always differs only by ANSI codes"
else
  echo "FAIL: colour escapes in piped output, or missing with --color always"
fi
if command -v script > /dev/null 2>&1; then
  script -qc "$M" /dev/null > "$tmp/tty" 2>&1 < /dev/null
  NO_COLOR=1 script -qc "$M" /dev/null > "$tmp/tty-nc" 2>&1 < /dev/null
  if grep -q "$esc" "$tmp/tty" && ! grep -q "$esc" "$tmp/tty-nc"; then
    echo "PASS: colour on a terminal (script(1)) by default, none with NO_COLOR"
  else
    echo "FAIL: colour on a terminal: escapes $(grep -c "$esc" "$tmp/tty") lines, with NO_COLOR $(grep -c "$esc" "$tmp/tty-nc")"
  fi
fi

# 5. Threads: the same bytes whatever the thread count; maps of 1e6 cells
# and more, and maps estimated at more than a second on one thread, use
# every core by default, others one thread.
"$M" --format csv --cols 120 --rows 60 --threads 1 > "$tmp/t1"
"$M" --format csv --cols 120 --rows 60 --threads 2 > "$tmp/t2"
"$M" --format csv --map kernel --cols 50 --threads 1 > "$tmp/k1"
"$M" --format csv --map kernel --cols 50 --threads 3 > "$tmp/k3"
if cmp -s "$tmp/t1" "$tmp/t2" && cmp -s "$tmp/k1" "$tmp/k3" && [ -s "$tmp/t1" ]; then
  echo "PASS: 1, 2 and 3 threads give identical CSV (strain and kernel maps)"
else
  echo "FAIL: output depends on the thread count"
fi
ncpu=$(getconf _NPROCESSORS_ONLN 2> /dev/null || echo 1)
big="--theta pi --show dtmax --format matrix --cols 1000 --rows 1000"
"$M" $big --timing > "$tmp/b0" 2> "$tmp/b0.err"
"$M" $big --threads 1 > "$tmp/b1"
"$M" --theta pi --show dtmax --format matrix --cols 999 --rows 1000 --timing > /dev/null 2> "$tmp/s.err"
want=$ncpu
[ "$want" -gt 64 ] && want=64
if cmp -s "$tmp/b0" "$tmp/b1" && grep -q "with $want thread" "$tmp/b0.err" && grep -q "with 1 thread" "$tmp/s.err"; then
  echo "PASS: a 1e6-cell map uses $want threads by default, 999000 cells one, with output identical to one thread"
else
  echo "FAIL: default threads for large maps: $(cat "$tmp/b0.err") / $(cat "$tmp/s.err") (want $want and 1)"
fi
# A map the library estimates at more than a second on one thread (two
# FCC columns, about 0.6 s of CPU, estimated at 1.25 s) uses every
# core too, up to its two tasks.
long="--dim 3 --lattice fcc --hdx 3.8:3.9 --cols 2 --rows 1 --format csv"
"$M" $long --timing > "$tmp/l0" 2> "$tmp/l0.err"
"$M" $long --threads 1 > "$tmp/l1"
want2=$ncpu
[ "$want2" -gt 2 ] && want2=2
if cmp -s "$tmp/l0" "$tmp/l1" && [ -s "$tmp/l0" ] && grep -q "with $want2 thread.*estimated" "$tmp/l0.err"; then
  echo "PASS: a map estimated at more than a second uses $want2 threads by default (its tasks), with output identical to one thread"
else
  echo "FAIL: default threads for a long map: $(cat "$tmp/l0.err") (want $want2)"
fi

# 6. Progress: on stderr once the map has taken --progress-after seconds
# (1 by default), only when stderr is a terminal; --timing times the whole
# run and its steps.
if command -v script > /dev/null 2>&1; then
  script -qc "$M --progress-after 0 > /dev/null" "$tmp/ts" > /dev/null 2>&1 < /dev/null
  script -qc "$M --progress-after 0 > /dev/null 2> $tmp/p.err" /dev/null > /dev/null 2>&1 < /dev/null
  script -qc "$M > /dev/null" "$tmp/ts1" > /dev/null 2>&1 < /dev/null
  if grep -q "% of 945 cells, [0-9.]* s, [0-9.e+]* cells/s, about [0-9]* s left" "$tmp/ts" &&
     [ ! -s "$tmp/p.err" ] && ! grep -q "% of" "$tmp/ts1"; then
    echo "PASS: progress on a terminal's stderr after --progress-after, with the time taken, the rate and the time left; none when stderr is a file or the map is fast"
  else
    echo "FAIL: progress: tty $(grep -c 'cells' "$tmp/ts") lines; file stderr $(wc -c < "$tmp/p.err") bytes; fast map $(grep -c '% of' "$tmp/ts1")"
  fi
fi
"$M" --cols 12 --rows 5 --timing > /dev/null 2> "$tmp/t.err"
if grep -q "^sphstab-map: 60 cells in [0-9.]* s with 1 thread (plan, check and estimate [0-9.]* s, cells [0-9.]* s = .* us a cell, output [0-9.]* s; estimated .* s)$" "$tmp/t.err"; then
  echo "PASS: --timing: the whole run, and its planning, cells and output"
else
  echo "FAIL: --timing: $(cat "$tmp/t.err")"
fi
