#!/bin/sh
# run.sh: run test programs, count their PASS and FAIL lines, end with "N passed, N failed".
# Usage: tests/run.sh [-w WRAPPER] program...   (WRAPPER e.g. "valgrind -q --error-exitcode=99")
wrap=""
if [ "${1:-}" = "-w" ]; then wrap=$2; shift 2; fi
passed=0; failed=0
log=${TMPDIR:-/tmp}/sphstab-test.$$
for t in "$@"; do
  name=$(basename "$t")
  case "$t" in
  *.sh) sh "$t" > "$log" 2>&1 ;;
  *) $wrap "$t" > "$log" 2>&1 ;;
  esac
  rc=$?
  cat "$log"
  p=$(grep -c '^PASS: ' "$log")
  f=$(grep -c '^FAIL: ' "$log")
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
    echo "FAIL: $name exited with status $rc"
    f=1
  fi
  passed=$((passed + p)); failed=$((failed + f))
done
rm -f "$log"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
