#!/bin/sh
# against020.sh: this tree against release 0.2.0 on the 2D/3D speed figures (a section of benchmarks.md).
# Usage: bench/against020.sh OUT.md   (bench/report.sh runs it; environment: B, BENCH_CC,
# BENCH_CFLAGS, BENCH_LIBS as make bench passes them, BENCH_020_FULL).
#
# 0.2.0 is commit 77cc7f0 ("NEWS: 0.2.0 dated 2026-12-15"), taken from this
# clone's history with git archive and built in a temporary folder by its own
# Makefile (its own dependency step).  bench/bench_nd.c and bench/bench_map.c
# build against either library; both copies are compiled here with the
# same compiler and flags.
# The figures:
#   - sphstab_rs_k, 2000 oblique modes at h/dx 2 (hexagonal, FCC): the
#     function's inclusive instructions by callgrind, per call;
#   - the viscous zone search (bench_nd --only dt_max LATTICE 2: a
#     sphstab_dt_max after a first, untimed one has planned the grid): CPU
#     time, medians of 5 interleaved runs, hexagonal and FCC, and the whole
#     run's instructions by callgrind on hexagonal (both calls and the plan);
#   - the 1D strain map's path (bench_map --only part, --only planned):
#     whole runs' instructions by callgrind, target no slowdown beyond 10%;
#   - the 3D FCC map: CPU time (user + sys) of sphstab-map against 0.2.0's
#     stability_map (with --density summation, which 0.2.0 did not default
#     to), the CSVs' unstable cells counted; the guide's default map (about
#     2 minutes for 0.2.0; one run of each) with
#     BENCH_020_FULL=1, otherwise its 21 cells at h/dx 1.5 to 2.5 (medians
#     of 3 interleaved runs).
# Without that history (a tarball) or without valgrind the section says what
# it could not measure.
set -eu
B=${B:-build}
out=$1
CC=${BENCH_CC:-cc}
CFLAGS=${BENCH_CFLAGS:--O2}
LIBS=${BENCH_LIBS:--lgsl -lgslcblas -llapacke -lm}
rel=77cc7f00ad08cb601d0b609046dc3ee38b6e8a74
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if ! git cat-file -e "$rel^{commit}" 2>/dev/null; then
  printf '\n## Against 0.2.0\n\nNot measured: this copy of the source has no git history holding 0.2.0 (commit 77cc7f0).\n' > "$out"
  exit 0
fi
printf '\n## Against 0.2.0\n\n' > "$out"

echo "bench: building 0.2.0 (77cc7f0) from this clone's history ..." >&2
mkdir -p "$tmp/v020"
git archive "$rel" | tar -x -C "$tmp/v020"
if ! make -C "$tmp/v020" -j2 lib build/examples/stability_map > "$tmp/build.log" 2>&1; then
  printf 'Not measured: 0.2.0 did not build here (its make lib failed).\n' >> "$out"
  sed 's/^/    /' "$tmp/build.log" | tail -20 >> "$out"
  exit 0
fi
"$CC" $CFLAGS -Iinclude bench/bench_nd.c -o "$tmp/nd_new" "$B/libsphstab.a" $LIBS -lpthread
"$CC" $CFLAGS -I"$tmp/v020/include" bench/bench_nd.c -o "$tmp/nd_old" "$tmp/v020/build/libsphstab.a" $LIBS -lpthread
"$CC" $CFLAGS -Iinclude bench/bench_map.c -o "$tmp/map1_new" "$B/libsphstab.a" $LIBS -lpthread
"$CC" $CFLAGS -I"$tmp/v020/include" bench/bench_map.c -o "$tmp/map1_old" "$tmp/v020/build/libsphstab.a" $LIBS -lpthread
map_new="$B/sphstab-map"
map_old="$tmp/v020/build/examples/stability_map"

med() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
met() { awk -v r="$1" -v t="$2" 'BEGIN { print (r >= t) ? "met" : "missed" }'; }
# cg_incl PROGRAM ARGS...: the inclusive instructions of sphstab_rs_k's public entry, or of the run.
cg() {
  fn=$1
  shift
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" "$@" > /dev/null 2>&1
  if [ "$fn" = all ]; then
    callgrind_annotate "$tmp/cg.out" | sed -n 's/^ *\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p' | tr -d ,
  else
    callgrind_annotate --inclusive=yes "$tmp/cg.out" | awk -v f="$fn" '$0 ~ ":" f " " || $0 ~ ":" f "$" { gsub(",", "", $1); print $1; exit }'
  fi
}

