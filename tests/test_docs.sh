#!/bin/sh
# test_docs.sh: the corrected statements of docs/guide.md and docs/theory.md, rerun with the commands the docs show.
# Each check runs the documented command (sphstab-map, tools/figdata, tools/kick) and
# compares with a closed form where there is one, else with the number the docs quote.
B=${B:-build}
M=$B/sphstab-map
F=$B/tools/figdata
K=$B/tools/kick
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

pass() { echo "PASS: docs: $*"; }
fail() { echo "FAIL: docs: $*"; }
# check NAME CONDITION-OUTPUT: pass when the output is "ok", else fail with it.
check() {
  if [ "$2" = ok ]; then pass "$1"; else fail "$1: $2"; fi
}

# guide.md question 3: the Wendland kernels in compression (paper's scheme, +0.01).
"$M" --map kernel --cols 221 --at-strain 0.01 --format csv | awk -f tools/stable_ranges.awk > "$tmp/comp"
got=$(grep wendland "$tmp/comp" | tr -s ' ' | tr '\n' ';')
want="wendland-c2 0.8-1.54 1.78-2.54 2.86-3;wendland-c4 0.8-3;wendland-c6 0.8-3;"
if [ "$got" = "$want" ]; then
  pass "wendland-c2 unstable in compression at h/dx 1.55-1.77 and 2.55-2.85, c4 and c6 stable (guide, question 3)"
else
  fail "Wendland in compression: got '$got', the guide says '$want'"
fi

# Code fences: a fence line holds nothing but the fence (and an info string),
# so that no text is swallowed into or out of a code block.
bad=$(grep -n '```' docs/guide.md docs/theory.md | grep -v ':[0-9]*: *```[a-z]*$')
if [ -z "$bad" ]; then pass "every code fence of guide.md and theory.md is alone on its line"; else fail "code fence with text: $bad"; fi

# The man page names the version the header defines (one source: status.h).
v=$(sed -n 's/^#define SPHSTAB_VERSION "\(.*\)"$/\1/p' include/sphstab/status.h)
th=$(sed -n 's/^\.TH .*"sphstab \([^"]*\)".*/\1/p' docs/sphstab-map.1)
if [ -n "$v" ] && [ "$th" = "$v" ]; then
  pass "docs/sphstab-map.1 says sphstab $v, as include/sphstab/status.h"
else
  fail "the man page's version '$th' is not SPHSTAB_VERSION '$v'"
fi

# The project's user-facing files cite neither the shared notes nor issue
# numbers a user cannot see.
if grep -rn 'THEORY\.md\|THEORY'"'"'s\|issue [0-9]' README.md NEWS.md Makefile mk include lib sphstab-map examples docs python fortran .ci > "$tmp/cite"; then
  fail "a user-facing file cites THEORY.md or an issue number: $(cat "$tmp/cite")"
else
  pass "README, NEWS, Makefile, include, lib, sphstab-map, examples, docs, python, fortran, .ci cite no THEORY.md and no issue number"
fi

# Marginal (guide, theory section 14): the neutral mode without viscosity is the
# Jordan block [[1, 0], [dt, 1]] (r = s = 0 in A of theory section 12.2), exactly.
"$F" amplify cubic 1.7 -0.01 0 pi > "$tmp/amp"
check "marginal cell: A = [[1, 0], [dt, 1]] exactly, double eigenvalue 1 (cubic, h/dx 1.7, strain -0.01, alpha 0)" \
  "$(awk '$1 == "verdict" { v = $2 } $1 == "dt" { dt = $2 } $1 == "A_row1" { a = $2; b = $3 }
          $1 == "A_row2" { c = $2; d = $3 } $1 ~ /^lambda/ { if ($2 != 1 || $3 != "+0") l = 1 }
          END { if (v == "marginal" && a == 1 && b == 0 && c == dt && d == 1 && !l) print "ok";
                else print "verdict " v ", A = " a " " b " / " c " " d " (dt " dt ")" }' "$tmp/amp")"
# The drift, simulated by the integrator against A^n: A^n = [[1, 0], [n dt, 1]]
# gives a displacement of exactly v0 t, so the analysis column is 1 to its 9
# printed digits; the simulation is nonlinear with amplitudes up to v0 t =
# 7e-8 dx, so it may differ by terms of relative order 1e-7: 1e-6 allows 10x.
"$F" drift cubic 1.7 -0.01 0 > "$tmp/drift0"
check "marginal cell drifts linearly: simulated displacement = v0 t to 1e-6, A^n to 1e-9 (no viscosity)" \
  "$(awk 'NF == 3 && $1 !~ /^#/ { n++; if ($2 - 1 > 1e-6 || 1 - $2 > 1e-6 || $3 - 1 > 1e-9 || 1 - $3 > 1e-9) bad = bad " " $0 }
          END { print (n == 10 && bad == "") ? "ok" : "rows " n ":" bad }' "$tmp/drift0")"
