#!/bin/sh
# test_map_cli.sh: sphstab-map answers the user's question: the verdict at the chosen dt, names, messages, axes, legends, write errors and the work limit.
#
# Each check runs the program and looks at what a user sees; the numbers
# behind the output are checked against the library and closed forms by
# tests/test_map_csv.c and tests/test_map_report.c.
set -u
B=${B:-build}
M=$B/sphstab-map
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

pass() { echo "PASS: $*"; }
fail() { echo "FAIL: $*"; }

# 1. The regression of --cfl 5: the paper's scheme at h = 1.2 dx in 2%
# compression is stable with c dt_max / h = 1.76 < 5; at c dt/h = 5 the
# terminal map and the CSV say "unstable at this time step", at 0.1 stable.
one="--hdx 1.2:1.2 --cols 1 --strain 0.02:0.02 --rows 1"
"$M" $one --cfl 5 --format csv | tail -1 > "$tmp/c5"
"$M" $one --cfl 0.1 --format csv | tail -1 > "$tmp/c01"
"$M" $one --cfl 5 --color never > "$tmp/t5"
"$M" $one --cfl 0.1 --color never > "$tmp/t01"
dtmax=$(cut -d, -f16 "$tmp/c5")
if awk -v d="$dtmax" 'BEGIN { exit !(d + 0 > 0 && d + 0 < 5) }' &&
   [ "$(cut -d, -f12,17 "$tmp/c5")" = "unstable-dt,stable" ] &&
   [ "$(cut -d, -f12,17 "$tmp/c01")" = "stable,stable" ] &&
   grep -q '^ +0.02 |t$' "$tmp/t5" && grep -q 't  unstable at this time step' "$tmp/t5" &&
   grep -q '^ +0.02 |\.$' "$tmp/t01"; then
  pass "--cfl 5 above c dt_max / h = $dtmax: 't', 'unstable at this time step' and CSV 'unstable-dt'; --cfl 0.1 stable"
else
  fail "--cfl 5: CSV '$(cat "$tmp/c5")', map row '$(grep '|' "$tmp/t5")'"
fi

# 2. Write errors: every output to a full device is an error (exit 1, a
# message), never a silent success.
bad=0
for args in "--help" "--list-kernels" "" "--format csv" "--format matrix" "--report" "--show dtmax"; do
  if "$M" $args > /dev/full 2> "$tmp/err"; then
    echo "  sphstab-map $args > /dev/full exited 0"
    bad=$((bad + 1))
  elif ! grep -q "write error" "$tmp/err"; then
    echo "  sphstab-map $args > /dev/full: message '$(cat "$tmp/err")'"
    bad=$((bad + 1))
  fi
done
if [ "$bad" -eq 0 ] && "$M" --help > /dev/null; then
  pass "--help, --list-kernels, the maps and --report to /dev/full fail with 'write error'; --help to /dev/null exits 0"
else
  fail "$bad outputs to /dev/full not reported as errors"
fi

# 3. Names in any case; a near miss named in the error.
"$M" --kernel cubic --form symmetric --format csv --cols 3 --rows 2 > "$tmp/lower"
"$M" --kernel CUBIC --form Symmetric --format csv --cols 3 --rows 2 > "$tmp/upper"
"$M" --kernel cubci > /dev/null 2> "$tmp/e1"
"$M" --kernel wendland > /dev/null 2> "$tmp/e2"
"$M" --density sumation > /dev/null 2> "$tmp/e3"
"$M" --kernel xyzzy > /dev/null 2> "$tmp/e4"
if cmp -s "$tmp/lower" "$tmp/upper" && grep -q "did you mean 'cubic'?" "$tmp/e1" &&
   grep -q "'wendland-c2' or 'wendland-c4' or 'wendland-c6'" "$tmp/e2" &&
   grep -q "did you mean 'summation'" "$tmp/e3" && ! grep -q "did you mean" "$tmp/e4" &&
   grep -q -- "--list-kernels" "$tmp/e4"; then
  pass "names are case-insensitive; cubci, wendland, sumation get suggestions, xyzzy none"
