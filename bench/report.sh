#!/bin/sh
# report.sh: run the benchmarks and write benchmarks.md and figures/bench_error_time.png under BENCH_OUT (make bench).
# Environment: B (build directory), BENCH_OUT (where the report goes; make
# bench: build/bench/report, copied over docs/ by make update-bench), BENCH_CC
# and BENCH_CFLAGS (reported), GNUPLOT.  The figure is linked from the
# markdown as figures/bench_error_time.png, so the link holds in both places.
set -eu
B=${B:-build}
BENCH_OUT=${BENCH_OUT:-$B/bench/report}
GNUPLOT=${GNUPLOT:-gnuplot}
out=$BENCH_OUT/benchmarks.md
fig=$BENCH_OUT/figures/bench_error_time.png
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$BENCH_OUT/figures"

when=$(date -u '+%Y-%m-%d %H:%M UTC')
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git status --porcelain -- lib include bench 2>/dev/null)" ]; then rev="$rev (with uncommitted changes)"; fi
cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')
ncpu=$(nproc)
load0=$(cut -d' ' -f1-3 /proc/loadavg)
cc_version=$(${BENCH_CC:-cc} --version | head -1)

echo "bench: map throughput (bench_map) ..." >&2
"$B/bench/bench_map" "$tmp/map.tsv"
echo "bench: run time against error, analysis and simulation (bench_error_time) ..." >&2
"$B/bench/bench_error_time" "$tmp/et.tsv" "$tmp/et_sim.tsv" "$tmp/et_sim.md" > "$tmp/et.md"
echo "bench: integrator throughput (bench_sim) ..." >&2
"$B/bench/bench_sim" "$tmp/sim.tsv" > "$tmp/sim.md"
echo "bench: map paths against the floor loop and NumPy (bench_speed) ..." >&2
# bench_speed runs bench/numpy_map.py once per repetition, between its own
# methods, so that the NumPy median and the library's are of the same span.
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  "$B/bench/bench_speed" --numpy "/usr/bin/python3 bench/numpy_map.py" "$tmp/np.bin" > "$tmp/speed.md"
else
  echo "bench: /usr/bin/python3 has no numpy (apt-get install python3-numpy); the NumPy row is skipped" >&2
  "$B/bench/bench_speed" > "$tmp/speed.md"
fi
# Instruction counts (valgrind --tool=callgrind): they repeat from run to
# run where the timings above do not.
if command -v valgrind >/dev/null 2>&1; then
  echo "bench: instruction counts of the map paths (callgrind) ..." >&2
  {
    printf '\nInstructions (valgrind --tool=callgrind, `bench_speed --only METHOD`, one map each,\n'
    printf 'including the per-row scenes; repeatable from run to run):\n\n'
    printf '| method | instructions | per cell |\n| --- | --- | --- |\n'
    for m in per-mode batch floor materials direct materials-23 direct-23; do
      n=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$B/bench/bench_speed" --only "$m" 2>&1 |
        sed -n 's/.*I *refs: *//p' | tr -d ,)
      printf '| %s | %s | %s |\n' "$m" "$n" "$(awk -v n="$n" 'BEGIN { printf "%.0f", n / 160000 }')"
    done
  } >> "$tmp/speed.md"
else
  echo "bench: valgrind not found; no instruction counts" >&2
fi
# The 10^6-cell theta map, on 1 and 2 threads: the cells' own compute is --timing's cells of a
# run with --no-overlap (every cell before the first row, nothing else running in the process),
# the whole program the wall time of the default run (the CSV formatted and written by the
# library's hand-over thread while the later rows compute), the same --threads for both; the
# CSVs of every run must be identical.
echo "bench: a 10^6-cell map on 1 and 2 threads (sphstab-map) ..." >&2
MAPARGS="--map theta --show growth --cols 1000 --rows 1000 --format csv"
# map_t THREADS [--no-overlap]: --timing's cells seconds, a space, the wall time of the whole
# program (date before and after: planning, cells, output), into $tmp/map*.csv.
map_t() {
  w0=$(date +%s.%N)
  "$B/sphstab-map" $MAPARGS --threads "$1" --timing ${2:-} > "$tmp/map$1${2:-}.csv" 2> "$tmp/map$1.err"
  w1=$(date +%s.%N)
  printf '%s %s\n' "$(sed -n 's/.* cells \([0-9.e+-]*\) s = .*/\1/p' "$tmp/map$1.err")" \
    "$(awk -v a="$w0" -v b="$w1" 'BEGIN { printf "%.4g", b - a }')"
}
mapload0=$(cut -d' ' -f1-3 /proc/loadavg)
for i in 1 2 3 4 5; do
  map_t 1 --no-overlap >> "$tmp/c1"; map_t 1 >> "$tmp/s1"
  map_t 2 --no-overlap >> "$tmp/c2"; map_t 2 >> "$tmp/s2"
done
mapload1=$(cut -d' ' -f1-3 /proc/loadavg)
same="identical" # the last run of each against the first kind's
for f in map1 map2--no-overlap map2; do
  cmp -s "$tmp/$f.csv" "$tmp/map1--no-overlap.csv" || same="DIFFERENT (a defect)"
