#!/bin/sh
# test_map_remedies.sh: sphstab-map's options of artificial stress, XSPH, the EOS and the integrator, --map as-epsilon, --map background-pressure and --with-remedy, against the library cell by cell, closed forms and the PySPH rings numbers.
#
# Expected values come from outside the program:
#   - tests/map_remedies_check.c rebuilds every CSV cell's scene from the
#     row's own columns with sphstab_params / sphstab_scene_set_params and
#     asks sphstab_stability and sphstab_criterion (the program uses
#     sphstab_scene_set_material and sphstab_cell_eval); verdicts, dt_max
#     and the criterion must be equal to the bit (its header says why); on
#     --map theta each mode's verdict is the sign of s (sphstab_rs) beyond
#     the round-off bound of sphstab_s_roundoff;
#   - the Tait EOS's stress in closed form, T = (K/gamma) (1 - (rho0/rho)^gamma)
#     - P_b, and the cubic's 2 dx criterion at h = dx, whose sum of W'' over
#     odd shells is W''(dx) = 1/h^3 > 0 (W'' is 0 beyond 2h), so that its
#     sign is the sign of T;
#   - the working range of the artificial stress in PySPH's rings setting
#     published in the notes behind the remedies (eta = -0.204, -0.246,
#     -0.300 for eps 0.2, 0.3, 0.5, truncated to 3 decimals).
set -u
B=${B:-build}
M=$B/sphstab-map
C=$B/tests/map_remedies_check
E=tests/expected
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

pass() { echo "PASS: $*"; }
fail() { echo "FAIL: $*"; }
# The value of CSV column NAME in file F, one line per row.
column() { awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next } { print $c }' "$2"; }

# 1. Bad values are refused before anything is computed: exit 2 for an
# option, 1 for a scene the library refuses (as the other options), a
# message naming the option, nothing on stdout.
bad=0 n=0
refuse() { # status option-named args...
  want=$1 name=$2
  shift 2
  n=$((n + 1))
  "$M" "$@" > "$tmp/out" 2> "$tmp/err"
  got=$?
  if [ "$got" -ne "$want" ] || [ -s "$tmp/out" ] || ! grep -q -- "$name" "$tmp/err"; then
    echo "  sphstab-map $*: exit $got (want $want), stdout $(wc -c < "$tmp/out") bytes, stderr '$(head -1 "$tmp/err")'"
    bad=$((bad + 1))
  fi
}
refuse 2 --as-epsilon --as-epsilon -0.1
refuse 2 --as-epsilon --as-epsilon nan
refuse 2 --as-epsilon --as-epsilon 0.3x
refuse 2 --as-epsilon --as-epsilon 0:0.5
refuse 2 --as-epsilon --map as-epsilon --as-epsilon 0.5:0.1
refuse 2 --as-epsilon --map as-epsilon --as-epsilon 0.3 --rows 5
refuse 2 --as-epsilon --report --as-epsilon 0:0.3
refuse 2 --as-epsilon-c --as-epsilon-c -1
refuse 2 --as-n --as-epsilon 0.3 --as-n 0
refuse 2 --as-n --as-epsilon 0.3 --as-n inf
refuse 2 --as-n --as-n 4
refuse 2 --as-dp --as-epsilon 0.3 --as-dp -1
refuse 2 --as-dp --as-dp 1
refuse 2 --as-frozen --as-epsilon 0.3 --as-frozen=1
refuse 2 --as-frozen --as-frozen
refuse 2 --xsph --xsph -0.5
refuse 2 --xsph --xsph 1e999
refuse 2 --eos --eos tiat
refuse 2 "did you mean 'tait'" --eos tiat
refuse 2 --gamma --eos tait --gamma 0
refuse 2 --gamma --eos polytrope --gamma -1
refuse 2 --gamma --gamma 7
refuse 2 --background-pressure --background-pressure 0.01
refuse 2 --background-pressure --eos tait --background-pressure nan
refuse 2 --background-pressure --eos tait --background-pressure 0:0.1
refuse 2 --background-pressure --eos tait --map background-pressure --background-pressure 0.1:0
refuse 2 --integrator --integrator rk4
refuse 2 --map --map as-epsilonn
refuse 2 "--map background-pressure" --map background-pressure
refuse 2 --strain --map as-epsilon --strain -0.1:0
refuse 2 --theta-range --map background-pressure --eos tait --theta-range 0:1
refuse 2 --with-remedy --with-remedy
refuse 2 --with-remedy --with-remedy --as-epsilon 0
refuse 2 --with-remedy --with-remedy=yes --as-epsilon 0.3
refuse 2 --with-remedy --map as-epsilon --with-remedy --xsph 0.5
refuse 2 --with-remedy --report --with-remedy --as-epsilon 0.3
refuse 2 --with-remedy --with-remedy --as-epsilon 0.3 --format matrix
refuse 2 --with-remedy --with-remedy --as-epsilon 0.3 --show growth
# The library's refusals name the option behind the field: dp beyond the
# cubic's support 2h at h/dx = 0.8; the polytrope's stress fixes c.
refuse 1 --as-dp --as-epsilon 0.3 --as-dp 5
refuse 1 "polytrope" --report --eos polytrope --stress 0.1 --sound-speed 1
if [ "$bad" -eq 0 ]; then
  pass "$n bad values and combinations refused with the option named, no output, exit 2 (1 for the library's refusals)"