else
  fail "names: $(cat "$tmp/e1" "$tmp/e2" "$tmp/e3" "$tmp/e4")"
fi

# 4. --list-kernels: one line per kernel with its support as documented in
# sphstab/kernel.h (cubic 2, quartic 2.5, quintic 3, Wendland 2, Gaussian 3,
# quadratic 2) and a description, then the gaussian-C form (two lines).
"$M" --list-kernels > "$tmp/kernels"
want="cubic 2
quartic 2.5
quintic 3
wendland-c2 2
wendland-c4 2
wendland-c6 2
gaussian 3
quadratic 2
gaussian-C C"
got=$(awk '$2 == "support" && $4 == "h:" && NF > 5 { print $1, $3 }' "$tmp/kernels")
if [ "$got" = "$want" ] && [ "$(wc -l < "$tmp/kernels")" -eq 10 ] && grep -q 'C in \[1, 26\]' "$tmp/kernels"; then
  pass "--list-kernels: 8 kernels, each with its support and a description, and gaussian-C with C in [1, 26]"
else
  fail "--list-kernels: $(cat "$tmp/kernels")"
fi

# 5. The library names the offending field; the program names its option
# and, for h/dx, the limit 4097 / kappa.
"$M" --hdx 1:3000 > "$tmp/out" 2> "$tmp/e1"
"$M" --kernel quintic --hdx 1000:1400 --cols 2 > /dev/null 2> "$tmp/e2"
"$M" --dim 2 --density neighbour > /dev/null 2> "$tmp/e3"
"$M" --map theta --show criterion > /dev/null 2> "$tmp/e5"
if [ ! -s "$tmp/out" ] && grep -q "^sphstab-map: --hdx: h: .*below 2048.5 (the scene of kernel cubic at h/dx = [0-9.]*, strain = -0.1 cannot be analysed)\$" "$tmp/e1" &&
   grep -q "kernel quintic accepts h/dx below 1365.66" "$tmp/e2" &&
   grep -q "^sphstab-map: --density: density: .*1D only.* (the scene of kernel cubic at h/dx = 0.8, strain = -0.1 cannot be analysed)\$" "$tmp/e3" &&
   grep -q "^sphstab-map: --show criterion: means nothing on --map theta" "$tmp/e5"; then
  pass "errors lead with the option, the library's field and its reason, then the scene: --hdx with its limit, --density neighbour in 2D; --map theta --show criterion refused"
else
  fail "messages: $(cat "$tmp/e1" "$tmp/e2" "$tmp/e3" "$tmp/e5")"
fi

# 5b. The defaults follow --dim (the density: summation in 2D/3D, as the
# lattice: square, simple cubic), so --dim 2 and --dim 3 --lattice fcc run
# with nothing else; a lattice of another dimension is an option error
# (status 2, nothing on stdout) that says which lattices fit.
ok=1
"$M" --dim 2 --cols 8 --rows 4 > "$tmp/d2" 2> "$tmp/d2e" || { ok=0; echo "--dim 2: status $? $(cat "$tmp/d2e")"; }
grep -q "^form paper, density summation," "$tmp/d2" || { ok=0; echo "--dim 2 header: $(sed -n 4p "$tmp/d2")"; }
"$M" --dim 3 --lattice fcc --report > "$tmp/d3" 2> "$tmp/d3e" || { ok=0; echo "--dim 3 --lattice fcc --report: $(cat "$tmp/d3e")"; }
grep -q "^density: summation\$" "$tmp/d3" && grep -q "^lattice: fcc\$" "$tmp/d3" || { ok=0; echo "fcc report: $(sed -n 1,6p "$tmp/d3")"; }
"$M" --report | grep -q "^density: neighbour\$" || { ok=0; echo "the 1D report's density is not neighbour"; }
for c in "fcc 2 is a 3D lattice; in 2D use square or hexagonal" "square 1 is a 2D lattice; in 1D use chain" \
         "chain 3 is the 1D chain; in 3D use cubic, bcc or fcc" "hexagonal 3 is a 2D lattice; in 3D use cubic, bcc or fcc"; do
  set -- $c
  l=$1 d=$2
  shift 2
  if [ "$d" = 1 ]; then args="--lattice $l" dflt=" (the default)"; else args="--dim $d --lattice $l" dflt=""; fi
  "$M" $args > "$tmp/lo" 2> "$tmp/le"
  st=$?
  if [ $st != 2 ] || [ -s "$tmp/lo" ] || [ "$(sed -n 1p "$tmp/le")" != "sphstab-map: --lattice $l with --dim $d$dflt: $*" ]; then
    ok=0
    echo "$args: status $st, $(cat "$tmp/le")"
  fi