# With viscosity the offset is bounded: displacement/(v0 t) times t is constant
# (to the 7 significant digits printed, 1e-6) and simulation = analysis (1e-6).
"$F" drift cubic 1.7 -0.01 0.5 > "$tmp/drift5"
check "marginal cell with alpha = 0.5 settles at a bounded offset (simulated = A^n to 1e-6)" \
  "$(awk 'NF == 3 && $1 !~ /^#/ { n++; x = $2 * $1; if (n == 1) x1 = x
            d = (x - x1) / x1; e = ($2 - $3) / $3; if (d > 1e-6 || -d > 1e-6 || e > 1e-6 || -e > 1e-6) bad = bad " " $0 }
          END { print (n == 10 && bad == "") ? "ok" : "rows " n ":" bad }' "$tmp/drift5")"

# theory.md section 13 item 5: in a stable scene modes with D > 0 decay.  The
# test recomputes |lambda_max| from the printed r dt and s dt^2 (the roots of
# lambda^2 - 2B lambda + C, B = 1 + (s dt^2 - r dt)/2, C = 1 - r dt) to check
# the figdata column, then counts the D > 0 modes with |lambda| <= 1.  The
# printed r dt, s dt^2 have 7 digits, so the recomputation agrees to ~1e-7
# of r dt (1e-6 allowed).
"$F" modes cubic 1 0.01 1 > "$tmp/modes"
check "Eq. A.49 is false: paper's scheme, h = dx, strain +0.01, alpha 1 is stable and 108 of 360 modes with D > 0 have |lambda| < 1" \
  "$(awk '/^# verdict/ { v = $3 } NF == 5 && $1 !~ /^#/ { n++; r = $2; s = $3; B = 1 + (s - r) / 2; C = 1 - r; D = B * B - C
            if (D >= 0) { l1 = B + sqrt(D); l2 = B - sqrt(D); l = (l1 < 0 ? -l1 : l1); if ((l2 < 0 ? -l2 : l2) > l) l = l2 < 0 ? -l2 : l2 }
            else l = sqrt(C)
            if (l - $5 > 1e-6 || $5 - l > 1e-6) bad = bad " theta/pi " $1 ": " l " vs " $5
            if ($4 > 0) { np++; if ($5 >= 1) bad = bad " D > 0 and |lambda| >= 1 at " $1 } }
          END { print (v == "stable;" && n == 360 && np == 108 && bad == "") ? "ok" : "verdict " v " modes " n " D>0 " np bad }' "$tmp/modes")"

# theory.md section 14: the onset of the intermediate-wavelength instability.
"$M" --cols 221 --rows 21 --format csv |
  awk -F, 'NR > 1 && $9 > 1.5 && $12 == "unstable" && !($10 in on) { on[$10] = 1; printf "%+.2f %.2f\n", $10, $9 }' |
  sed -n '1p;11p;21p' | tr '\n' ';' > "$tmp/onset"
if [ "$(cat "$tmp/onset")" = "-0.10 1.82;+0.00 2.01;+0.10 2.13;" ]; then
  pass "section 14: the theta < pi onset is h/dx 1.82 at -10%, 2.01 at 0, 2.13 at +10%"
else
  fail "section 14 onsets: $(cat "$tmp/onset")"
fi

# theory.md section 15: the cubic pair's negative effective modulus.  Closed
# form: the slope is -6.75 u^2 + 10.5 u - 3 (u < h), root (10.5 - sqrt(29.25))/13.5,
# and (2 - u)(3 - 2.25 u) (h < u < 2h), root 4/3; figdata's grid step is 0.0025.
"$F" effstress cubic > "$tmp/eff"
check "section 15 / Fig. 4.1: negative effective modulus for u < 0.377 h and u > 4h/3 (closed form, to the 0.0025 grid)" \
  "$(awk 'NR > 1 { neg = $5 < 0; if (neg && !was) a[++k] = $1; if (!neg && was) b[k] = prev; was = neg; prev = $1 }
          END { r1 = (10.5 - sqrt(29.25)) / 13.5; r2 = 4 / 3
                if (k == 2 && a[1] == 0 && b[1] <= r1 && r1 - b[1] < 0.0025 && a[2] >= r2 && a[2] - r2 < 0.0025) print "ok"
                else print k " ranges: " a[1] "-" b[1] ", " a[2] "-" b[2] }' "$tmp/eff")"

# theory.md section 15 and guide question 3: the truncated Gaussian.  The
# Gaussian cut at 3h as a user kernel reproduces the table's Gaussian cell for
# cell (both schemes of the guide, both strains).
same=ok
for st in 0.01 -0.01; do
  for fd in "paper neighbour" "symmetric summation"; do
    set -- $fd
    "$F" gaussian 3 "$st" "$1" "$2" | awk 'NR > 1 { print $1, $4 }' > "$tmp/g3"
    "$M" --map kernel --cols 221 --at-strain "$st" --form "$1" --density "$2" --format csv |
      awk -F, '$3 == "gaussian" { printf "%.2f %s\n", $9, $12 }' > "$tmp/gt"
    if ! cmp -s "$tmp/g3" "$tmp/gt" || [ "$(wc -l < "$tmp/g3")" -ne 221 ]; then same="differs at $st $1 $2"; fi
  done
