#!/bin/sh
# test_solid_docs.sh: guide.md question 7 ("Is my solid stable?"): each
# command it shows is run here and each number it quotes must be in the
# command's output and in the guide, as written.  The numbers are the
# library's (the analysis' own printing: last digits are not a tolerance
# but the text the guide copies); tests/test_solid.c and
# tests/test_solid_growth.c check them against independent references.
set -u
B=${B:-build}
M=$B/sphstab-map
G=docs/guide.md
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
# want FILE TEXT...: each TEXT in FILE and in the guide.
want() {
  f=$1
  shift
  for x in "$@"; do
    grep -F -q -- "$x" "$f" || fail "solid docs: '$x' not in the output ($(head -c 200 "$f" | tr '\n' ' '))"
    grep -F -q -- "$x" "$G" || fail "solid docs: '$x' not in guide.md question 7"
  done
}
S="--density summation --form symmetric --shear-modulus 0.3 --prestress uniaxial --prestress-magnitude 0.05"
# --full (make check-deep): the two sweeps that cost most, alone and as
# the guide prints them (the kernel maps' 96 cells: 5 s; the 3D loop's 9
# searches: 3 s); make test runs each at a subset (the kernel maps at 2
# of the 6 h/dx columns, the 3D loop at h/dx 1.5), and everything else.
case "${1:-}" in
--full) cols=6 h3="1 1.5 2" n3=9 ;;
"") cols=2 h3=1.5 n3=3 ;;
*) echo "usage: $0 [--full]" >&2; exit 2 ;;
esac

# Uniaxial tension: every cell of the kernel maps unstable.
n2=0
for L in square hexagonal; do
  "$M" --dim 2 --lattice $L $S --at-strain -0.0166666666666667 --map kernel --cols $cols --color never \
    > "$tmp/$L.map" 2>&1 || fail "solid docs: the $L kernel map exited with an error: $(head -c 200 "$tmp/$L.map")"
  rows=$(grep -c '^ *[a-z0-9-]* |[Uu]*$' "$tmp/$L.map")
  other=$(grep '^ *[a-z0-9-]* |' "$tmp/$L.map" | grep -v '|[Uu]*$' | head -1)
  cells=$(grep '^ *[a-z0-9-]* |' "$tmp/$L.map" | sed 's/.*|//' | tr -d '\n' | wc -c)
  [ "$rows" -ge 8 ] && [ -z "$other" ] && [ "$cells" -eq $((rows * cols)) ] ||
    fail "solid docs: the $L kernel map under uniaxial tension has a cell that is not unstable ($rows rows, $cells cells; '$other')"
  n2=$((n2 + cells))
done
grep -F -q -- "--lattice square --density summation --form symmetric \\" "$G" &&
  grep -F -q -- "--at-strain -0.0166666666666667 --map kernel --cols 6" "$G" ||
  fail "solid docs: guide.md does not show the kernel map's command as run here"

# The guide's loops, as printed there (sphstab-map is $M here).
# want_cmd TEXT...: each TEXT (a line of the command) in the guide.
want_cmd() {
  for x in "$@"; do
    grep -F -q -- "$x" "$G" || fail "solid docs: guide.md does not show the command line '$x'"
  done
}

# Uniaxial tension in 3D: the cubic kernel on three lattices, three h/dx.
for l in cubic bcc fcc; do for h in $h3; do
  "$M" --report --dim 3 --lattice $l --density summation --form symmetric --hdx $h \
    --shear-modulus 0.3 --prestress uniaxial --prestress-magnitude 0.05 \
    --at-strain -0.0166666666666667 | awk '/^verdict:/ { print $2 }'; done; done | sort | uniq -c > "$tmp/t3d"
grep -F -q -- "      $n3 unstable" "$tmp/t3d" || fail "solid docs: the 3D tension loop: $(tr '\n' ' ' < "$tmp/t3d")"
grep -F -q -- "      9 unstable" "$G" || fail "solid docs: '      9 unstable' not in guide.md question 7"
[ "$(wc -l < "$tmp/t3d")" -eq 1 ] || fail "solid docs: the 3D tension loop: $(tr '\n' ' ' < "$tmp/t3d")"
want_cmd "for l in cubic bcc fcc; do for h in 1 1.5 2; do" \
  "--at-strain -0.0166666666666667 | awk '/^verdict:/ { print \$2 }'; done; done | sort | uniq -c" \
  "so all 105 configurations run here are unstable"