done
if [ $ok = 1 ]; then
  pass "--dim 2 and --dim 3 --lattice fcc run with the defaults (summation density in 2D/3D, neighbour in 1D); a lattice of another dimension is status 2 naming the lattices that fit"
else
  fail "defaults that follow --dim"
fi

# 6. No neighbour within the support (cubic: 2 h < dx, h/dx < 0.5; at 0.5
# the neighbour on the edge counts): a warning, and none otherwise.
"$M" --hdx 0.3:0.6 --cols 4 > /dev/null 2> "$tmp/w1"
"$M" > /dev/null 2> "$tmp/w2"
if grep -q "warning: 42 of 84 cells (h/dx up to 0.4) have no neighbour" "$tmp/w1" && [ ! -s "$tmp/w2" ]; then
  pass "a warning names the cells without a neighbour in the support (h/dx 0.3, 0.4 of the cubic); none for the default map"
else
  fail "no-neighbour warning: '$(cat "$tmp/w1")' / '$(cat "$tmp/w2")'"
fi

# 7. The work estimate: a map estimated beyond --max-time is refused before
# it starts, with the estimate and the option to pass; nothing on stdout.
"$M" --hdx 1000:2000 --cols 400 > "$tmp/out" 2> "$tmp/e1"
rc=$?
"$M" --max-time 1e-6 > /dev/null 2> "$tmp/e2"
rc2=$?
if [ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q "would take about .* by the library's estimate" "$tmp/e1" &&
   grep -q -- "--max-time 60 s" "$tmp/e1" && grep -q "Pass --max-time [0-9]* or more" "$tmp/e1" &&
   [ "$rc2" -eq 2 ] && "$M" --max-time 1 > /dev/null; then
  pass "maps estimated beyond --max-time are refused with the estimate (h/dx 1000-2000: $(grep -o 'about [^(]*' "$tmp/e1"))"
else
  fail "work estimate: rc $rc, $rc2: $(cat "$tmp/e1" "$tmp/e2")"
fi

# 8. Axis labels name grid values: strain steps of 0.025 are labelled
# 0.025 (not 0.03), zero has no sign; h/dx ticks only where a column is (a
# 7-column grid from 0.9 to 2.3 has no column at 1, 1.5 or 2: its ends are
# labelled instead).
"$M" --strain -0.05:0.05 --rows 5 --color never > "$tmp/a1"
"$M" --hdx 0.9:2.3 --cols 7 --color never > "$tmp/a2"
labels=$(awk -F'|' 'NF == 2 { gsub(/ /, "", $1); printf "%s ", $1 }' "$tmp/a1")
xlab=$(grep 'h/dx$' "$tmp/a2" | tr -s ' ')
if [ "$labels" = "+0.050 +0.025 0.000 -0.025 -0.050 " ] && [ "$xlab" = " 0.9 2.3 h/dx" ]; then
  pass "axis labels are grid values: strain $labels; h/dx '$xlab'"
else
  fail "axis labels: rows '$labels', x '$xlab'"
fi

# 9. Legends say what the digits mean on the map shown: the digit of the
# largest value is the largest digit in the map.
ok=0
for show in dtmax growth; do
  for args in "" "--cfl 5" "--alpha 1 --epsilon 0.01" "--kernel quintic --hdx 1:2"; do
    "$M" --show $show $args --color never > "$tmp/l"
    top=$(awk -F'|' 'NF == 2 { n = split($2, c, ""); for (i = 1; i <= n; i++) if (c[i] ~ /[0-9]/ && c[i] > m) m = c[i] } END { print m + 0 }' "$tmp/l")
    leg=$(sed -n 's/.*the largest is .*(digit \([0-9]\)).*/\1/p; s/.*(digit \([0-9]\))$/\1/p' "$tmp/l" | head -1)
    if [ "$top" = "$leg" ]; then ok=$((ok + 1)); else echo "  --show $show $args: largest digit $top, legend '$leg'"; fi
  done
done
if [ "$ok" -eq 8 ]; then
  pass "the dt_max and growth legends name the digit of the largest value, the largest digit on the map (8 maps)"
else
  fail "legend digits: $ok of 8"
fi

# 10. CSV numbers in their shortest exact form: 0.1, not 0.10000000000000001.
"$M" --format csv --cols 2 --rows 1 --strain -0.1:-0.1 | sed -n 2p > "$tmp/row"
if [ "$(cut -d, -f6-10 "$tmp/row")" = "0,0,0.1,0.8,-0.1" ] && ! grep -q '0000000000000' "$tmp/row"; then
  pass "CSV numbers in shortest form: $(cut -d, -f6-10 "$tmp/row")"
else
  fail "CSV numbers: $(cat "$tmp/row")"
fi

# 11. --report: the one-scene view says the same as the map of that scene.
"$M" --report --hdx 1.2 --at-strain 0.02 --cfl 5 > "$tmp/r5"
"$M" --report --hdx 1.2 --stress -0.02 --sound-speed 1 --at-theta 0.25,0.5,1 > "$tmp/rs"
v=$(awk -F': ' '$1 == "verdict" { split($2, a, " "); print a[1] }' "$tmp/r5")
d=$(awk -F': ' '$1 == "dt_max_cfl" { split($2, a, " "); print a[1] }' "$tmp/r5")
modes=$(grep -c '^mode_theta_over_pi: ' "$tmp/rs")
if [ "$v" = unstable-dt ] && [ "$d" = "$dtmax" ] && [ "$modes" -eq 3 ] &&
   grep -q '^mode_amplification_row_2: ' "$tmp/rs" && grep -q '^long_wave_speed: ' "$tmp/rs" &&
   grep -q '^given_stress: -0.02 ' "$tmp/rs"; then
  pass "--report: unstable-dt at c dt/h = 5 with the map's dt_max $d; three modes at --at-theta"
else
  fail "--report: verdict '$v', dt_max_cfl '$d' (map $dtmax), $modes modes"
fi

# 12. --kernel gaussian-C, the Gaussian truncated at C h
# (sphstab_kernel_gaussian_alloc).  The 3h truncation's instability in
# compression is an artefact (docs/theory.md section 15, guide question 3):
# at h/dx 2.5 and strain +0.01 the table's gaussian is unstable and
# gaussian-8 stable; in tension (-0.01) gaussian-8 is unstable.  The
# independent check is tools/figdata, which builds exp(-q^2) truncated at C h
# as a user kernel (sphstab_kernel_alloc, not gaussian_alloc) and prints the
# paper scheme's verdict on the same grid point.
one="--hdx 2.5 --cols 1 --rows 1 --format csv"
v() { "$M" --kernel "$1" $one --strain "$2:$2" | awk -F, 'NR == 2 { print $3, $12 }'; }
fd() { "$B/tools/figdata" gaussian "$1" "$2" | awk '$1 == "2.50" { print $4 }'; }
got="$(v gaussian-8 0.01) / $(v gaussian 0.01) / $(v gaussian-8 -0.01)"
ind="$(fd 8 0.01) / $(fd 3 0.01) / $(fd 8 -0.01)"
if [ "$got" = "gaussian-8 stable / gaussian unstable / gaussian-8 unstable" ] &&
   [ "$ind" = "stable / unstable / unstable" ]; then
  pass "h/dx 2.5: gaussian-8 stable at strain +0.01 (gaussian, cut at 3h, unstable), unstable at -0.01; figdata's user kernels agree"
else
  fail "gaussian-8 at h/dx 2.5: map '$got', figdata '$ind'"
fi
# Plain gaussian is the table's kernel, unchanged (name, support 3 h), and
# gaussian-3 gives the same cells bit for bit (the library's promise for
# cutoff 3) under another name; names in any case; the last --kernel counts.
grid="--cols 12 --rows 5 --format csv"
"$M" --kernel gaussian $grid > "$tmp/g"
"$M" --kernel Gaussian-3 $grid > "$tmp/g3"
"$M" --kernel gaussian-8 $grid > "$tmp/g8"
"$M" --kernel GAUSSIAN-8.0 $grid > "$tmp/g8u"
"$M" --kernel cubic --kernel gaussian-8 $grid > "$tmp/g8l"
"$M" --report --kernel gaussian --hdx 2.5 > "$tmp/rg"
"$M" --report --kernel gaussian-4.5 --hdx 2.5 > "$tmp/rg45"
names=$(awk -F, 'FNR > 1 { print $3 }' "$tmp/g" "$tmp/g3" "$tmp/g8" | sort | uniq -c | awk '{ s = s (NR > 1 ? " " : "") $1 " " $2 } END { print s }')
if [ "$(cut -d, -f1-2,4- "$tmp/g")" = "$(cut -d, -f1-2,4- "$tmp/g3")" ] &&
   [ "$names" = "60 gaussian 60 gaussian-3 60 gaussian-8" ] &&
   ! cmp -s "$tmp/g" "$tmp/g8" && cmp -s "$tmp/g8" "$tmp/g8u" && cmp -s "$tmp/g8" "$tmp/g8l" &&
   grep -q '^kernel: gaussian (support 3 h)$' "$tmp/rg" && grep -q '^kernel: gaussian-4.5 (support 4.5 h)$' "$tmp/rg45"; then
  pass "plain gaussian unchanged (support 3 h), gaussian-3 the same cells under its own name; GAUSSIAN-8.0 = gaussian-8; --report names gaussian-4.5"
else
  fail "gaussian names: '$names'; $(head -3 "$tmp/rg" | tail -1) / $(grep '^kernel' "$tmp/rg45")"
fi
# A bad C is refused (exit 2, nothing on stdout) with a message naming the
# option and the range; a near miss is named; --map kernel keeps its table.
bad=0
for k in gaussian-0 gaussian-x gaussian-nan gaussian-inf gaussian-27 gaussian- "gaussian- 8" gaussian-8x; do
  "$M" --kernel "$k" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ "$rc" -ne 2 ] || [ -s "$tmp/out" ] ||
     ! grep -q "^sphstab-map: --kernel '$k': gaussian-C, .*finite number C in \[1, 26\]" "$tmp/err"; then
    echo "  --kernel '$k': rc $rc, '$(cat "$tmp/err")'"
    bad=$((bad + 1))
  fi
