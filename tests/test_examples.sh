#!/bin/sh
# test_examples.sh: run examples/fig13, examples/growth_check, examples/clump2d and examples/seed2d and check their output.
B=${B:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# fig13: tension grows by more than 1e6 from the 1e-10 kick; compression
# never exceeds the kick; each tension strain's measured rate (stderr) is
# within 5% of the fastest growth.
if "$B/examples/fig13" > "$tmp/fig13.csv" 2> "$tmp/fig13.err"; then
  verdict=$(awk -F, 'NR > 1 && NF == 3 { v = $3 < 0 ? -$3 : $3; if (v > max[$2]) max[$2] = v }
    END { bad = 0; n = 0
          for (s in max) { n++
            if (s + 0 < 0 && max[s] < 1e-4) { print "tension " s " grew only to " max[s]; bad = 1 }
            if (s + 0 > 0 && max[s] > 1.0000001e-10) { print "compression " s " grew to " max[s]; bad = 1 } }
          if (n != 8) { print "expected 8 strains, got " n; bad = 1 }
          if (!bad) print "ok" }' "$tmp/fig13.csv")
  rates=$(awk '/measured/ { g = $5; m = $8; d = (m - g) / g; if (d < 0) d = -d; if (d > 0.05) print $0 } ' "$tmp/fig13.err")
  nmeas=$(grep -c measured "$tmp/fig13.err")
  if [ "$verdict" = ok ] && [ -z "$rates" ] && [ "$nmeas" -eq 4 ]; then
    echo "PASS: fig13: tension grows by > 1e6 at the fastest rate (5%), compression does not grow"
  else
    echo "FAIL: fig13: $verdict $rates (measured lines: $nmeas)"; cat "$tmp/fig13.err"
  fi
else
  echo "FAIL: fig13 exited with status $?"; cat "$tmp/fig13.err"
fi

# fig13 rejects bad options with a message naming them and prints nothing.
if "$B/examples/fig13" --strains 0.5,abc > "$tmp/out" 2> "$tmp/err"; then
  echo "FAIL: fig13 accepted --strains 0.5,abc"
elif [ -s "$tmp/out" ] || ! grep -q -- "--strains" "$tmp/err"; then
  echo "FAIL: fig13 bad option: output '$(cat "$tmp/out")', message '$(cat "$tmp/err")'"
else
  echo "PASS: fig13 rejects a bad option, names it, prints no data"
fi

# growth_check: every unstable scene's measured rate within 1e-6 of the prediction.
if "$B/examples/growth_check" > "$tmp/gc.txt" 2>&1; then
  bad=$(awk 'NR > 1 && $10 ~ /^[0-9.]+e[-+][0-9]+$/ { if ($10 + 0 > 1e-6) print $0 }' "$tmp/gc.txt")
  n=$(awk 'NR > 1 && $10 ~ /^[0-9.]+e[-+][0-9]+$/' "$tmp/gc.txt" | wc -l)
  if [ -z "$bad" ] && [ "$n" -ge 10 ]; then
    echo "PASS: growth_check: $n unstable scenes, measured = predicted to 1e-6 ($(tail -1 "$tmp/gc.txt"))"
  else
    echo "FAIL: growth_check: $bad (rows: $n)"; cat "$tmp/gc.txt"
  fi
else
  echo "FAIL: growth_check exited with status $?"; cat "$tmp/gc.txt"
fi

# clump2d (24 x 24 square, 5% tension, from a 1e-6 dx random start; 0.3 s):
# the measured growth of the dominant wave within 1e-2 of sphstab_growth_rate_k
# there.  Not 1e-6 as for growth_check: the start is random, not an
# eigenmode, so the fitted amplitude of that wave still carries its other
# (decaying and oscillating) eigenmodes and, near the maximum of a flat
# rate surface, neighbouring waves, and the fit window ends at 1e-3 dx, where
# the nonlinear terms are 1e-3 relative; measured 8.3e-4 (0.00083), so 1e-2
# leaves a factor 12 while a wrong rate (a wrong wave, an unscaled dt) is off
# by far more.  The four files must exist: before/during/after with one
# "x y" row per particle (576), inside the 24 x 24 box, and the "after"
# snapshot clumped as printed (a pair closer than dx/4 = 0.25, minimum
# image, O(N^2) in awk) while "before" is the lattice (every pair >= dx to
# the 1e-6 dx start: 0.99999); growth.dat one row per step taken.
# clump2d --help: the usage on stdout, exit 0, nothing on stderr.
if "$B/examples/clump2d" --help > "$tmp/ch.out" 2> "$tmp/ch.err" && grep -q '^usage: clump2d' "$tmp/ch.out" &&
   [ ! -s "$tmp/ch.err" ]; then
  echo "PASS: clump2d --help prints its usage on stdout and exits 0"
else
  echo "FAIL: clump2d --help: exit, stdout or stderr wrong"
fi
mkdir -p "$tmp/clump"
if "$B/examples/clump2d" "$tmp/clump" > "$tmp/clump.txt" 2>&1; then
  rel=$(awk '/relative difference/ { print $NF }' "$tmp/clump.txt")
  rates=$(awk '/^measured growth rate:/ { m = $4 } /^predicted/ { p = $3; sub(/,$/, "", p) }
    END { print (m > 0 && p > 0) ? "ok" : "measured " m " predicted " p }' "$tmp/clump.txt")
  files=ok
  for f in before during after; do
    bad=$(awk 'NF != 2 || $1 < 0 || $1 >= 24 || $2 < 0 || $2 >= 24 { b = 1 } END { if (NR != 576 || b) print "bad" }' \
      "$tmp/clump/clump2d_$f.dat" 2>/dev/null || echo missing)
    [ -s "$tmp/clump/clump2d_$f.dat" ] && [ -z "$bad" ] || files="clump2d_$f.dat $bad"
  done
  minpair() {
    awk '{ x[NR] = $1; y[NR] = $2 }
      END { best = 1e300
            for (i = 1; i <= NR; i++) for (j = i + 1; j <= NR; j++) {
              dx = x[i] - x[j]; dy = y[i] - y[j]
              if (dx > 12) dx -= 24; else if (dx < -12) dx += 24
              if (dy > 12) dy -= 24; else if (dy < -12) dy += 24
              r2 = dx * dx + dy * dy; if (r2 < best) best = r2 }
            printf "%.6f\n", sqrt(best) }' "$1"
  }
  dafter=$(minpair "$tmp/clump/clump2d_after.dat")
  dbefore=$(minpair "$tmp/clump/clump2d_before.dat")
  steps=$(awk '/clumped/ { for (i = 1; i <= NF; i++) if ($i == "after" && $(i + 2) == "steps;") m = $(i + 1)
                          else if ($i == "after" && $(i + 2) == "steps,") c = $(i + 1) } END { print c }' "$tmp/clump.txt")
  rows=$(grep -vc '^#' "$tmp/clump/clump2d_growth.dat" 2>/dev/null || echo 0)
  if [ -n "$rel" ] && awk -v r="$rel" 'BEGIN { exit !(r < 1e-2) }' && [ "$rates" = ok ] &&
     [ "$files" = ok ] && awk -v a="$dafter" -v b="$dbefore" 'BEGIN { exit !(a < 0.25 && b > 0.99999) }' &&
     [ -n "$steps" ] && [ "$rows" -eq "$steps" ]; then
    echo "PASS: clump2d: measured growth within 1e-2 of the prediction (relative difference $rel), snapshots written, clumped (closest pair $dafter dx, lattice $dbefore dx)"
  else
    echo "FAIL: clump2d: relative difference '$rel' (< 1e-2), rates $rates, files $files, closest pair after $dafter (< 0.25) before $dbefore (> 0.99999), growth rows $rows for $steps steps"
    cat "$tmp/clump.txt"
  fi
else
  echo "FAIL: clump2d exited with status $?"; cat "$tmp/clump.txt"
fi

# seed2d (the seed's Figs. 1.1-1.2: a 40 x 40 elastic body, held layer, a
# 1e-10 c kick; about 1 s): in tension the fit of the kicked particle's
# t |v| within 5 % of the analysis' fastest growth (the issue's bound for
# the seed's reproduction; measured 0.7 %, the finite body's modes lying off
# the zone-boundary point), the body clumped (a pair closer than dx/2 in
# seed2d_tension.dat, every pair of the start dx apart); in compression the
# analysis' fastest growth 0 and the kicked particle never faster than the
# kick (to 1e-9 relative: the kick itself is the first sample).
if "$B/examples/seed2d" --help > "$tmp/sh.out" 2> "$tmp/sh.err" && grep -q '^usage: seed2d' "$tmp/sh.out" &&
   [ ! -s "$tmp/sh.err" ]; then
  echo "PASS: seed2d --help prints its usage on stdout and exits 0"
else
  echo "FAIL: seed2d --help: exit, stdout or stderr wrong"
fi
mkdir -p "$tmp/seed"
if "$B/examples/seed2d" "$tmp/seed" > "$tmp/seed.txt" 2>&1; then
  rel=$(awk '/^tension: measured/ { for (i = 1; i < NF; i++) if ($i == "difference") print $(i + 1) }' "$tmp/seed.txt")
  comp=$(awk '/^compression: predicted/ { g = $6; sub(/,$/, "", g) } /^compression: largest/ { v = $(NF - 3) }
    END { print (g == 0 && v <= 1.000000001) ? "ok" : "growth " g " largest " v }' "$tmp/seed.txt")
  minpair() {
    awk '!/^#/ { x[++n] = $1; y[n] = $2 }
      END { best = 1e300
            for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) {
              dx = x[i] - x[j]; dy = y[i] - y[j]; r2 = dx * dx + dy * dy; if (r2 < best) best = r2 }
            printf "%.6f %d\n", sqrt(best), n }' "$1"
  }
  t=$(minpair "$tmp/seed/seed2d_tension.dat")
  i0=$(minpair "$tmp/seed/seed2d_initial.dat")
  if [ -n "$rel" ] && awk -v r="$rel" 'BEGIN { exit !(r < 0.05 && r > -0.05) }' && [ "$comp" = ok ] &&
     awk -v a="$t" -v b="$i0" 'BEGIN { split(a, A, " "); split(b, B, " ")
       exit !(A[1] < 0.5 && A[2] == 1600 && B[1] > 0.999999 && B[2] == 1600) }'; then
    echo "PASS: seed2d: tension's measured growth within 5% of the analysis (relative difference $rel), clumped (closest pair $t); compression predicted and measured still"
  else
    echo "FAIL: seed2d: relative difference '$rel' (|.| < 0.05), compression $comp, tension closest pair/count $t, initial $i0"
    cat "$tmp/seed.txt"
  fi
else
  echo "FAIL: seed2d exited with status $?"; cat "$tmp/seed.txt"
fi