if [ "$n3" = 9 ]; then
  [ $ok = 1 ] && echo "PASS: guide.md question 7 (its sweeps in full): uniaxial tension unstable on $n2 2D and $n3 3D configurations, each command run as printed"
  exit 0
fi

# The fastest mode of the bar on the square lattice.
"$M" --report --dim 2 --lattice square $S --hdx 1.2 --stress 0.0166666666666667 --sound-speed 1 > "$tmp/bar" 2>&1
grep -q '^verdict: unstable' "$tmp/bar" && grep -q '^fastest_theta_over_pi: 1\.0000000[0-9]* 0$' "$tmp/bar" ||
  fail "solid docs: the bar's report: $(grep -E '^verdict|^fastest_theta_over_pi' "$tmp/bar" | tr '\n' ' ')"
want "$tmp/bar" "growth_rate_c_dx: 0.3773"

# The seed's experiment.
"$B/examples/seed2d" "$tmp" > "$tmp/seed" 2>&1 || fail "solid docs: seed2d exited with an error"
want "$tmp/seed" "0.374541" "0.377276"

# Hexagonal compression: G cures the long transverse wave, not the zone boundary.
H="--report --dim 2 --lattice hexagonal --density summation --form symmetric --hdx 1.3 --at-strain 0.02"
"$M" $H --at-theta 0.05,0 > "$tmp/g0" 2>&1
"$M" $H --at-theta 0.05,0 --shear-modulus 0.3 > "$tmp/g3" 2>&1
want "$tmp/g0" "mode_S_row_2: 0 4.672847497017664e-05" "mode_verdict: unstable" "growth_rate_c_dx: 0.08143411599538881"
want "$tmp/g3" "mode_S_row_2: 0 -0.00627237877853515" "mode_verdict: stable" "growth_rate_c_dx: 0.08143411599538881"

# Flutter on the hexagonal lattice.
"$M" --report --dim 2 --lattice hexagonal $S --hdx 1.3 --at-strain -0.0166666666666667 \
  --at-theta 1,2.0207259421636903 > "$tmp/fl" 2>&1
want "$tmp/fl" "mode_flutter: yes"
grep -q '^mode_S_eff_eigenvalue_1: -0\.0015711488[0-9]* 0\.0024613790' "$tmp/fl" ||
  fail "solid docs: the flutter eigenvalues: $(grep '^mode_S_eff_eigenvalue_1' "$tmp/fl")"
grep -q '^mode_growth_rate: 0\.02597' "$tmp/fl" && grep -F -q "0.02597" "$G" ||
  fail "solid docs: the flutter mode's rate: $(grep '^mode_growth_rate' "$tmp/fl")"
grep -F -q -- "-0.001571 +-" "$G" && grep -F -q "0.002461 i" "$G" || fail "solid docs: guide.md's flutter eigenvalues"

# Gray et al.'s remedy, frozen R, per lattice; per-particle R refused.
for L in square hexagonal; do
  for h in 1.2 1.5; do
    "$M" --report --dim 2 --lattice $L $S --hdx $h --stress 0.0166666666666667 --sound-speed 1 \
      --as-epsilon 0.3 --as-frozen > "$tmp/as_${L}_$h" 2>&1
  done
done
# (0, pi) to 1e-7: the compass from the image of the wedge (the load makes
# (0, pi) and (pi, 0) different modes) ends within 2e-8 of pi, at a rate
# that differs from pi's by round-off.
PI1='0 1\(\.0000000[0-9]*\)\{0,1\}$'
for h in 1.2 1.5; do
  grep -q '^verdict: unstable' "$tmp/as_square_$h" && grep -q "^fastest_theta_over_pi: $PI1" "$tmp/as_square_$h" ||
    fail "solid docs: frozen AS on the square lattice at h/dx $h: $(grep -E '^verdict|^fastest_theta_over_pi' "$tmp/as_square_$h" | tr '\n' ' ')"
  grep -q '^verdict: marginal' "$tmp/as_hexagonal_$h" ||
    fail "solid docs: frozen AS on the hexagonal lattice at h/dx $h: $(grep '^verdict' "$tmp/as_hexagonal_$h")"