done
"$M" --kernel gausian-8 > /dev/null 2> "$tmp/e1"
"$M" --kernel gaussian-8 --map kernel > /dev/null 2> "$tmp/e2"
if [ "$bad" -eq 0 ] && grep -q "did you mean 'gaussian-8'?" "$tmp/e1" &&
   grep -q -- "--kernel: does not apply to --map kernel" "$tmp/e2"; then
  pass "gaussian-0, -x, -nan, -inf, -27, empty, ' 8', -8x refused naming --kernel and [1, 26]; gausian-8 gets 'gaussian-8'; not with --map kernel"
else
  fail "bad gaussian-C: $bad not refused properly; '$(cat "$tmp/e1" "$tmp/e2")'"
fi

# 15. The grid is the decimals the ranges ask for: the default map's h/dx
# and strain columns (0.8:3 in steps of 0.05, -0.1:0.1 in steps of 0.01)
# have no value longer than 5 characters (1.2999999999999998 and
# -0.010000000000000002 before; python/tests/test_map.py compares the
# Python grid with these columns cell for cell).
"$M" --format csv | awk -F, 'NR > 1 && (length($9) > 5 || length($10) > 5) { n++; if (n == 1) w = $9 " " $10 }
  END { print n + 0, w }' > "$tmp/long"
