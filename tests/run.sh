#!/bin/sh
# run.sh: run test programs, count their PASS and FAIL lines, end with "N passed, N failed".
# Usage: tests/run.sh [-w WRAPPER] program...   (WRAPPER e.g. "valgrind -q --error-exitcode=99")
# Inside a git work tree it also fails when the run leaves a file that git
# neither tracks nor ignores (a test writing into the source tree): the
# untracked files before and after are compared, so a developer's own
# untracked files do not count.
wrap=""
if [ "${1:-}" = "-w" ]; then wrap=$2; shift 2; fi
passed=0; failed=0
log=${TMPDIR:-/tmp}/sphstab-test.$$
untracked() { git status --porcelain --untracked-files=all 2>/dev/null | sed -n 's/^?? //p' | LC_ALL=C sort; }
tree=no
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  tree=yes
  untracked > "$log.before"
fi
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
if [ $tree = yes ]; then
  untracked > "$log.after"
  new=$(LC_ALL=C comm -13 "$log.before" "$log.after" | tr '\n' ' ')
  if [ -n "$new" ]; then
    echo "FAIL: the tests left files that git neither tracks nor ignores: $new"
    failed=$((failed + 1))
  fi
  rm -f "$log.before" "$log.after"
fi
rm -f "$log"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
