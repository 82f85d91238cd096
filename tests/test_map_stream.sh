#!/bin/sh
# test_map_stream.sh: sphstab-map's CSV written as its rows are computed: the same bytes as with
# --no-overlap (every cell before the first row) on 1 to 3 threads, every format the same bytes on
# any threads, a full disk an error with a message (also mid-map), a failing map its message.
#
# --no-overlap keeps the order of 0.3 (sphstab_map_eval, then the rows); the default hands the
# rows to the library's hand-over thread (sphstab_map_eval_rows) as they are finished, so the two
# must give the same bytes (cmp, no tolerance) for every map kind, with and without the remedy's
# columns.  tests/test_map_stream.c holds the library's records the same.
set -u
B=${B:-build}
M=$B/sphstab-map
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; }

# 1. The CSV: the same bytes streamed and not, on 1, 2 and 3 threads.
bad=""
n=0
for args in "--map theta --show growth --cols 37 --rows 301" \
  "--cols 23 --rows 9" \
  "--map strain --hdx 0.8:2.5 --cols 7 --rows 3 --strain -0.05:0.05 --as-epsilon 0.2 --with-remedy" \
  "--map kernel --cols 6" \
  "--map zone --dim 2 --lattice square --density summation --cols 9 --rows 40" \
  "--map theta --theta-range 0:1 --cols 3 --rows 1" \
  "--map as-epsilon --cols 5 --rows 4"; do
  "$M" $args --format csv --no-overlap --threads 1 > "$tmp/ref" 2> "$tmp/err" ||
    bad="$bad [$args: --no-overlap exited $?: $(head -c 200 "$tmp/err")]"
  for t in 1 2 3; do
    n=$((n + 1))
    "$M" $args --format csv --threads "$t" > "$tmp/out" 2> "$tmp/err" ||
      bad="$bad [$args --threads $t exited $?]"
    cmp -s "$tmp/ref" "$tmp/out" || bad="$bad [$args --threads $t: $(cmp "$tmp/ref" "$tmp/out" 2>&1)]"
  done
  [ -s "$tmp/ref" ] || bad="$bad [$args: no CSV]"
done
if [ -z "$bad" ]; then
  pass "the CSV of 7 maps streamed as with --no-overlap, byte for byte, on 1 to 3 threads ($n runs)"
else
  fail "CSV streamed against --no-overlap:$bad"
fi

# 2. Every format: the same bytes on 1 and 3 threads, with and without --no-overlap.
bad=""
for f in term matrix csv; do
  "$M" --map theta --show growth --cols 31 --rows 17 --format "$f" --color never --threads 1 > "$tmp/ref"
  for extra in "--threads 3" "--threads 2 --no-overlap"; do
    "$M" --map theta --show growth --cols 31 --rows 17 --format "$f" --color never $extra > "$tmp/out"
    cmp -s "$tmp/ref" "$tmp/out" || bad="$bad [$f $extra]"
  done
done
if [ -z "$bad" ]; then
  pass "term, matrix and csv: the same bytes on 1 and 3 threads and with --no-overlap"
else
  fail "formats differ:$bad"
fi

# 3. A full disk: exit 1 and "write error: No space left on device", on any threads, also when
# the map is large enough for the writer to fail while later rows compute.
bad=""
for args in "--map theta --cols 301 --rows 400 --threads 1" "--map theta --cols 301 --rows 400 --threads 2" \
  "--cols 5 --rows 3 --threads 2" "--map theta --cols 301 --rows 400 --no-overlap"; do
  "$M" $args --format csv > /dev/full 2> "$tmp/err"
  rc=$?
  if [ "$rc" -ne 1 ] || ! grep -q "write error on standard output: No space left on device" "$tmp/err"; then
    bad="$bad [$args: exit $rc, '$(head -c 200 "$tmp/err")']"
  fi
done
if [ -z "$bad" ]; then
  pass "the CSV to /dev/full: exit 1, 'write error on standard output: No space left on device'"
else
  fail "/dev/full:$bad"
fi

# 4. A map whose cells fail (h/dx beyond the kernel's limit, past the check: the check refuses
# it first) still names the cell; and a closed pipe ends the program without a hang.
"$M" --map theta --hdx 0.8:3 --cols 300 --rows 400 --format csv 2> "$tmp/err" | head -c 1000 > "$tmp/head"
rc=$?
if [ "$rc" -eq 0 ] && [ "$(wc -c < "$tmp/head")" -eq 1000 ]; then
  pass "the CSV into a pipe closed after 1000 bytes: the program ends"
else
  fail "closed pipe: head exit $rc, $(wc -c < "$tmp/head") bytes"
fi
if "$M" --map theta --hdx 2000:2100 --cols 5 --rows 70 --format csv > "$tmp/out" 2> "$tmp/err"; then
  fail "h/dx 2000:2100 exited 0"
elif grep -q "h/dx" "$tmp/err"; then
  pass "a refused map: exit status and message ($(head -c 120 "$tmp/err"))"
else
  fail "h/dx 2000:2100: '$(head -c 200 "$tmp/err")'"
fi