if [ "$(cut -d' ' -f1 "$tmp/long")" = 0 ]; then
  pass "the default map's h/dx and strain are short decimals (--hdx 0.8:3 has 1.3, not 1.2999999999999998)"
else
  fail "grid values are not the decimals asked for: $(cat "$tmp/long")"
fi

# 16. The program's manners: an unknown option given last is unknown (it has no value to need),
# option names get near misses as kernel names do, --version, and --report blames the option
# it was given (the time step), not one it was not.
"$M" --bogus > /dev/null 2> "$tmp/e1"
"$M" --colr never > /dev/null 2> "$tmp/e2"
"$M" --cols > /dev/null 2> "$tmp/e3"
"$M" --report --dt 1e300 > /dev/null 2> "$tmp/e4"
"$M" --report --cfl 1e300 > /dev/null 2> "$tmp/e5"
"$M" --thread 2 > /dev/null 2> "$tmp/e6"
if grep -q "^sphstab-map: --bogus: unknown option" "$tmp/e1" && ! grep -q "needs a value" "$tmp/e1" &&
   grep -q "'--color'?" "$tmp/e2" && grep -q "^sphstab-map: --cols: needs a value" "$tmp/e3" &&
   grep -q "^sphstab-map: --dt: .* at this time step" "$tmp/e4" && ! grep -q -- "--at-theta" "$tmp/e4" &&
   grep -q "^sphstab-map: --cfl: .* at this time step" "$tmp/e5" &&
   grep -q "did you mean '--threads'" "$tmp/e6" && "$M" --version | grep -q '^sphstab-map (sphstab) '; then
  pass "unknown options are unknown (also given last), with near misses; --version; --report --dt 1e300 names --dt"