done
grep -q '^growth_rate_c_dx: 0\.16275' "$tmp/as_square_1.2" && grep -q '^growth_rate_c_dx: 0\.094996' "$tmp/as_square_1.5" &&
  grep -F -q "0.1628 c/dx" "$G" && grep -F -q "0.09500 c/dx" "$G" ||
  fail "solid docs: the square lattice's rates with frozen AS"
"$M" --report --dim 2 --lattice square $S --hdx 1.2 --stress 0.0166666666666667 --sound-speed 1 \
  --as-epsilon 0.3 > "$tmp/pp" 2>&1 && fail "solid docs: per-particle AS under uniaxial stress was not refused"
grep -q -- '--as-frozen' "$tmp/pp" || fail "solid docs: the refusal does not name --as-frozen: $(head -c 200 "$tmp/pp")"


# 1D: the tension limit at h/dx 1.5 with G.
for g in "0 0.0265 0.0266" "0.3 0.0371 0.0372" "1 0.0619 0.0620" "3 0.1327 0.1328"; do set -- $g
  for t in $2 $3; do printf "G %s, tension %s: " $1 $t
    "$M" --report --dim 1 --density summation --form symmetric --hdx 1.5 \
      --shear-modulus $1 --at-strain -$t | awk '/^verdict:/ { print $2 }'; done; done > "$tmp/lim"
[ "$(wc -l < "$tmp/lim")" -eq 8 ] || fail "solid docs: the 1D limit loop printed $(wc -l < "$tmp/lim") lines"
while IFS= read -r line; do want "$tmp/lim" "$line"; done < "$tmp/lim"
want "$tmp/lim" "G 0, tension 0.0265: marginal" "G 0, tension 0.0266: unstable" "G 3, tension 0.1328: unstable"
want_cmd 'for g in "0 0.0265 0.0266" "0.3 0.0371 0.0372" "1 0.0619 0.0620" "3 0.1327 0.1328"; do set -- $g' \
  "--shear-modulus \$1 --at-strain -\$t | awk '/^verdict:/ { print \$2 }'; done; done"
# The brackets quoted beside it: the fluid's (0.0265, 0.0266] times 1.4, 7/3, 5.
for x in "0.0371 to 0.03724" "0.06183 to 0.06207" "0.1325 to 0.1330"; do
  set -- $x
  grep -F -q -- "$x" "$G" || fail "solid docs: guide.md's bracket '$x'"
done
awk 'BEGIN { r[1] = 1.4; r[2] = 7 / 3; r[3] = 5
  printf "%.4f to %.5f\n%.5f to %.5f\n%.4f to %.4f\n", 0.0265 * r[1], 0.0266 * r[1], 0.0265 * r[2], 0.0266 * r[2], 0.0265 * r[3], 0.0266 * r[3] }' > "$tmp/br"
want "$tmp/br" "0.0371 to 0.03724" "0.06183 to 0.06207" "0.1325 to 0.1330"

# Gray et al.'s remedy, frozen R, on the 3D lattices.
for L in cubic bcc fcc; do
  for h in 1.2 1.5; do
    "$M" --report --dim 3 --lattice $L $S --hdx $h --stress 0.0166666666666667 --sound-speed 1 \
      --as-epsilon 0.3 --as-frozen > "$tmp/as3_${L}_$h" 2>&1
  done
done
# The simple cubic lattice's fastest mode: (0, pi, pi) at h/dx 1.2, and
# (0, pi, 0.5425 pi) at 1.5 (its first component 0 to 1e-8: the compass's
# end); BCC marginal at both, FCC at 1.2, and FCC at 1.5 a narrow band.
grep -q '^verdict: unstable' "$tmp/as3_cubic_1.2" && grep -q '^fastest_theta_over_pi: 0 1 1$' "$tmp/as3_cubic_1.2" &&
  grep -q '^verdict: unstable' "$tmp/as3_cubic_1.5" &&
  grep -q '^fastest_theta_over_pi: -\{0,1\}[0-9.]*e-0[89] 1 0\.5424[0-9]*$' "$tmp/as3_cubic_1.5" ||
  fail "solid docs: frozen AS on the simple cubic lattice: $(grep -h -E '^verdict|^fastest_theta_over_pi' "$tmp/as3_cubic_1.2" "$tmp/as3_cubic_1.5" | tr '\n' ' ')"