else
  fail "$bad of $n bad values not refused as they should be"
fi

# 2. Every option at its default changes nothing: the output is byte for
# byte that of no option, and the terminal baselines are byte-identical.
D="--as-epsilon 0 --as-epsilon-c 0 --as-n 4 --as-dp 0 --xsph 0 --eos linear --integrator leapfrog"
bad=0 n=0
same() { # baseline-or-- args...
  base=$1
  shift
  n=$((n + 1))
  "$M" "$@" > "$tmp/plain" 2>&1
  "$M" "$@" $D > "$tmp/dflt" 2>&1
  if ! cmp -s "$tmp/plain" "$tmp/dflt"; then
    echo "  sphstab-map $*: differs with $D"
    bad=$((bad + 1))
  fi
  if [ "$base" != - ] && ! cmp -s "$tmp/plain" "$E/$base"; then
    echo "  sphstab-map $*: differs from $E/$base"
    bad=$((bad + 1))
  fi
}
same map_default.txt --color never
same map_default_pi.txt --theta pi --color never
same map_kernel.txt --map kernel --color never
same map_theta.txt --map theta --color never
same map_cfl5.txt --cfl 5 --color never
same map_quartic.txt --kernel quartic --color never
same map_nd_square_zone.txt --dim 2 --density summation --form symmetric --map zone --color never
same - --format csv
same - --cfl 5 --format csv --cols 23 --rows 11
same - --format matrix --show dtmax
same - --report
same - --report --density continuity --at-theta 0.5,1
same - --report --dim 2 --density summation --form symmetric
"$M" --format csv | head -1 > "$tmp/h1"
head -1 "$E/map_default.csv" > "$tmp/h2"
if ! cmp -s "$tmp/h1" "$tmp/h2"; then
  echo "  the default CSV header changed: $(cat "$tmp/h1")"
  bad=$((bad + 1))
fi
if [ "$bad" -eq 0 ]; then
  pass "the scheme options at their defaults ($D) leave $n outputs byte-identical, the 7 terminal baselines and the CSV header included"
else
  fail "$bad differences with the scheme options at their defaults"
fi

