#!/bin/sh
# test_python_fuzz.sh: python/tests/fuzz_api.py, the randomised driver of the Python binding: every
# public function and method with wrong types, negative, huge and non-integral counts, wrong out=
# arrays and scenes made stale by set_params must answer or raise sphstab.Error, TypeError,
# ValueError, IndexError or OverflowError (its own PASS and FAIL lines; FUZZ_CALLS calls, default
# 2000, for each seed of FUZZ_SEEDS, default 2385 and 7: seed 7 found a read beyond cell_cost's
# mode that 2385 does not reach).  Under make test SANITIZE=1 and make test-python-asan the library carries ASan
# and UBSan, whose runtimes are preloaded into the interpreter (as tests/test_python.sh does):
# a report aborts the run, and any report on its standard error fails the test even if the run
# went on.  ASAN_OPTIONS: leak checking off (the interpreter's own allocations are not ours), and
# allocator_may_return_null=1, so that an allocation the address space cannot hold (Simulation(2^40))
# returns NULL, as the C library's malloc does and the library answers with ENOMEM, instead of
# ASan's allocation-size-too-big abort.
B=${B:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
top=$(pwd)
export PYTHONPATH=$top/python:$top/python/tests PYTHONDONTWRITEBYTECODE=1 SPHSTAB_LIBRARY=$top/$B/libsphstab.so.2
unset PYTHONHOME
if readelf -d "$B/libsphstab.so.2" 2>/dev/null | grep -q 'libasan'; then
  LD_PRELOAD="$($CC -print-file-name=libasan.so) $($CC -print-file-name=libubsan.so)"
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1
  export LD_PRELOAD ASAN_OPTIONS
fi
for seed in ${FUZZ_SEEDS:-2385 7}; do
  "$PYTHON" python/tests/fuzz_api.py --seed "$seed" --calls "${FUZZ_CALLS:-2000}" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  cat "$tmp/out"
  if grep -q -e 'ERROR: AddressSanitizer' -e 'runtime error:' -e 'ERROR: LeakSanitizer' "$tmp/err"; then
    echo "FAIL: python fuzz (seed $seed): a sanitizer report (exit status $rc):"
    grep -v 'WARNING: AddressSanitizer failed to allocate' "$tmp/err" | head -40 | sed 's/^/  /'
  elif [ $rc -ne 0 ] && ! grep -q '^FAIL: ' "$tmp/out"; then
    echo "FAIL: python/tests/fuzz_api.py --seed $seed exited with status $rc: $(tail -20 "$tmp/err")"
  fi
done
exit 0