for f in bcc_1.2 bcc_1.5 fcc_1.2; do
  grep -q '^verdict: marginal' "$tmp/as3_$f" ||
    fail "solid docs: frozen AS on $f: $(grep '^verdict' "$tmp/as3_$f")"
done
grep -q '^verdict: unstable' "$tmp/as3_fcc_1.5" &&
  grep -q '^fastest_theta_over_pi: 0\.565[0-9]* 0\.718[0-9]* 0\.718[0-9]*$' "$tmp/as3_fcc_1.5" ||
  fail "solid docs: frozen AS on fcc_1.5: $(grep -E '^verdict|^fastest_theta_over_pi' "$tmp/as3_fcc_1.5" | tr '\n' ' ')"
grep -q '^growth_rate_c_dx: 0\.17118' "$tmp/as3_cubic_1.2" && grep -q '^growth_rate_c_dx: 0\.080054' "$tmp/as3_cubic_1.5" &&
  grep -q '^growth_rate_c_dx: 0\.0012289' "$tmp/as3_fcc_1.5" &&
  grep -F -q "| simple cubic | unstable: (0, pi, pi) at 0.1712 c/dx | unstable: (0, pi, 0.5425 pi) at 0.08005 c/dx |" "$G" &&
  grep -F -q "| BCC | marginal (no mode grows) | marginal (no mode grows) |" "$G" &&
  grep -F -q "| FCC | marginal (no mode grows) | unstable: a narrow band, (0.565, 0.718, 0.718) pi at 0.001229 c/dx |" "$G" ||
  fail "solid docs: the 3D rows of the frozen AS table"

# A band of flutter outside the lattice's wedge (square, h/dx 1.7): the
# mode the guide names flutters, and the search finds the band (until the
# fix, NEWS.md, it printed "verdict: marginal" here).
"$M" --report --dim 2 --lattice square $S --hdx 1.7 --stress 0.0166666666666667 --sound-speed 1 \
  --as-epsilon 0.3 --as-frozen --at-theta 0.4,0.675 > "$tmp/band" 2>&1
want "$tmp/band" "verdict: unstable" "mode_flutter: yes" "growth_rate_c_dx: 0.008319"
grep -q '^fastest_theta_over_pi: -\{0,1\}0\.4028[0-9]* 0\.6723[0-9]*$' "$tmp/band" &&
  grep -F -q "theta/pi = (-0.4028, 0.6723)" "$G" ||
  fail "solid docs: the band's fastest mode at h/dx 1.7: $(grep '^fastest_theta_over_pi' "$tmp/band")"
grep -q '^mode_growth_rate: 0\.0083' "$tmp/band" && grep -F -q "\`mode_growth_rate\` of 0.0083" "$G" ||
  fail "solid docs: the flutter band at h/dx 1.7: $(grep '^mode_growth_rate' "$tmp/band")"
want_cmd "on the square lattice at h/dx 1.7 (the same bar, frozen R)" "\`--at-theta 0.4,0.675\`"