else
  fail "manners: $(cat "$tmp/e1" "$tmp/e2" "$tmp/e3" "$tmp/e4" "$tmp/e5" "$tmp/e6")"
fi

# 17. Converting h: --h-convention support-radius maps H = kappa h (the cubic's kappa is 2, so
# H/dx 2.6 is h/dx 1.3 exactly), the same cells as the library's h; the report gives h in all
# three conventions (Dehnen & Aly's h of the cubic is h / 0.866...: sphstab_h_from_dehnen_aly).
"$M" --format csv --hdx 1.3 --cols 1 > "$tmp/h1"
"$M" --format csv --hdx 2.6 --cols 1 --h-convention support-radius > "$tmp/h2"
"$M" --report --hdx 1.3 > "$tmp/r1"
"$M" --report --hdx 2.6 --h-convention support-radius > "$tmp/r2"
da=$(awk -F': ' '$1 == "h_dehnen_aly_over_dx" { split($2, a, " "); print a[1] }' "$tmp/r1")
"$M" --report --hdx "$da" --h-convention dehnen-aly > "$tmp/r3"
if [ "$(cut -d, -f1-19 "$tmp/h2")" = "$(cat "$tmp/h1")" ] && head -1 "$tmp/h2" | grep -q ',hdx_given$' &&
   grep -q '^h_support_radius_over_dx: 2.6 ' "$tmp/r1" && cmp -s "$tmp/r1" "$tmp/r2" &&
   awk -F': ' '$1 == "h_over_dx" { split($2, a, " "); d = a[1] - 1.3; exit !(d * d < 1e-28) }' "$tmp/r3"; then
  pass "--h-convention: H/dx 2.6 (support radius) = h/dx 1.3 cell for cell; the report's h in three conventions round-trips ($da)"