# 3. The cells of the new maps and options are the library's.
bad=0 n=0 cells=0
cell_check() { # args... (a CSV map)
  n=$((n + 1))
  if ! "$M" --format csv "$@" > "$tmp/map.csv" 2> "$tmp/err"; then
    echo "  sphstab-map $*: exited with an error: $(cat "$tmp/err")"
    bad=$((bad + 1))
    return
  fi
  if ! "$C" < "$tmp/map.csv" > "$tmp/res" 2> "$tmp/err"; then
    echo "  sphstab-map $*: $(cat "$tmp/res"); $(head -3 "$tmp/err")"
    bad=$((bad + 1))
  fi
  cells=$((cells + $(awk '{ print $2 }' "$tmp/res")))
}
SC="--form symmetric --density continuity"
cell_check --map as-epsilon $SC --cols 12 --rows 11 --at-strain -0.05
cell_check --map as-epsilon $SC --as-frozen --as-n 3 --as-dp 0.9 --cols 12 --rows 6 --at-strain -0.02
cell_check --map as-epsilon --form paper --density neighbour --cols 12 --rows 6 --as-epsilon 0.1:0.6
cell_check --map background-pressure --eos tait --cols 12 --rows 11
cell_check --map background-pressure --eos tait --gamma 3 $SC --as-epsilon 0.3 --cols 12 --rows 6
cell_check $SC --as-epsilon 0.3 --as-epsilon-c 0.2 --cols 12 --rows 9
cell_check --form symmetric --density summation --xsph 0.5 --alpha 0.5 --integrator kdk --cols 12 --rows 9
cell_check --integrator pec --alpha 1 --cols 12 --rows 9 --cfl 0.3
cell_check --eos polytrope --gamma 1.4 --cols 12 --rows 5
cell_check --map kernel --as-epsilon 0.3 $SC --cols 8
cell_check --map as-epsilon --dim 2 --density summation --form symmetric --hdx 1:2 --cols 5 --rows 4
cell_check $SC --as-epsilon 0.3 --xsph 0.5 --with-remedy --cols 12 --rows 9
cell_check --form symmetric --density summation --xsph 2 --with-remedy --cols 12 --rows 5
cell_check --map background-pressure --eos tait --as-epsilon 0.3 --with-remedy --integrator kdk --alpha 0.2 --cols 12 --rows 6
# --map theta: each mode's verdict from the sign of s (sphstab_rs) beyond its round-off bound.
cell_check --map theta --as-epsilon 0.3 $SC --at-strain -0.05 --cols 12 --rows 21
cell_check --map theta --xsph 0.5 --density summation --cols 12 --rows 11
cell_check --map theta --as-epsilon-c 0.3 --kernel quartic --at-strain 0.05 $SC --cols 12 --rows 11
if [ "$bad" -eq 0 ] && [ "$cells" -gt 1000 ]; then
  pass "$n maps ($cells cells: as-epsilon, background-pressure, AS per particle and frozen, compression AS, XSPH, KDK, PEC, Tait, polytrope, 2D, --with-remedy) equal sphstab_stability and sphstab_criterion of each cell's scene (--map theta: the sign of each mode's s)"
else
  fail "$bad of $n maps differ from the library ($cells cells checked)"
fi

# 3b. The checker can fail: a changed verdict, a changed as_epsilon (the
# recomputed scene then differs) and a changed verdict_without are caught.
"$M" --format csv --map as-epsilon $SC --cols 4 --rows 6 --at-strain -0.05 > "$tmp/a.csv"
"$M" --format csv $SC --as-epsilon 0.3 --with-remedy --cols 4 --rows 5 > "$tmp/w.csv"
awk -F, 'BEGIN { OFS = "," } NR == 3 { $12 = ($12 == "stable" ? "unstable" : "stable") } { print }' "$tmp/a.csv" > "$tmp/m1"
awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; i++) if ($i == "as_epsilon") c = i } NR == 3 { $c = $c + 0.01 } { print }' "$tmp/a.csv" > "$tmp/m2"
awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; i++) if ($i == "verdict_without") c = i } NR == 2 { $c = ($c == "stable" ? "unstable" : "stable") } { print }' "$tmp/w.csv" > "$tmp/m3"
# --map theta: the unstable mode of a row called stable.
"$M" --format csv --map theta --as-epsilon 0.3 $SC --at-strain -0.05 --cols 12 --rows 21 > "$tmp/t.csv"
awk -F, 'BEGIN { OFS = "," } $17 == "unstable" && !done { $17 = "stable"; done = 1 } { print }' "$tmp/t.csv" > "$tmp/m4"
if "$C" < "$tmp/a.csv" > /dev/null 2>&1 && "$C" < "$tmp/w.csv" > /dev/null 2>&1 &&
   "$C" < "$tmp/t.csv" > /dev/null 2>&1 && ! cmp -s "$tmp/t.csv" "$tmp/m4" &&
   ! "$C" < "$tmp/m1" > /dev/null 2>&1 && ! "$C" < "$tmp/m2" > /dev/null 2>&1 &&
   ! "$C" < "$tmp/m3" > /dev/null 2>&1 && ! "$C" < "$tmp/m4" > /dev/null 2>&1; then
  pass "the checker accepts the maps and catches a changed verdict, a changed as_epsilon, a changed verdict_without and an unstable mode called stable"
else
  fail "the checker does not tell a changed cell from the map's"
fi