# top FILE: the six functions of a callgrind profile with the most instructions of their own.
top() {
  callgrind_annotate "$1" | sed -n 's/^ *[0-9,][0-9,]* *( *\([0-9.]*%\)) *\([^ ][^ ]*\).*/\2 \1/p' |
    grep -v '^PROGRAM' | head -6 | sed 's|^.*/||' | paste -sd, | sed 's/,/, /g'
}

load0=$(cut -d' ' -f1-3 /proc/loadavg)
{
  printf 'This tree against release 0.2.0 (commit 77cc7f0, built from this clone'"'"'s history by\n'
  printf 'bench/against020.sh with its own Makefile; bench/bench_nd.c and bench/bench_map.c compiled against each library\n'
  printf 'with the same compiler and flags).  Load average before: %s.\n\n' "$load0"
} >> "$out"

# sphstab_rs_k by instructions.
have_vg=no
command -v valgrind > /dev/null 2>&1 && command -v callgrind_annotate > /dev/null 2>&1 && have_vg=yes
if [ "$have_vg" = yes ]; then
  echo "bench: 0.2.0: sphstab_rs_k by callgrind ..." >&2
  printf '| figure | lattice, h/dx | 0.2.0 | this tree | 0.2.0 / this tree | target | |\n' >> "$out"
  printf '| --- | --- | --- | --- | --- | --- | --- |\n' >> "$out"
  for lat in hexagonal fcc; do
    o=$(cg sphstab_rs_k "$tmp/nd_old" --only rs_k $lat 2)
    n=$(cg sphstab_rs_k "$tmp/nd_new" --only rs_k $lat 2)
    r=$(ratio "$o" "$n")
    printf '| `sphstab_rs_k`, instructions a call (callgrind, inclusive, 2000 modes) | %s, 2 | %.0f | %.0f | %s | >= 2.5 | %s |\n' \
      $lat "$(awk -v x="$o" 'BEGIN { print x / 2000 }')" "$(awk -v x="$n" 'BEGIN { print x / 2000 }')" "$r" "$(met "$r" 2.5)" >> "$out"
  done
  echo "bench: 0.2.0: the viscous search by callgrind (hexagonal) ..." >&2
  o=$(cg all "$tmp/nd_old" --only dt_max hexagonal 2)
  n=$(cg all "$tmp/nd_new" --only dt_max hexagonal 2)
  top "$tmp/cg.out" > "$tmp/top.search"
  r=$(ratio "$o" "$n")
  printf '| viscous zone search, instructions of the whole run (the plan and both calls) | hexagonal, 2 | %s | %s | %s | >= 3 | %s |\n' \
    "$o" "$n" "$r" "$(met "$r" 3)" >> "$out"
  # The 1D strain map's path (bench_map --only: 200000 calls of a part, or
  # a planned 100 x 100 map), whole runs: no slowdown beyond 10% (0.91).
  echo "bench: 0.2.0: the 1D strain map's path by callgrind (bench_map --only) ..." >&2
  for f in "part set 1.7:1.7:set_params with a new rho0, 200000 calls" \
    "part mat 1.7:1.7:set_material, 200000 calls" "part pi 1.7:1.7:growth_rate at pi, 200000 calls" \
    "part pi 15.3:15.3:growth_rate at pi, 200000 calls" \
    "planned 0:0.8 to 3:the planned 100 x 100 strain map" \
    "planned 4:0.8 to 20:the planned 100 x 100 strain map"; do
    a=${f%%:*}
    rest=${f#*:}
    o=$(cg all "$tmp/map1_old" --only $a)
    n=$(cg all "$tmp/map1_new" --only $a)
    r=$(ratio "$o" "$n")
    printf '| %s (`bench_map --only %s`), instructions of the whole run | chain, %s | %s | %s | %s | >= 0.91 | %s |\n' \
      "${rest#*:}" "$a" "${rest%%:*}" "$o" "$n" "$r" "$(met "$r" 0.91)" >> "$out"
  done
else
  printf 'valgrind not found: no instruction counts.\n\n| figure | lattice, h/dx | 0.2.0 | this tree | 0.2.0 / this tree | target | |\n| --- | --- | --- | --- | --- | --- | --- |\n' >> "$out"
fi

# The viscous search by CPU time, interleaved.
echo "bench: 0.2.0: the viscous search by CPU time ..." >&2
for lat in hexagonal fcc; do
  : > "$tmp/o.$lat"
  : > "$tmp/n.$lat"
  for i in 1 2 3 4 5; do
    "$tmp/nd_old" --only dt_max $lat 2 | sed -n 's/.*: \([0-9.e+-]*\) s CPU.*/\1/p' >> "$tmp/o.$lat"
    "$tmp/nd_new" --only dt_max $lat 2 | sed -n 's/.*: \([0-9.e+-]*\) s CPU.*/\1/p' >> "$tmp/n.$lat"
  done
  o=$(med < "$tmp/o.$lat")
  n=$(med < "$tmp/n.$lat")
  r=$(ratio "$o" "$n")
  printf '| viscous zone search (`bench_nd --only dt_max`), CPU s (median of 5) | %s, 2 | %s | %s | %s | >= 3 | %s |\n' \
    $lat "$o" "$n" "$r" "$(met "$r" 3)" >> "$out"
done

# The 3D FCC map by CPU time (user + sys of the process), interleaved.
if [ "${BENCH_020_FULL:-0}" = 1 ]; then
  reps=1
  margs="--dim 3 --lattice fcc"
  what="the default 3D FCC map (\`--dim 3 --lattice fcc\`)"
else
  reps=3
  margs="--dim 3 --lattice fcc --hdx 1.5:2.5 --cols 3 --rows 7"
  what="21 cells of the default 3D FCC map (\`--dim 3 --lattice fcc --hdx 1.5:2.5 --cols 3 --rows 7\`; the whole map with BENCH_020_FULL=1)"
fi
echo "bench: 0.2.0: $what ..." >&2
cpu() { # out.csv command...: user + sys seconds
  f=$1
  shift
  /usr/bin/time -f '%U %S' -o "$tmp/t" "$@" > "$f" 2> /dev/null
  awk '{ print $1 + $2 }' "$tmp/t"
}
: > "$tmp/mo"
: > "$tmp/mn"
for i in $(seq $reps); do
  cpu "$tmp/old.csv" "$map_old" $margs --density summation --threads 1 --format csv --max-time 100000 >> "$tmp/mo"
  cpu "$tmp/new.csv" "$map_new" $margs --threads 1 --format csv --max-time 100000 >> "$tmp/mn"
done
o=$(med < "$tmp/mo")
n=$(med < "$tmp/mn")
r=$(ratio "$o" "$n")
printf '| %s, CPU s (user + sys, median of %s, `--threads 1 --format csv`) | fcc | %s | %s | %s | >= 10 | %s |\n' \
  "$what" "$reps" "$o" "$n" "$r" "$(met "$r" 10)" >> "$out"
if [ "$have_vg" = yes ]; then
  echo "bench: 0.2.0: a column of the FCC map by callgrind ..." >&2
  cg all "$map_new" --dim 3 --lattice fcc --hdx 2 --cols 1 --rows 3 --threads 1 --format csv > /dev/null
  top "$tmp/cg.out" > "$tmp/top.map"
  {
    printf '\nWhere this tree'"'"'s instructions go (callgrind; the six functions with the most of their own):\n'
    printf 'the viscous search on hexagonal (the whole run above): %s; one h/dx 2 column of the FCC map\n' "$(cat "$tmp/top.search")"
    printf '(`--dim 3 --lattice fcc --hdx 2 --cols 1 --rows 3 --threads 1`, the zone grid planned once for its 3 cells): %s.\n' "$(cat "$tmp/top.map")"
    printf 'A viscous mode off the symmetry lines takes its dt limit from lib/core/qep.c (the largest root of a\n'
    printf 'hyperbolic quadratic eigenproblem by Laguerre'"'"'s iteration, no QR) and, below that limit, its rate 0\n'
    printf 'without its roots where it has a unit root (lib/analysis/modes.c): this scene'"'"'s difference form\n'
    printf 'makes M of rank one, so every mode has one (the transverse waves).  A scene whose modes have none (the\n'
    printf 'symmetric form under a pressure) still takes the QR of the 2d x 2d companion for its rate at dt\n'
    printf '(lib/core/hqr.c'"'"'s reduce, from lib/scheme/general.c'"'"'s poly_pass) at every such mode.\n'
  } >> "$out"
fi
# The two maps' verdicts: the CSVs' columns as each release writes them.
vo=$(grep -c -i 'unstable' "$tmp/old.csv" || true)
vn=$(grep -c -i 'unstable' "$tmp/new.csv" || true)
printf '\nThe map'"'"'s cells called unstable: %s by 0.2.0, %s by this tree (of %s).  Load average after: %s.\n' \
  "$vo" "$vn" "$(($(wc -l < "$tmp/new.csv") - 1))" "$(cut -d' ' -f1-3 /proc/loadavg)" >> "$out"