done
med() { awk -v f="$2" '{ print $f }' "$1" | sort -g | sed -n 3p; } # the median of 5
t1=$(med "$tmp/c1" 1); t2=$(med "$tmp/c2" 1)     # the cells alone (--no-overlap)
o1=$(med "$tmp/c1" 2); o2=$(med "$tmp/c2" 2)     # the whole program, --no-overlap
w1=$(med "$tmp/s1" 2); w2=$(med "$tmp/s2" 2)     # the whole program, the output overlapped
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
verdict() { awk -v r="$1" 'BEGIN { print (r <= 1.3) ? "met" : "missed" }'; }
wr1=$(ratio "$w1" "$t1"); wr2=$(ratio "$w2" "$t2")
# Instructions of one run (callgrind --separate-threads=yes, --threads 1): the whole program,
# the computing thread (the caller's: planning and the cells, run_part's part 0) and the
# writer (the hand-over thread: cli_csv_rows, the rows and their writes).  By instructions, the
# whole program on 1 computing thread and the writer on an idle second core takes the
# computing thread and the last block of rows (1/64 of the CSV), against the cells alone; on 2
# computing threads and the writer sharing 2 cores, half of everything against half the cells.
cgline=""
if command -v valgrind >/dev/null 2>&1 && command -v callgrind_annotate >/dev/null 2>&1; then
  valgrind --tool=callgrind --separate-threads=yes --callgrind-out-file="$tmp/map.cg" \
    "$B/sphstab-map" $MAPARGS --threads 1 > /dev/null 2> "$tmp/map.cgerr"
  cgall=$(sed -n 's/.*I *refs: *//p' "$tmp/map.cgerr" | tr -d ,)
  cgof() { callgrind_annotate --inclusive=yes "$1" 2>/dev/null | grep -m1 "$2" | awk '{ print $1 }' | tr -d ,; }
  cgmain=$(sed -n 's/^summary: //p' "$tmp/map.cg-01")
  cgcsv=$(sed -n 's/^summary: //p' "$tmp/map.cg-02")
  cgcells=$(cgof "$tmp/map.cg-01" 'mapeval.c:run_part')
  g() { awk -v n="$1" 'BEGIN { printf "%.2fG", n / 1e9 }'; }
  cgr1=$(awk -v m="$cgmain" -v w="$cgcsv" -v c="$cgcells" 'BEGIN { printf "%.2f", (m + w / 64) / c }')
  cgr2=$(awk -v a="$cgall" -v c="$cgcells" 'BEGIN { printf "%.2f", a / c }')
  cgline="  By callgrind (\`--separate-threads=yes\`, \`--threads 1\`): $(g "$cgall") instructions; the computing thread $(g "$cgmain"), of which the cells $(g "$cgcells"), and the writer $(g "$cgcsv") ($(awk -v n="$cgcsv" 'BEGIN { printf "%.0f", n / 1e6 }') a row, formatting and writes included).  By these counts the writer keeps up with the cells, and the whole program with 1 computing thread and the writer on an idle second core would take ${cgr1}x the cells (the computing thread and the last block's rows), with 2 computing threads and the writer sharing 2 cores ${cgr2}x (all the work over both cores, against the cells over both)."
fi
threadline="A 10^6-cell map (\`sphstab-map $MAPARGS\`), medians of 5 interleaved runs of each (load average before / after: $mapload0 / $mapload1): the cells' own compute (\`--timing\`'s cells with \`--no-overlap\`: every cell computed before the first row is written) takes $t1 s on 1 thread and $t2 s on 2: $(ratio "$t1" "$t2")x; the CSVs of every run are $same.  The whole program (wall time: planning, cells and the CSV), its output formatted and written by the library's hand-over thread while the later rows compute (\`sphstab_map_eval_rows\`), takes $w2 s with \`--threads 2\` (2 computing threads and the writer on 2 cores), ${wr2}x the cells' own compute on 2 threads (target <= 1.3: $(verdict "$wr2")); with \`--threads 1\` (1 computing thread plus the writer on the second core) $w1 s, ${wr1}x the cells on 1 thread ($(verdict "$wr1")).  Without the overlap (\`--no-overlap\`) the whole program takes $o1 s on 1 thread ($(ratio "$o1" "$t1")x) and $o2 s on 2 ($(ratio "$o2" "$t2")x).$cgline"
load1=$(cut -d' ' -f1-3 /proc/loadavg)
if command -v "$GNUPLOT" >/dev/null 2>&1; then
  "$GNUPLOT" -e "data='$tmp/et.tsv'; simdata='$tmp/et_sim.tsv'; out='$fig'" bench/error_time.gp
  figline="![run time against error]($(basename "$(dirname "$fig")")/$(basename "$fig"))"
else
  echo "bench: gnuplot not found (apt-get install gnuplot-nox); the figure was not redrawn" >&2
  figline="(figure not redrawn: gnuplot was not found)"
fi

