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

# Uniaxial tension: every cell of the kernel maps unstable.
for L in square hexagonal; do
  "$M" --dim 2 --lattice $L $S --at-strain -0.0166666666666667 --map kernel --cols 6 --color never \
    > "$tmp/$L.map" 2>&1 || fail "solid docs: the $L kernel map exited with an error: $(head -c 200 "$tmp/$L.map")"
  rows=$(grep -c '^ *[a-z0-9-]* |[Uu]*$' "$tmp/$L.map")
  other=$(grep '^ *[a-z0-9-]* |' "$tmp/$L.map" | grep -v '|[Uu]*$' | head -1)
  [ "$rows" -ge 8 ] && [ -z "$other" ] ||
    fail "solid docs: the $L kernel map under uniaxial tension has a cell that is not unstable ($rows rows; '$other')"
done
grep -F -q -- "--lattice square --density summation --form symmetric \\" "$G" &&
  grep -F -q -- "--at-strain -0.0166666666666667 --map kernel --cols 6" "$G" ||
  fail "solid docs: guide.md does not show the kernel map's command as run here"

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
for h in 1.2 1.5; do
  grep -q '^verdict: unstable' "$tmp/as_square_$h" && grep -q '^fastest_theta_over_pi: 0 1$' "$tmp/as_square_$h" ||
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

[ $ok = 1 ] && echo "PASS: guide.md question 7: uniaxial tension unstable on 96 configurations, the bar's (pi, 0) mode, the seed's growth, G and the hourglass modes, flutter, Gray et al.'s remedy per lattice: each command run and each number quoted as printed"
[ $ok = 1 ]