# Per-particle R with a lateral compression of 0.2 s.
for ld in square:2 hexagonal:2 cubic:3 bcc:3 fcc:3; do for h in 1 1.5; do printf "%s %s: " ${ld%:*} $h
  "$M" --report --dim ${ld#*:} --lattice ${ld%:*} --density summation --form symmetric \
    --hdx $h --shear-modulus 0.3 --prestress uniaxial --prestress-magnitude 0.06 --stress 0.01 \
    --sound-speed 1 --as-epsilon 0.3 | awk '/^verdict:/ { print $2 }'; done; done > "$tmp/pp10"
[ "$(wc -l < "$tmp/pp10")" -eq 10 ] && [ "$(grep -c ': stable$' "$tmp/pp10")" -eq 1 ] &&
  [ "$(grep -c ': unstable$' "$tmp/pp10")" -eq 9 ] ||
  fail "solid docs: the per-particle loop: $(tr '\n' ' ' < "$tmp/pp10")"
while IFS= read -r line; do want "$tmp/pp10" "$line"; done < "$tmp/pp10"
want "$tmp/pp10" "hexagonal 1: stable"
want_cmd 'for ld in square:2 hexagonal:2 cubic:3 bcc:3 fcc:3; do for h in 1 1.5; do printf "%s %s: " ${ld%:*} $h' \
  "--hdx \$h --shear-modulus 0.3 --prestress uniaxial --prestress-magnitude 0.06 --stress 0.01 \\" \
  "Per-particle R stabilises 1 of these 10"

# PySPH's elastic rings: square, cubic, h/dx 1.5, continuity, G/K 0.22, AS 0.3, alpha 1, EPEC.
RG="--report --dim 2 --lattice square --hdx 1.5 --density continuity --form symmetric --shear-modulus 0.22 --prestress uniaxial"
RA="--as-epsilon 0.3 --alpha 1 --epsilon 0.01 --integrator epec --cfl 0.054"
"$M" $RG --prestress-magnitude 0.06 --at-strain -0.01 $RA > "$tmp/rpp" 2>&1
"$M" $RG --prestress-magnitude 0.05 --at-strain -0.0166666666666667 $RA --as-frozen > "$tmp/rfz" 2>&1
"$M" $RG --prestress-magnitude 0.012 --at-strain -0.002 $RA > "$tmp/r01" 2>&1
"$M" $RG --prestress-magnitude 0.06 --at-strain -0.01 $RA --prestress-axis 1,1 > "$tmp/rdg" 2>&1
for f in rpp rfz r01; do
  grep -q '^verdict: unstable' "$tmp/$f" && grep -q "^fastest_theta_over_pi: $PI1" "$tmp/$f" ||
    fail "solid docs: the rings ($f): $(grep -E '^verdict|^fastest_theta_over_pi' "$tmp/$f" | tr '\n' ' ')"
done
grep -q '^verdict: unstable' "$tmp/rdg" || fail "solid docs: the rings along the diagonal: $(grep '^verdict' "$tmp/rdg")"
grep -q '^growth_rate_c_dx: 0\.015108' "$tmp/rpp" && grep -F -q "\`growth_rate_c_dx\` of 0.01511" "$G" &&
  grep -q '^growth_rate_c_dx: 0\.015012' "$tmp/rfz" && grep -F -q "leaves the same mode at
0.01501" "$G" && grep -q '^growth_rate_c_dx: 0\.0031087' "$tmp/r01" && grep -F -q "grows at 0.003109" "$G" &&
  grep -q '^growth_rate_c_dx: 0\.0041324' "$tmp/rdg" && grep -F -q "oblique mode growing at 0.004132" "$G" ||
  fail "solid docs: the rings' rates: $(grep -h '^growth_rate_c_dx' "$tmp/rpp" "$tmp/rfz" "$tmp/r01" "$tmp/rdg" | tr '\n' ' ')"
want_cmd '$ sphstab-map --report --dim 2 --lattice square --hdx 1.5 --density continuity --form symmetric \' \
  "--shear-modulus 0.22 --prestress uniaxial --prestress-magnitude 0.06 --at-strain -0.01 \\" \
  "--as-epsilon 0.3 --alpha 1 --epsilon 0.01 --integrator epec --cfl 0.054"
# The rings' own numbers from PySPH's E = 1e7, nu = 0.3975, dx = 0.0005, h = 1.5 dx, dt = 1e-8, tf = 5e-5, u = 0.059 c0.
awk 'BEGIN { E = 1e7; nu = 0.3975; K = E / (3 * (1 - 2 * nu)); Gm = E / (2 * (1 + nu)); c = sqrt(K)
  printf "%.4f\n%.4f\n%.0f dx/c0\n%.3f K\n", Gm / K, c * 1e-8 / (1.5 * 0.0005), c * 5e-5 / 0.0005, 0.059 * sqrt(1 + 4 * Gm / (3 * K)) }' > "$tmp/rn"
want "$tmp/rn" "0.2200" "0.0538" "403 dx/c0" "0.067 K"
awk '/^growth_rate_c_dx:/ { printf "e-folds in %.0f dx/c0\n", 1 / $2 }' "$tmp/rpp" > "$tmp/ef"
want "$tmp/ef" "e-folds in 66 dx/c0"
grep -F -q -- "--shear-modulus 0.22 " "$G" || fail "solid docs: the rings' G/K in the command"

[ $ok = 1 ] && echo "PASS: guide.md question 7: uniaxial tension unstable on $n2 2D and $n3 3D configurations, the bar's (pi, 0) mode, the seed's growth, G and the 1D tension limit, the hourglass modes, flutter, Gray et al.'s remedy per lattice (frozen in 2D and 3D, per particle on 10), a band outside the lattice's wedge found, PySPH's rings: each command run and each number quoted as printed"
[ $ok = 1 ]