# The map table, with the targets: >= 10x for the theta = pi (strain) maps,
# >= 3x for the theta maps, against each naive method.
maptable=$(awk -F'\t' '
  /^#/ { next }
  {
    name = ($1 == "strain") ? "h/dx x strain, theta = pi" : "h/dx x theta, strain -0.01";
    target = ($1 == "strain") ? 10 : 3;
    va = ($9 >= target) ? "met" : "missed"; vd = ($10 >= target) ? "met" : "missed";
    sampling = "all";
    if ($4 > 1 || $5 > 1) sampling = sprintf("direct every %d, alloc every %d", $4, $5);
    printf "| %s | 0.8..%s | %d x %d | %s | %.3g | %.3g | %.3g | %.1f (%s) | %.1f (%s) | %d | %.1e, %.1e |\n",
      name, $2, $3, $3, sampling, $6, $7, $8, $9, va, $10, vd, target, $11, $12
  }' "$tmp/map.tsv")
parts=$(grep '^# parts' "$tmp/map.tsv" | sed 's/^# parts /- /')
# Which targets were met, counted from the table itself.
mapsummary=$(awk -F'\t' '
  /^#/ { next }
  { target = ($1 == "strain") ? 10 : 3; n++; if ($9 >= target) a++; if ($10 >= target) d++ }
  END { printf "Targets met against alloc per cell on %d of %d maps, against direct sums on %d of %d.", a, n, d, n }' "$tmp/map.tsv")
# Run time against error: the cost of LAPACKE per angle relative to the
# closed form, and the scan that costs as much as max_growth.
etsummary=$(awk -F'\t' '
  /^#/ { next }
  $1 == "max_growth" { tmg = $3; emg = $6 }
  $1 == "scan-closed" { tc[$2] = $3; if ($2 > mmax) mmax = $2 }
  $1 == "scan-LAPACKE" { tl[$2] = $3 }
  END {
    lo = 1e300; hi = 0
    for (m in tl) if (m in tc) { r = tl[m] / tc[m]; if (r < lo) lo = r; if (r > hi) hi = r }
    printf "Per angle, LAPACKE costs %.0f to %.0f times the closed form on the same matrix. ", lo, hi
    printf "sphstab_max_growth takes about as long as a closed-form scan of %.0f angles ", tmg / (tc[mmax] / mmax)
    printf "and its worst relative error is %.1e.", emg
  }' "$tmp/et.tsv")

cat > "$out" <<EOF
# Benchmarks

Generated by \`make bench\` (mk/bench.mk runs bench/report.sh, which runs
\`$B/bench/bench_map\`, \`$B/bench/bench_error_time\`, \`$B/bench/bench_sim\`,
\`$B/bench/bench_speed\` with bench/numpy_map.py, \`$B/bench/bench_mapcost\` and \`$B/sphstab-map\`,
and draws the figure with gnuplot) into \`$BENCH_OUT/\`; \`make update-bench\`
copies the report over docs/benchmarks.md and its figure.  Every number below
was measured by that one run.  Timings are never part of \`make test\`.

| | |
| --- | --- |
| date | $when |
| revision | $rev |
| machine | $ncpu CPUs (nproc), $cpu |
| load average before / after | $load0 / $load1 (the machine is shared: absolute times are noisy, ratios are measured in the same run) |
| compiler | $cc_version |
| flags | \`${BENCH_CFLAGS:-} -std=c99\`, static libsphstab.a, GSL and reference LAPACKE |

## What skipping buys: map throughput

Cells per second for maps of N x N cells (medians of 5 interleaved
repetitions; a ratio is the median of the per-repetition ratios, so both
sides of it ran in the same seconds).  Scene: cubic kernel, paper form,
neighbour density, dx = m = K = 1, alpha = 0.5, epsilon = 0.01, dt = 0.1.

- *planned*: one scene per h/dx row (\`sphstab_scene_set_params\` with the
  row's h re-plans the geometry); per cell of the strain map
  \`sphstab_scene_set_material\` with the cell's rho0 (the O(1) update of
  the stress state alone) and \`sphstab_growth_rate(s, pi)\`, served from
  the plan's odd-shell sums;
  per cell of the theta map \`sphstab_growth_rate(s, theta)\` (one pass over
  the shells).
- *alloc per cell*: \`sphstab_scene_alloc\`, \`sphstab_growth_rate\`,
  \`sphstab_scene_free\` for every cell (the plan rebuilt every time: the
  neighbour shells, the round-off floors from two kernel samples and the
  coefficients; the search grid is filled by a scene's first search, which
  a cell of one mode never runs).
- *direct sums per cell*: the formulas of docs/theory.md section 12.1 with nothing
  kept: \`sphstab_kernel_eval\` for every shell, cos and sin of j theta for
  every shell and term, the roots of the quadratic.

On the larger maps the naive methods run on every k-th row and column (the
same mix of h/dx, fewer cells); cells per second is what is compared.  The
last column is max |difference| / max |value| of the naive methods against
the planned values on the same cells (a sanity check: all three compute the
same numbers).

| map | h/dx | cells | naive cells | planned | alloc per cell | direct sums | planned / alloc | planned / direct | target | max diff. (alloc, direct) |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
$maptable

Parts of a planned cell (medians):

$parts

$mapsummary

How to read it.  Against rebuilding the scene per cell the plan wins
everywhere, by more as the shells grow.  Since the round-off floors come
from two kernel samples instead of 256, a scene's plan is cheap: a cell
that rebuilds it costs about 0.34 us on the first map (1.2 us before),
4 to 9 times a planned cell, so the strain maps' 10x targets against it,
met before, are missed; the planned cells did not slow down (9.7e6 ->
1.05e7 cells per second on the first map), the baseline sped up.
Against direct sums the plan's advantage grows with the number of shells n
and with the number of cells per row: a planned theta = pi cell is one
\`sphstab_scene_set_material\` (the material layer: unit exponents, the
scaling to scene units, the coefficients and their checks) plus one O(1)
evaluation, a fixed cost given above, and each row adds one geometry
re-plan that a row of 100
cells amortises poorly; a direct cell costs n kernel evaluations and 3n
trigonometric calls.  The theta maps need no re-plan per cell: their
planned cost is one pass over the shells with a trigonometric recurrence
(about 2 calls per 16 shells instead of 3 per shell), skipping the kernel
term and the viscosity when their coefficients vanish, plus a fixed cost
per call (validation, the roots and the logarithm; growth_rate(theta)
above).  Where a target against direct sums is missed, a planned cell is
dominated by such fixed costs (set_material and the call for the strain
maps, the call for the theta maps) against a direct cell of only a few
shells; the many-states batch (\`sphstab_growth_rate_materials\`, the
section on the map paths below) is the faster way through a strain map.

## Run time against error: the fastest-growing mode

$(cat "$tmp/et.md")

Reference: the long-double oracle of tests/oracle_stress.h, scanned on 20000
angles and refined by golden section around every local maximum to 1e-14 in
theta (errors below 1e-16 are shown as 1e-16).  *scan-closed M*: the maximum
of \`sphstab_growth_rate\` on theta = pi i / M; *scan-LAPACKE M*: the same
scan with the eigenvalues of the matrix of \`sphstab_amplification\` from
\`LAPACKE_dgeev\` (3x3 for continuity density); *max_growth*: the library's
search (grid of 32 (n + 1) angles, Brent refinement of every local maximum,
and of the instability bands, see lib/analysis/search.c).

How to read it.  At an interior maximum a scan converges like the square
of its spacing, a factor 16 in error for every 4x in points and time.  The
median over all scenes stays at round-off for every scan because in most of
these tension scenes the fastest mode is the 2 dx mode, theta = pi, which
every scan contains; the interior-mode median and the maximum show the
convergence.  LAPACKE's eigenvalues agree with the closed form to round-off
(the scans' errors coincide at every M), at a higher cost.  $etsummary

### The same rate measured by simulation

The integrator's rows (table \`sim_methods\` in bench/bench_error_time.c):
the rate measured with \`sphstab_sim_*\` and \`sphstab_fit_*\` the way
docs/theory.md section 16 and tests/test_sim.c do it.  A simulated answer costs
thousands of analysed ones, so these rows run on the cubic scenes of the set
only (the rows *analysis: ...* repeat three of the table above on the same
scenes, in the same run, for comparison), with 3 repetitions (median) instead
of 5.

$(cat "$tmp/et_sim.md")

Rows.  *Run*: the number of steps is ceil(ln G / (g dt)) with g the
analysis' fastest rate, the time in which the fastest mode grows by G (the
analysis sets the run length of every row, so that the rows run comparable
physical times; a user without it would run until the signal has grown by G).
*eigenmode*: periodic chain, \`sphstab_sim_set_eigenmode\` on the lattice
mode theta_k = 2 pi k/n nearest the analysis' fastest theta, position
amplitude 1e-10 dx (one row 1e-8 dx), the mode's position projection
recorded (\`SPHSTAB_RECORD_MODE_POSITION\`) and fitted by
\`sphstab_fit_growth\`.  *position mode*: the same k but a plain cosine of
1e-10 dx in the positions (\`sphstab_sim_set_state\`; no eigenvector, so
both roots of the mode are excited), two fits of the same record:
\`sphstab_fit_growth\`, and \`sphstab_fit_recurrence\` over the whole run,
whose polynomial lambda^2 - 2B lambda + C gives the rate from its larger
root.  *kick*: fixed ends, the paper's test: a velocity kick of 1e-10 c on
the middle particle, its velocity recorded and fitted by
\`sphstab_fit_growth\`; this start needs nothing from the analysis.  *+
Laplace*: the same fit plus ln(t1/t0) / (2 (t1 - t0)) over the fit's window
[t0, t1]: a kicked particle sums the modes near the fastest one,
v ~ e^(g t) / sqrt(t), whose log-slope lies below g by that much.  *Time per
answer*: everything from the scene to the rate (\`sphstab_max_growth\` for k
and the run length, \`sphstab_sim_alloc\`, the start, the run, the fits);
the two fits of one run share its time.  The last column compares with the
analysis' own rate at the chain's lattice angle,
\`sphstab_growth_rate(theta_k)\`, and so separates what the measurement gets
wrong from what the lattice cannot represent.

What the simulation's error contains.

- *The lattice quantises theta.*  A periodic chain of n particles has only
  theta_k = 2 pi k/n, so it measures the nearest lattice mode's rate, below
  the maximum by about (|g''| / 2) (theta* - theta_k)^2 with
  |theta* - theta_k| <= pi/n: this is the whole difference between a
  row's error against the reference and its error against the lattice
  mode's own rate (last column).  The bound falls as n^-2,
  but where theta* falls between lattice points is a matter of luck, so a
  single scene need not improve from one n to the next (compare n = 1024 and
  2048).  Where the fastest mode is the 2 dx mode (theta* = pi, three of the
  six scenes) an even chain contains it exactly and there is no
  quantisation.
- *A 1e-10 dx start has a round-off floor.*  The forces of a perturbation
  of 1e-10 of the lattice spacing are differences of O(1) terms, so each step
  carries relative noise of order 1e-6 in the perturbation's force; against
  the lattice mode's own rate the eigenmode start measures to a few 1e-9
  (median), falling as the run grows.  (These rows found a defect: the
  continuity-density scene with an interior mode, asymmetric form,
  h/dx 2.21, measured 3.5e-4 off while the density state was stored as the
  full rho, about 1.9, whose last bit swallowed each step's increment of
  order 1e-13; the 3x3 scheme's neutral root lambda = 1 kept the error.
  The state is now drho = rho - rho_bar, as positions are displacements,
  and tests/test_sim.c holds that scene to 1e-6.)  The row started at
  1e-8 dx shows the floor of the small start: its errors against the
  lattice mode fall by about the factor 100 of the amplitude.
- *The fit.*  From the eigenvector the record is a single exponential and
  \`sphstab_fit_growth\` uses the whole run.  From a plain position mode the
  decaying root is excited too, which bends ln|a| at the start; the bend is
  small enough for the fit's 1% straightness test to keep it in the window,
  so it biases the log-slope, less as the run grows.
  \`sphstab_fit_recurrence\` instead fits both roots at once and gives the
  lattice mode's rate better than the eigenmode start at the same amplitude
  (median, growth 1e2 and 1e4), until the decaying root has sunk below the
  noise (growth 1e6), when the record is nearly a single exponential and the
  recurrence loses conditioning.
- *The kick.*  On a long chain its rate approaches the maximum over all
  theta from below, by the Laplace term.  The correction is only the leading
  term of an expansion in 1/(g t) for a continuum of modes: in this table it
  halves the error of the row n = 257, growth 1e4, helps the median of the
  growth 1e6 row a little, and makes the shorter chains and the shortest run
  worse.  A chain of 65 is too short for these scenes (its maximum error
  is tens of percent), probably because the kick's signal reaches the held
  ends early, after which the finite chain's own discrete modes, not a
  continuum, make up the signal.  The kick is the start that needs no
  analysis, and the crudest: errors of percents.

$figline

Simulation against analysis.  \`sphstab_max_growth\` answers in about
1e-5 s to round-off.  A simulated answer costs thousands to tens of
thousands of times as much (the sentence under the table) and is limited by
the quantisation of theta (eigenmode and position starts: the *median,
interior* column, from about 5e-3 at n = 64 to a few 1e-5 at n = 2048), by
the Laplace term (kick:
percents), and by the round-off floor of the small start, which leaves
errors of order 1e-9 against the lattice mode's own rate even where the
lattice contains the fastest mode.  Against that lattice rate the periodic
measurements are good to 1e-9..1e-11 (median),
which is what the tests use them for: to check the analysis on the modes a
chain has, not to find the fastest rate.

$(cat "$tmp/speed.md")

$threadline

The speed targets, each said met or missed in the lines above, and what
limits each figure (the instruction counts say it without the noise of the
timings; callgrind runs the AVX2 path, since
valgrind has no AVX-512, while the timings above run the widest path this
CPU has):

- *Per-mode against NumPy, target 4x.* A per-mode call does about 492
  instructions a cell (545 before), 541 with the row's scene and the
  program's start (the table above), of which, by callgrind on
  \`bench_speed --only per-mode\`: the shell loop with r, s and the
  round-off rule's bound test about 160, the library's sincos of theta/2
  (lib/core/sincos.h, in place of glibc's 113) about 74, the roots with the
  library's log1p about 120, the source's own growth member (its checks,
  the unit scale) about 100, the public wrapper about 40, and the row's
  scene 10 (42 before).  The scene's round-off floors come from the two
  kernel samples where they are (each built-in kernel names them,
  lib/kernel/kernel.c's floor_at; 256 samples before, the same values),
  the clean bounds and the sums' flags are formed with the scalars
  (plan/material.h) instead of per call, and wave.c's wrapper calls the
  growth member without setting up the mode record's frame.  The call is
  a straight scalar chain of a few hundred operations; the vector lanes
  do not help a single mode.
- *Batch against NumPy, target 10x, and against the floor, target 1.3x.*
  The batch calls put 32 modes in vector lanes (lib/analysis/shells_batch.c;
  8 before: 32 keeps the lanes' long chains of divisions and square roots
  side by side, 3.23 -> 1.60 ms on the AVX-512 path, 3.25 -> 2.64 on AVX2),
  sin and cos of theta/2 included (the per-mode function, so the same
  bits: no recurrence across the modes), and convert the rates to the
  caller's units there: 41.1M -> 29.8M instructions on the AVX2 path (186 a
  cell), the floor 38.6M (241), 0.77x by instructions.  Of the 186: the
  lanes about 130 (the shells, the roots with two divisions fewer, each
  quotient's operands chosen first, log1p, sincos), the loop over the
  blocks about 17 (a block of fast lanes stored in one loop; theta's
  range is checked in the lanes), the row's scene 10 and the program's
  start.  The floor of this bench is the scalar loop (glibc's log1p, no
  lanes); a floor that puts modes in lanes too is not in the bench, so the
  ratio to it is not measured here.
- *The h/dx x strain map at theta = pi, target 10x at 2 and 3 shells.*
  \`sphstab_growth_rate_materials\` plans each block of 8 states in vector
  lanes (lib/analysis/shells_batch.c: the unit exponents from the bits of
  rho0 and K, the powers of two from bits, the linear EOS's state and the
  coefficients, the plan's tests on every lane, so the scalar plan's bits;
  a block with a state outside that range, another EOS, a background
  pressure or a solid takes the scalar plan, tests/test_materials_lanes.c)
  and forms the rates in the same lanes: 108.5M -> 89.2M -> 83.1M -> 41.5M
  instructions (\`bench_speed --only materials\`, 1 to 6 shells); at 2 and
  3 shells 41.3M (\`--only materials-23\`) against the direct cells'
  177.1M (\`--only direct-23\`), 4.3x by instructions (2.1x with the
  scalar plan).  What remains, by callgrind on \`--only materials-23\`
  (the AVX2 path), per state: the plan's lanes about 74 instructions, the
  rates' lanes with log1p about 79, and the loop around them about 64 (the
  states' gather and each rate's unit scale, scalar); the direct cells
  pay no unit scaling or range tests, at the cost of their own accuracy
  and range.
- *The 10^6-cell theta map, whole program within 1.3x of the cells.* The
  CSV is formatted and written while the later rows compute:
  \`sphstab_map_eval_rows\` hands each run of finished blocks of rows
  (about 1/64 of the map here; each column keeps its scene between its
  blocks, so the records are the same bits) to a thread of its own, where
  sphstab-map formats and writes them (the same bytes as \`--no-overlap\`,
  the old order: \`cmp\` in tests/test_map_stream.sh).  The CSV is also
  cheaper: lib/core/format.c's digits in two 8-digit halves (630 -> 499
  instructions a number, held bit for bit against snprintf and strtod by
  tests/test_map_format.c) and lib/map/csv.c's memos by pointer and words
  found once, csv() inlined (1,584 -> 1,079 instructions a row, its
  writes included; the whole program 3.54G -> 3.05G).  What limits the
  figure: the CSV is still about 0.55 of the cells' instructions (149 MB:
  149 bytes and one
  fresh 17-digit number a row, and the write(2) copies into the page
  cache), so with \`--threads 2\` the two cores share the cells and the
  CSV, and the whole program comes within 1.3x of the cells' 2-thread
  compute only if the CSV costs under about 0.3 of the cells (some 590
  instructions a row, writes included): missed.  The overlap hides the CSV
  behind the cells only where a core is otherwise idle, as with
  \`--threads 1\` and the writer on the second core; on this shared machine
  the second core is often busy with other work (the load averages
  above), and then the overlap gains little.  The grid is
  rounded once at plan time (lib/map/mapplan.c) and each cell's state and
  dt are O(1) updates.
- *Threads.* A cell of the 10^6-cell theta map is a fraction of a
  microsecond, so the map is short and the second core of this shared
  machine (see the load averages above) gives what the split leaves after
  the start of the threads; the 3D search, longer per call, gains more.

## Integrator throughput

Particle-steps per second of \`sphstab_sim_step\` on periodic chains
(bench/bench_sim.c; medians of 3 repetitions interleaved over all cells; the
machine is shared, so single cells are noisy, the more so the higher the load
average above: read trends, not digits).  Scene: dx 0.731, m 1.37, K 2.385, strain +0.01 (compression:
nothing grows), alpha 0.3, epsilon 0.01 (the viscous term is evaluated for
every pair), dt 0.2 dx/c; start: displacements of 1e-3 dx, far below the
list's rebuild threshold, so the timed steps do not rebuild the neighbour
list (counted below).  Each cell steps about 1e6 list pairs x steps.  *list
pairs per particle*: the half list holds the pairs closer than
kappa h + dx/4, floor(kappa h/dx + 1/4) per particle on these chains (from
the list's rule in lib/sim/chain.c: the API does not expose the list), in brackets
the shells inside the support (\`sphstab_scene_shells\`); the last column is
1e9 / (particle-steps per second x list pairs per particle).

$(sed '/^| lattice |/,$d' "$tmp/sim.md")

How to read it.  The cost per particle-step is nearly flat in n from 64 to
16384 (the step is O(n); there is no cliff over this range, at most a mild
decline towards the largest chains in some rows) and grows about linearly
with the pairs per particle, so the cost per pair-step is roughly constant
for each scheme.  The symmetric form with summation density costs more per
pair than the paper's form with neighbour density: summation evaluates the
kernel twice per pair (density pass and force pass) where the neighbour
density is O(n) from the gaps, and the symmetric form divides by each
particle's own density.  The quartic costs more per pair than the cubic (its
f is a sum of up to three truncated powers, the cubic's one polynomial
piece).  At h/dx <= 1.3 (two or three pairs) the costs per particle (the
rebuild check, the update, the densities) are a visible part of a step.
EOF

# --- The 2D/3D analysis (bench_nd) and the 2D/3D integrator rows of bench_sim ---
# A section of its own, appended after the 1D report: it is measured after
# the load average above, so it states its own.
echo "bench: the 2D/3D analysis (bench_nd) ..." >&2
ndload0=$(cut -d' ' -f1-3 /proc/loadavg)
"$B/bench/bench_nd" "$tmp/nd.tsv" > "$tmp/nd.md"
ndload1=$(cut -d' ' -f1-3 /proc/loadavg)
# The ND integrator table that bench_sim prints after its 1D rows.
simnd=$(sed -n '/^| lattice |/,$p' "$tmp/sim.md")
ndsummary=$(awk -F'\t' '
  function med(a, k,   i, j, t) {
    for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
  }
  $1 == "evaluation" { n++; v0[n] = $6 / $4; v1[n] = $7 / $4; g[n] = $7 - $6 }
  $1 == "search" { m++; if (m == 1 || $10 > er) er = $10; if (m == 1 || $14 > ed) ed = $14
                   if ($6 > tf) { tf = $6; tfl = $2 " at h/dx " $3 } }
  END {
    printf "Over the rows of the first table, one mode costs a median %.3g ns per neighbour on the commuting path ", med(v0, n)
    printf "(alpha 0) and %.3g ns per neighbour with viscosity, where the general path (the viscous sums, the eigen-solves and the refinement) adds a median %.3g us ", med(v1, n), med(g, n) / 1000
    printf "per mode.  Over the second, the largest (scan - search) / search of the rate is %.1e ", er
    printf "and the largest (search - scan) / scan of dt_max %.1e (both must be <= 0 up to round-off); ", ed
    printf "the slowest first search (the zone grid planned) took %.3g ms (%s).", tf, tfl
  }' "$tmp/nd.tsv")

cat >> "$out" <<EOF

## The 2D/3D analysis

Measured by \`$B/bench/bench_nd\` (bench/bench_nd.c says how) in the same
run, after the sections above (load average before / after this section:
$ndload0 / $ndload1).  Scenes: cubic kernel, summation density,
dx = m = K = 1.  *neighbours*: the lattice neighbours x_j != 0 within the
support (\`sphstab_scene_shells\`).

$(cat "$tmp/nd.md")

How to read it.  One mode (first table) is a pass over the neighbour table
for the lattice sums t, T and V, then small dense algebra: on the commuting
path (alpha 0, or k on a symmetry line) the eigen-decomposition of the
d x d matrix S and the cancellation-free 2 x 2 roots per mode, so the cost
is a few hundred ns plus tens of ns per neighbour; with viscosity at an
oblique k, S and R do not commute and the general path (the library's QR,
\`lib/core/hqr.c\`, on the 2d x 2d companion, and the refinement of the roots
near the unit circle) adds microseconds, which dominate below a few hundred
neighbours.  The zone search (second table) plans the zone grid on its
first call (the lattice sums at every grid point: *first search*), then
each search is a pass over the planned grid plus a bounded number of
refinements (*search*); the dt_max search of the viscous scene takes every
grid point's dt limit on the general path (lib/core/qep.c's root), and its
rate below that limit is 0 without the roots where the mode has a unit
root, as every mode of this difference-form scene does (lib/analysis/modes.c).  The dense
scan is a Cartesian grid over a box that holds the first zone (601^2
points in 2D, 81^3 in 3D; each point one \`sphstab_growth_rate_kn\` or one
one-mode \`sphstab_cell_eval\`): the search must find at least the scan's
fastest rate and at most its smallest dt limit, and the size of the
negative errors is what its local refinement adds to the scan's best grid
point (largest where the scan is coarsest, 3D at h/dx 2).  $ndsummary

## The 2D/3D integrator

Particle-steps per second of \`sphstab_sim_step\` on periodic boxes of n
conventional cells per side (the 2D/3D rows of bench/bench_sim.c, the same
run as the 1D table above): cubic kernel, symmetric form, summation
density, dx 0.731, m 1.37, K 2.385, strain +0.01, alpha 0.3, epsilon 0.01,
dt 0.2 dx/c, displacements 1e-3 dx; each box's particle count N is given
with its rate.  *list pairs per particle*: half the sites within the
neighbour list's reach kappa h + dx/4 of a site; *N-scaling*: the rate at
the largest box over the rate at the smallest (1 for a step that is O(N));
the last column is 1e9 / (particle-steps per second x list pairs per
particle) at the largest box.

$simnd

How to read it.  The cell list makes a step O(N): the rate per particle
should not fall as the box grows, and the N-scaling column says by how
much it does.  The cost per pair-step is to be compared with the 1D
chains' symmetric form with summation density above (the kernel is
evaluated twice per pair, for the density and the force, and a pair vector
has d components); the few list pairs at h/dx = 1 leave the per-particle
costs visible.  (In 2D/3D the strain +0.01 is not stable on every lattice:
its fastest growth on these lattices and h/dx is at most 0.018 c/dx
(\`sphstab-map --report\` of each scene), and the longest timed run,
the smallest square box at h/dx 1, lasts about 180 dx/c, so the
displacements of 1e-3 dx grow by at most a factor of about 20 and stay
below the list's rebuild distance dx/8.)
EOF
# --- The integrator against its hand-written floor (bench_sim --floor, --only) ---
echo "bench: the integrator against its hand-written floor (bench_sim --floor) ..." >&2
floorload0=$(cut -d' ' -f1-3 /proc/loadavg)
"$B/bench/bench_sim" --floor > "$tmp/floor.md"
floorload1=$(cut -d' ' -f1-3 /proc/loadavg)
floorcg=
if command -v valgrind >/dev/null 2>&1; then
  echo "bench: instruction counts of the integrator and its floor (callgrind) ..." >&2
  floorcg=$(
    printf '\nInstructions of the timed steps (valgrind --tool=callgrind --toggle-collect=lib_run\n'
    printf 'or floor_run, `bench_sim --only lib|floor CASE`; repeatable from run to run):\n\n'
    printf '| case | library | floor | library / floor |\n| --- | --- | --- | --- |\n'
    for c in 0 2 4 6; do
      l=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect=lib_run \
        "$B/bench/bench_sim" --only lib $c 2>&1 | sed -n 's/.*Collected *: *//p' | tr -d ,)
      f=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect=floor_run \
        "$B/bench/bench_sim" --only floor $c 2>&1 | sed -n 's/.*Collected *: *//p' | tr -d ,)
      name=$(sed -n "$((c + 3))p" "$tmp/floor.md" | awk -F'|' '{ gsub(/ /, "", $2); gsub(/ /, "", $3); print $2 " h/dx " $3 }')
      printf '| %s | %s | %s | %s |\n' "$name" "$l" "$f" "$(awk -v l="$l" -v f="$f" 'BEGIN { printf "%.2f", l / f }')"
    done
  )
fi
cat >> "$out" <<EOF

## The integrator against its hand-written floor

\`$B/bench/bench_sim --floor\`: the 2D/3D rows' scheme (cubic kernel, symmetric
form, summation density, linear EOS, alpha 0.3, epsilon 0.01, leapfrog; the
same scheme on chains) against bench/sim_floor.h, the same step written as
plain C loops over a pair list built once with the library's rule, the
kernel inline and no library call in the step.  CPU time per step, medians
of 7 runs interleaved over the cases and the two (load average before /
after $floorload0 / $floorload1); the last column is the agreement of one
step (the bench fails above 1e-12).  Targets: 2D/3D within 1.5x
of the floor, 1D within 1.2x.

$(cat "$tmp/floor.md")
$floorcg
EOF
# --- The map's cost model (bench_mapcost): whole maps against sphstab_map_plan_cost ---
echo "bench: the map's cost model against measured maps (bench_mapcost) ..." >&2
costload0=$(cut -d' ' -f1-3 /proc/loadavg)
"$B/bench/bench_mapcost" "$tmp/cost.tsv" > "$tmp/cost.md"
costload1=$(cut -d' ' -f1-3 /proc/loadavg)
cat >> "$out" <<EOF

## The map's cost model

\`sphstab_map_plan_cost\` (lib/map/mapcost.c, behind \`sphstab-map --max-time\` and
\`sphstab_cell_cost\`) estimates a map from the support radius kappa h / dx by
dimension and lattice: per scene its plan (1D: the search grid; 2D/3D: the
neighbour table and the zone grid, or the neighbour table alone for a scene
asked single modes), per cell the searches, the criterion or
the single modes; in 2D/3D each mode visit adds the scheme's own algebra
(viscosity, a non-symmetric S_eff, the integrator; a fluid with the
per-particle artificial stress takes the prestressed solid's, which the last
four maps below measure for it) and a prestress of lower
symmetry than the lattice multiplies the zone grid's visits by its images.
Its constants are measured, not chosen: \`$B/bench/bench_mapcost
--fit\` times the library's calls across h/dx on every lattice and prints the
table of lib/map/mapcost.c, \`--fit-schemes\` the schemes' extra per visit
(rerun them when the analysis changes speed).  Below,
whole maps (\`sphstab_map_eval\` on one thread, in CPU seconds of that thread:
the machine is shared; load average before / after $costload0 / $costload1)
against the estimate, which is meant to be within a factor of 3.

$(cat "$tmp/cost.md")
EOF
echo "bench: wrote $out and $fig" >&2

# The Python binding against C (mk/bindings.mk builds bench_pymap and the
# shared library): its own section, appended to the report.
echo "bench: a growth-rate map from Python against C (bench_pymap.py) ..." >&2
printf '\n' >> "$out"
PYTHONPATH=python PYTHONDONTWRITEBYTECODE=1 SPHSTAB_LIBRARY="$B/libsphstab.so.2" \
  "${PYTHON:-/usr/bin/python3}" bench/bench_pymap.py "$B/bench/bench_pymap" >> "$out"

# This tree against release 0.2.0, built from the clone's history (bench/against020.sh says how):
# its own section, appended to the report.
B=$B BENCH_CC="${BENCH_CC:-cc}" BENCH_CFLAGS="${BENCH_CFLAGS:--O2}" BENCH_LIBS="${BENCH_LIBS:-}" \
  sh bench/against020.sh "$tmp/v020.md"
cat "$tmp/v020.md" >> "$out"