# 4. The rows of the new maps are their grids, and the CSV names them.
"$M" --format csv --map as-epsilon --as-epsilon 0.1:0.6 --cols 1 --rows 11 > "$tmp/g1"
"$M" --format csv --map background-pressure --eos tait --cols 1 --rows 21 > "$tmp/g2"
r1=$(column as_epsilon "$tmp/g1" | awk '{ e = 0.1 + 0.05 * (NR - 1); if ((d = $1 - e) * d > 1e-30) bad++ } END { print NR, bad + 0 }')
r2=$(column background_pressure "$tmp/g2" | awk '{ e = 0.0025 * (NR - 1); if ((d = $1 - e) * d > 1e-30) bad++ } END { print NR, bad + 0 }')
m1=$(column map "$tmp/g1" | sort -u)
m2=$(column map "$tmp/g2" | sort -u)
if [ "$r1" = "11 0" ] && [ "$r2" = "21 0" ] && [ "$m1" = as-epsilon ] && [ "$m2" = background-pressure ]; then
  pass "--map as-epsilon rows are as_epsilon 0.1..0.6 and --map background-pressure rows P_b 0..0.05 (default) to 1e-15"
else
  fail "the rows of the new maps: as_epsilon '$r1', P_b '$r2', map '$m1' '$m2'"
fi

