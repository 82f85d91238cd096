#!/bin/sh
# clang_paths.sh: tests/test_batch.c (the batch calls against the per-mode calls bit for bit, on every vector path the CPU runs) with the library and the test built by clang, for make check-deep.
#
# clang contracts a * b + c into one fused multiply-add by default where the
# target has FMA (the AVX2 and AVX-512 paths of lib/analysis/shells_batch.c),
# so that those paths' bits would differ from the portable path's and from
# the per-mode calls'; the Makefile's -ffp-contract=off (LIB_CFLAGS) keeps
# them the same, as gcc's ISO C mode does.  Without that flag 16 of
# test_batch's 98016 1D checks fail here (AVX-512).  The build goes to
# $B/clang (make's B, build by default).  Without clang the script says
# SKIP, which tests/run.sh counts neither way.
set -u
B=${B:-build}
CLANG=${CLANG:-clang}
if ! command -v "$CLANG" > /dev/null 2>&1; then
  echo "SKIP: clang_paths: no $CLANG on PATH"
  exit 0
fi
if ! make --no-print-directory -j2 B="$B/clang" CC="$CLANG" "$B/clang/tests/test_batch" > "$B/clang-build.log" 2>&1; then
  echo "FAIL: clang_paths: the clang build failed (its log: $B/clang-build.log)"
  tail -5 "$B/clang-build.log"
  exit 1
fi
"$B/clang/tests/test_batch"
