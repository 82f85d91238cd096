#!/bin/sh
# test_bench_args.sh: the benchmark programs refuse what they do not know.
# Each of bench/bench_*.c takes output file names only: --help prints the
# usage and exits 0, an unknown option, an empty name or too many arguments
# exit 2 with the reason on stderr, and none of them writes any file (each
# runs in an empty scratch directory, which must stay empty).  The programs
# exit before any benchmark starts, so this takes milliseconds.
B=${B:-build}
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1 n=0
fail() { echo "FAIL: $1"; ok=0; }
# expect PROGRAM STATUS PATTERN ARG...: the exit status, a line matching
# PATTERN (on stdout for status 0, stderr otherwise), nothing written.
expect() {
  prog=$1 want=$2 pat=$3
  shift 3
  mkdir "$tmp/cwd"
  (cd "$tmp/cwd" && "$top/$B/bench/$prog" "$@" > "$tmp/out" 2> "$tmp/err")
  rc=$?
  n=$((n + 1))
  if [ "$want" = 0 ]; then where="$tmp/out"; else where="$tmp/err"; fi
  if [ "$rc" != "$want" ]; then
    fail "$prog $*: exit status $rc, want $want"
  elif ! grep -q -- "$pat" "$where"; then
    fail "$prog $*: no line matching '$pat' in: $(cat "$tmp/out" "$tmp/err")"
  elif [ -n "$(ls -A "$tmp/cwd")" ]; then
    fail "$prog $*: wrote $(ls -A "$tmp/cwd")"
  fi
  rm -rf "$tmp/cwd"
}
for p in bench_map bench_error_time bench_sim bench_nd bench_mapcost; do
  [ -x "$B/bench/$p" ] || { fail "$B/bench/$p is not built"; continue; }
  expect $p 0 "^Usage: .*$p" --help
  expect $p 2 "unknown option '--bogus'" --bogus
  expect $p 2 "unknown option '-o'" -o out.tsv
  expect $p 2 "unknown option '--help=x'" --help=x
  expect $p 2 "empty file name" ""
  expect $p 2 "unknown option '--bogus'" out.tsv --bogus
  expect $p 2 "it takes at most" a b c d
done
[ $ok = 1 ] && echo "PASS: bench programs: --help, unknown options, empty names and extra arguments refused, no file written ($n runs)"