# 5. Closed form: the Tait stress changes sign at P_b* = (1/gamma)
# (1 - 1.01^-gamma) at strain -0.01 (rho0/rho = 1.01); at h = dx the
# cubic's criterion has the sign of T, and in tension the 2 dx mode grows.
bad=0 n=0
for g in 7 3; do
  "$M" --format csv --map background-pressure --eos tait --gamma "$g" --hdx 1 --cols 1 \
       --background-pressure 0.0095:0.0099 --rows 9 > "$tmp/pb.csv"
  out=$(awk -F, -v g="$g" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { pb = $(c["background_pressure"]); T = (1 - exp(-g * log(1.01))) / g - pb
      if (T * T < 1e-18) next
      n++
      want = T > 0 ? 1 : -1
      v = $(c["verdict"])
      if ($(c["criterion_sign"]) != want || (T > 0) != (v == "unstable")) bad++
      if (T > 0) u++ }
    END { print n + 0, bad + 0, u + 0 }' "$tmp/pb.csv")
  set -- $out
  n=$((n + $1))
  bad=$((bad + $2))
  [ "$g" = 7 ] && u7=$3
  [ "$g" = 3 ] && u3=$3
done
if [ "$bad" -eq 0 ] && [ "$n" -eq 18 ] && [ "$u7" = 3 ] && [ "$u3" = 7 ]; then
  pass "--map background-pressure at h = dx: unstable (criterion +) exactly where T = (1 - 1.01^-gamma)/gamma - P_b > 0, for gamma 7 (P_b* = 0.00961, 3 of 9 rows) and 3 (0.00980, 7 rows)"
else
  fail "background pressure against the closed form: $bad of $n rows wrong (unstable rows: gamma 7 '${u7:-}', 3 '${u3:-}')"
fi

# 6. PySPH's rings setting (cubic, symmetric, continuity, n 4, h = 1.5 dx0
# and dp = dx0 while the lattice stretches: h/dx = 1.5/(1 - eta), as_dp =
# 1/(1 - eta) in units of dx): the full verdict is stable at 0.003 less
# tension than the published end of the working range and unstable at 0.003
# more (the published ends are truncated to 0.001, so both points are at
# least 0.002 from the true end).
bad=0
for case in "0.2 -0.204" "0.3 -0.246" "0.5 -0.300"; do
  set -- $case
  eps=$1 lim=$2
  for side in in out; do
    eta=$(awk -v l="$lim" -v s="$side" 'BEGIN { printf "%.6f", s == "in" ? l + 0.003 : l - 0.003 }')
    h=$(awk -v e="$eta" 'BEGIN { printf "%.17g", 1.5 / (1 - e) }')
    dp=$(awk -v e="$eta" 'BEGIN { printf "%.17g", 1 / (1 - e) }')
    v=$("$M" --format csv --map as-epsilon --as-epsilon 0:0.5 --rows 21 --hdx "$h" --cols 1 \
          --as-dp "$dp" --at-strain "$eta" $SC |
        awk -F, -v e="$eps" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
          $(c["as_epsilon"]) == e { print $(c["verdict"]) }')
    want=$([ "$side" = in ] && echo stable || echo unstable)
    if [ "$v" != "$want" ]; then
      echo "  rings eps $eps at eta $eta (h/dx $h): '$v', want $want"
      bad=$((bad + 1))
    fi
  done
done
if [ "$bad" -eq 0 ]; then
  pass "PySPH rings: --map as-epsilon is stable inside and unstable outside the published working range (eta -0.204, -0.246, -0.300 for eps 0.2, 0.3, 0.5, +-0.003)"
else
  fail "PySPH rings: $bad of 6 points on the wrong side"
fi

# 7. --with-remedy: its half without the remedy is the plain map without
# it, its half with the remedy the plain map with it, and the terminal
# marks helps (+) and hurts (!) where the CSV says so.
bad=0 n=0
pair() { # remedy-args, then the rest of the scene
  rem=$1
  shift
  n=$((n + 1))
  "$M" --format csv "$@" $rem --with-remedy > "$tmp/w.csv"
  "$M" --format csv "$@" $rem > "$tmp/with.csv"
  "$M" --format csv "$@" $rem --as-epsilon 0 --as-epsilon-c 0 --xsph 0 > "$tmp/without.csv"
  "$M" --color never "$@" $rem --with-remedy > "$tmp/w.txt"
  for k in verdict scene_verdict growth dtmax_cfl; do
    column "${k}_without" "$tmp/w.csv" > "$tmp/a"
    column "$k" "$tmp/without.csv" > "$tmp/b"
    cmp -s "$tmp/a" "$tmp/b" || { echo "  $* $rem: ${k}_without differs from the plain map's $k"; bad=$((bad + 1)); }
  done
  # The columns of the plain map with the remedy are the first ones.
  nc=$(head -1 "$tmp/with.csv" | awk -F, '{ print NF }')
  cut -d, -f1-"$nc" "$tmp/w.csv" > "$tmp/a"
  cmp -s "$tmp/a" "$tmp/with.csv" || { echo "  $* $rem: the cells with the remedy differ from the plain map"; bad=$((bad + 1)); }
  # helps / hurts / same from the two verdicts, ordered by danger.
  wrong=$(awk -F, 'function d(v) { return v == "stable" ? 0 : v == "marginal" ? 1 : v == "unstable-dt" ? 2 : 3 }
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { a = d($(c["verdict_without"])); b = d($(c["verdict"]))
      w = b < a ? "helps" : b > a ? "hurts" : "same"; if ($(c["remedy"]) != w) bad++ }
    END { print bad + 0 }' "$tmp/w.csv")
  [ "$wrong" -eq 0 ] || { echo "  $* $rem: $wrong remedy words wrong"; bad=$((bad + 1)); }
  helps=$(column remedy "$tmp/w.csv" | grep -c '^helps$')
  hurts=$(column remedy "$tmp/w.csv" | grep -c '^hurts$')
  plus=$(grep '|' "$tmp/w.txt" | sed 's/^[^|]*|//' | tr -cd '+' | wc -c)
  bang=$(grep '|' "$tmp/w.txt" | sed 's/^[^|]*|//' | tr -cd '!' | wc -c)
  if [ "$plus" -ne "$helps" ] || [ "$bang" -ne "$hurts" ] ||
     ! grep -q "the remedy helps in $helps and hurts in $hurts of the" "$tmp/w.txt"; then
    echo "  $* $rem: terminal + $plus ! $bang, CSV helps $helps hurts $hurts"
    bad=$((bad + 1))
  fi
  eval "helps$n=$helps hurts$n=$hurts"
}
pair "--as-epsilon 0.3" $SC --cols 23 --rows 11
pair "--xsph 2" --form symmetric --density summation --cols 23 --rows 5
pair "--as-epsilon 0.3 --xsph 0.5" --map background-pressure --eos tait --cols 12 --rows 6 --alpha 0.3 --integrator kdk
pair "--as-epsilon-c 0.3" --map theta --kernel quartic --hdx 2.6 --cols 1 --at-strain 0.05 --form symmetric --density continuity
if [ "$bad" -eq 0 ] && [ "$helps1" -gt 0 ] && [ "$hurts2" -gt 0 ] && [ "$helps4" -gt 0 ]; then
  pass "--with-remedy: the half without is the plain map without the remedy, the half with it the plain map with it ($n maps); + and ! where the verdict improves or worsens (AS 0.3 helps in $helps1 cells, XSPH 2 hurts in $hurts2, compression AS on the quartic at 2.6 dx helps in $helps4 modes)"
else
  fail "--with-remedy: $bad differences (helps '${helps1:-}', hurts '${hurts2:-}', '${helps4:-}')"
fi

# 8. The terminal and the report name the schemes that are not at their
# default; --help lists every new option.
"$M" --color never --as-epsilon 0.3 --as-frozen --eos tait --background-pressure 0.01 --integrator pec --alpha 1 --cols 5 --rows 3 > "$tmp/t"
"$M" --report --as-epsilon 0.3 --xsph 0.5 --eos tait --background-pressure 0.01 --integrator kdk > "$tmp/r"
"$M" --help > "$tmp/h"
miss=""
for o in --as-epsilon --as-epsilon-c --as-n --as-dp --as-frozen --xsph --eos --gamma \
         --background-pressure --integrator --with-remedy as-epsilon background-pressure; do
  grep -q -- "$o" "$tmp/h" || miss="$miss $o"
done
if grep -q 'artificial stress as_epsilon 0.3 (n 4, dp = dx, R frozen); EOS tait (gamma 7, P_b 0.01 K); integrator pec' "$tmp/t" &&
   grep -q '^as_epsilon: 0.3 ' "$tmp/r" && grep -q '^xsph_epsilon: 0.5 ' "$tmp/r" &&
   grep -q '^eos: tait$' "$tmp/r" && grep -q '^background_pressure: 0.01 ' "$tmp/r" &&
   grep -q '^integrator: kdk$' "$tmp/r" && grep -q 'basis dv^{n-1/2}, dx^n, da^{n-1}' "$tmp/r" &&
   [ -z "$miss" ]; then
  pass "the map header and --report name the schemes given; --help lists every new option and map kind"
else
  fail "scheme words: header '$(sed -n 4p "$tmp/t")', report $(grep -c -E '^(as_|xsph|eos|integrator|background)' "$tmp/r") lines, --help misses:$miss"
fi

# 9. What docs/guide.md says of --with-remedy ("Options of the remedies"),
# rerun with its commands; and a report of the largest amplification matrix
# (3D, continuity, PEC: order 14) is printed whole (the arrays hold
# SPHSTAB_MAX_ORDER; SANITIZE=1 would catch an overflow).
g1=$("$M" --form symmetric --density continuity --as-epsilon 0.3 --with-remedy --color never | grep 'remedy helps in')
g2=$("$M" --form symmetric --density summation --xsph 2 --with-remedy --color never | grep 'remedy helps in')
"$M" --report --dim 3 --density continuity --form symmetric --integrator pec --alpha 0.5 > "$tmp/r14" 2>&1
st=$?
rows=$(grep -c '^mode_amplification_row' "$tmp/r14")
if [ "$g1" = "the remedy helps in 313 and hurts in 0 of the 945 cells" ] &&
   [ "$g2" = "the remedy helps in 0 and hurts in 477 of the 945 cells" ] &&
   [ "$st" -eq 0 ] && grep -q '^mode_amplification: 14 x 14' "$tmp/r14" && [ "$rows" -eq 14 ]; then
  pass "guide.md's --with-remedy counts (AS 0.3 helps in 313 of 945 cells, XSPH 2 hurts in 477); a 3D PEC continuity report prints its 14 x 14 matrix"
else
  fail "guide.md's counts: '$g1', '$g2'; 3D PEC report exit $st, $rows matrix rows"
fi

# 10. The output does not depend on the thread count (columns are dealt
# round-robin; --with-remedy computes both halves in each column's task).
bad=0
for a in "--map as-epsilon $SC" "$SC --as-epsilon 0.3 --with-remedy" \
         "--map background-pressure --eos tait --xsph 0.5 --with-remedy"; do
  "$M" $a --format csv --threads 1 > "$tmp/t1"
  "$M" $a --format csv --threads 3 > "$tmp/t3"
  cmp -s "$tmp/t1" "$tmp/t3" || { echo "  sphstab-map $a: --threads 3 differs from --threads 1"; bad=$((bad + 1)); }
done
if [ "$bad" -eq 0 ]; then
  pass "--map as-epsilon, --map background-pressure and --with-remedy: --threads 3 gives the output of --threads 1, byte for byte"
else
  fail "$bad maps depend on the thread count"
fi