else
  fail "--h-convention: $(head -2 "$tmp/h2" | tail -1); report: $(grep '^h_' "$tmp/r1" "$tmp/r3")"
fi

# 18. The work limit in every dimension: a 2D 2000 x 2000 map and a 3D FCC map of ten times the
# default's rows (the default takes about 30 s, docs/benchmarks.md) are refused by the default
# --max-time (the 1D estimate would have passed both), before anything is computed or printed.
"$M" --dim 2 --density summation --cols 2000 --rows 2000 > "$tmp/out" 2> "$tmp/w1"
rc1=$?
"$M" --dim 3 --lattice fcc --density summation --rows 210 > "$tmp/out2" 2> "$tmp/w2"
rc2=$?
if [ "$rc1" = 2 ] && [ "$rc2" = 2 ] && [ ! -s "$tmp/out" ] && [ ! -s "$tmp/out2" ] &&
   grep -Eq 'would take about [0-9.]+ (min|h|days)' "$tmp/w1" && grep -q "would take about" "$tmp/w2"; then
  pass "2D 2000 x 2000 ($(grep -o 'about [^(]*' "$tmp/w1")) and a 3D FCC map of 210 rows ($(grep -o 'about [^(]*' "$tmp/w2")) refused by --max-time 60"
else
  fail "work limit in 2D/3D: rc $rc1 $rc2: $(cat "$tmp/w1" "$tmp/w2")"
fi

# The elastic solid: --shear-modulus and --prestress (uniaxial tension s =
# 0.05 K on the hexagonal lattice, G/K 0.3, the isotropic part s/3 through
# --at-strain): the report shows S_eff's eigenvalues and flags the
# flutter mode k = (pi, 2 pi 7/(4 sqrt 3)) (docs/theory.md); shear in 1D
# and an axis without --prestress are refused, naming the option.
solid="--report --dim 2 --lattice hexagonal --hdx 1.3 --form symmetric --density summation --shear-modulus 0.3 --prestress uniaxial --prestress-magnitude 0.05 --at-strain -0.016666666666666666"
"$M" $solid --at-theta 1,2.0207259421636903 > "$tmp/flut" 2>&1
"$M" $solid --at-theta 1,0 > "$tmp/noflut" 2>&1
if grep -q '^mode_flutter: yes' "$tmp/flut" && grep -q '^mode_S_eff_eigenvalue_2: ' "$tmp/flut" &&
   grep -q '^mode_flutter: no' "$tmp/noflut" && grep -q '^scene_verdict: unstable' "$tmp/flut" &&
   ! "$M" --report --prestress shear > /dev/null 2> "$tmp/e1" && grep -q -- '--prestress shear' "$tmp/e1" &&
   ! "$M" --report --prestress-axis 1 > /dev/null 2> "$tmp/e2" && grep -q -- '--prestress-axis' "$tmp/e2" &&
   ! "$M" $solid --as-epsilon 0.3 > /dev/null 2> "$tmp/e3" && grep -q -- '--as-frozen: .*principal stress is 0' "$tmp/e3" &&
   "$M" $solid --as-epsilon 0.3 --as-frozen > /dev/null 2>&1; then
  pass "--prestress uniaxial: S_eff's eigenvalues and the flutter flag in the report (yes at the hexagonal flutter mode, no at (pi, 0)); shear in 1D and a lone axis refused; per-particle AS under uniaxial stress names --as-frozen, frozen runs"
else
  fail "--prestress: $(grep -E 'flutter|verdict' "$tmp/flut" "$tmp/noflut" | head -4 | tr '\n' ' ') $(cat "$tmp/e1" "$tmp/e2" "$tmp/e3" | head -3)"
fi
