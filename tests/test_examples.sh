#!/bin/sh
# test_examples.sh: run examples/fig13 and examples/growth_check and check their output.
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
