#!/bin/sh
# test_dehnen_aly_docs.sh: docs/theory.md 17.3 (Dehnen & Aly's pairing instability) against the test that measures it.
# 1. The section's command block (build/tests/test_nd_dehnen_aly, the ranges
#    of h_DA with N_H and the unstable band of each range) is rerun and its
#    output compared with the text, line for line.
# 2. Every number of the prose after the block is one the block prints (an
#    N_H, a |k| d_nn, Dehnen & Aly's), or a closed form recomputed here:
#    their "55" as h_DA / d_nn = 1.151 for the cubic, from
#    N_H = (4 pi / 3) sqrt 2 (2 h / d_nn)^3 and h_DA / h = sqrt(6/5) (the
#    cubic's 2 sigma; tests/test_nd_dehnen_aly.c holds the library's value
#    against the oracle), to the 3 decimals shown; or a section number or
#    the old scan's end, named below.
B=${B:-build}
T=$B/tests/test_nd_dehnen_aly
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS: dehnen-aly docs: $*"; }
fail() { echo "FAIL: dehnen-aly docs: $*"; }
[ -x "$T" ] || { fail "$T is not built"; exit 1; }

awk '/^### 17.3/ { on = 1; next } /^### / { on = 0 } on' docs/theory.md > "$tmp/s89"
# The block: its "$ " line is the command, the lines up to the fence its output.
awk '/^```/ { n++; next } n == 1 && /^\$ / { print substr($0, 3) > "'"$tmp"'/cmd"; next } n == 1 { print > "'"$tmp"'/want" }' "$tmp/s89"
if [ ! -s "$tmp/cmd" ] || [ ! -s "$tmp/want" ]; then
  fail "no command block in theory.md 17.3"
  exit 0
fi
sed "s#build/tests/#$B/tests/#g" "$tmp/cmd" > "$tmp/run"
sh "$tmp/run" > "$tmp/got" 2>&1
if cmp -s "$tmp/got" "$tmp/want"; then
  pass "theory.md 17.3's block is what $(cat "$tmp/cmd") prints ($(wc -l < "$tmp/want") lines)"
else
  fail "theory.md 17.3's block differs from the test's output: $(diff "$tmp/want" "$tmp/got" | head -8)"
fi

# The prose after the block.
awk '/^```/ { n++; next } n >= 2' "$tmp/s89" | tr '\n' ' ' > "$tmp/prose"
da55=$(awk 'BEGIN { c = 4 * atan2(0, -1) / 3 * sqrt(2); printf "%.3f", sqrt(1.2) * (55 / c) ^ (1 / 3) / 2 }')
# Numbers of the output (ranges split at '-'), and those named here: 17.1
# (a section), 6 (the old scan's end), 2, 4 and 6 of the kernels' names
# (C2, C4, C6 are preceded by a letter and not taken), 110 (a direction).
tr -c '0-9.\n' ' ' < "$tmp/got" | tr ' ' '\n' | sed 's/\.$//' | grep -v '^$' | sort -u > "$tmp/known"
printf '%s\n' 17.1 6 "$da55" 110 3 2 >> "$tmp/known"
missing=""
for x in $(grep -o '[^A-Za-z0-9._][0-9][0-9.]*' "$tmp/prose" | sed 's/^.//; s/\.$//'); do
  grep -qx "$x" "$tmp/known" || missing="$missing $x"
done
if [ -z "$missing" ]; then
  pass "every number of theory.md 17.3's prose after the block is one the test prints or a closed form (their N_H 55 is h_DA $da55)"
else
  fail "numbers in theory.md 17.3's prose that the test does not print:$missing"
fi