done
check "figdata gaussian 3 (a user kernel) = the table's Gaussian, 221 cells x 2 strains x 2 schemes" "$same"
# Cut at 8h: stable in compression, unstable in tension at every h/dx 0.8-3.
v8=$( ("$F" gaussian 8 0.01; "$F" gaussian 8 0.01 symmetric summation) | awk 'NR > 1 && $1 !~ /^#/ { c[$4]++ } END { print c["stable"] + 0, c["unstable"] + c["marginal"] + 0 }')
v8t=$("$F" gaussian 8 -0.01 | awk 'NR > 1 { c[$4]++ } END { print c["unstable"] + 0 }')
if [ "$v8" = "442 0" ] && [ "$v8t" = 221 ]; then
  pass "Gaussian cut at 8h: stable in compression (both schemes), unstable in tension at every h/dx 0.8-3"
else
  fail "Gaussian cut at 8h: compression stable/other $v8, tension unstable $v8t of 221"
fi
# Its odd-shell sum against the Poisson-summation closed form
# (pi^(5/2)/2) eta^3 exp(-pi^2 eta^2/4), whose first correction is
# 4 exp(-3 pi^2 eta^2/4) relative (5x allowed), plus 1e-13 absolute for the
# round-off of up to 24 terms of size <= 2 and the 9 printed digits; and the
# 3h sum is negative at 2.2 and 3 (the docs' sign change).
"$F" gaussian 8 > "$tmp/g8"
"$F" gaussian 3 > "$tmp/g3s"
check "Gaussian odd-shell sum at 8h = Poisson closed form, h/dx 1 to 3.5 (1001 points); at 3h negative at h/dx 2.2 and 3" \
  "$(awk -v pi=3.141592653589793 'FNR == 1 { f++ } f == 1 && FNR > 1 && $1 >= 1 { e = $1; w = 0.5 * pi^2.5 * e^3 * exp(-pi^2 * e^2 / 4)
            tol = 5 * 4 * exp(-3 * pi^2 * e^2 / 4) * w + 1e-13 + 1e-8 * w; d = $2 - w; if (d < 0) d = -d
            n++; if (d > tol) bad = bad " " e ": " $2 " vs " w }
          f == 2 && ($1 == "2.200000" || $1 == "3.000000") { m++; if ($2 >= 0) bad = bad " 3h sum at " $1 " is " $2 }
          END { print (n == 1001 && m == 2 && bad == "") ? "ok" : "points " n "/" m ":" bad }' "$tmp/g8" "$tmp/g3s")"

# theory.md section 16: the kicked particles of Fig. 1.3 cross, the kinetic
# energy keeps growing (paper form, neighbour density, strain -0.04); with
# the symmetric form and summation density they clump and never cross.
"$K" --strain -0.04 --time 800 --every 200 > "$tmp/kick"
check "Fig. 1.3 scene: particles first cross at t = 66.6 (strain -0.04), kinetic energy grows at t = 200, 400, 600, 800" \
  "$(awk '/^first_crossing/ { x = $2 } NF == 4 && $1 !~ /^#/ { ke[$1] = $2 }
          END { if (x == 66.6 && ke[200] > 1 && ke[400] > ke[200] && ke[600] > ke[400] && ke[800] > ke[600]) print "ok"
                else print "crossing " x ", KE " ke[200] " " ke[400] " " ke[600] " " ke[800] }' "$tmp/kick")"
crossings=$(for s in -0.02 -0.01 -0.005; do "$K" --strain $s | awk '/^first_crossing/ { printf "%s ", $2 }'; done)
if [ "$crossings" = "93.3 131.7 187.3 " ]; then
  pass "Fig. 1.3 scene: first crossings at t = 93.3, 131.7, 187.3 (strains -0.02, -0.01, -0.005)"
else
  fail "first crossings at -0.02, -0.01, -0.005: $crossings"
fi
"$K" --strain -0.04 --time 800 --every 0.1 --form symmetric --density summation > "$tmp/kicks"
check "symmetric form, summation density: no crossing to t = 800, KE < 0.06 m c^2, gaps 0.38-0.74 dx after t = 100" \
  "$(awk 'NF == 4 && $1 !~ /^#/ && $1 >= 100 { if (!n++ || $3 < lo) lo = $3; if ($3 > hi) hi = $3 }
          /^first_crossing/ { x = $2; ke = $4 }
          END { if (x == "none" && ke < 0.06 && lo > 0.379 && lo < 0.38 && hi > 0.735 && hi < 0.74) print "ok"
                else print "crossing " x ", KE max " ke ", gaps " lo " to " hi }' "$tmp/kicks")"
