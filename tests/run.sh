#!/bin/sh
# run.sh: run test programs, count their PASS and FAIL lines, end with "N passed, N failed".
# Usage: tests/run.sh [-w WRAPPER] program...   (WRAPPER e.g. "valgrind -q --error-exitcode=99")
# A program is a path, or a path and its options as one word
# ("build/tests/test_nd_jacobian --full": make check-full's tiers).
# Inside a git work tree it also fails when the run leaves a file that git
# neither tracks nor ignores (a test writing into the source tree): the
# untracked files before and after are compared, so a developer's own
# untracked files do not count.
# Tests run TEST_JOBS at a time (default: the number of cores), each
# claimed by the first free worker (mkdir is atomic); their output is
# printed in the order given, each test's as soon as it and those before it
# have finished.  With TEST_TIMES=1 each test's wall time (whole seconds)
# goes to stderr as "time: N s  test", for keeping the tiers in budget.
wrap=""
if [ "${1:-}" = "-w" ]; then wrap=$2; shift 2; fi
passed=0; failed=0
log=${TMPDIR:-/tmp}/sphstab-test.$$
work=$(mktemp -d "${TMPDIR:-/tmp}/sphstab-run.XXXXXX")
trap 'rm -rf "$work"' EXIT
jobs=${TEST_JOBS:-$(nproc 2>/dev/null || echo 1)}
untracked() { git status --porcelain --untracked-files=all 2>/dev/null | sed -n 's/^?? //p' | LC_ALL=C sort; }
tree=no
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  tree=yes
  untracked > "$log.before"
fi
worker() {
  i=0
  for t in "$@"; do
    i=$((i + 1))
    mkdir "$work/claim.$i" 2>/dev/null || continue
    t0=$(date +%s)
    # $t unquoted: a path and its options split into words.
    case "${t%% *}" in
    *.sh) sh $t > "$work/log.$i" 2>&1 ;;
    *) $wrap $t > "$work/log.$i" 2>&1 ;;
    esac
    rc=$?
    echo $(($(date +%s) - t0)) > "$work/time.$i"
    echo $rc > "$work/rc.$i.tmp" && mv "$work/rc.$i.tmp" "$work/rc.$i"
  done
}
w=0
while [ $w -lt "$jobs" ]; do
  worker "$@" &
  w=$((w + 1))
done
i=0
for t in "$@"; do
  i=$((i + 1))
  name=$(basename "$t")
  while [ ! -e "$work/rc.$i" ]; do sleep 1; done
  rc=$(cat "$work/rc.$i")
  [ "${TEST_TIMES:-0}" != 1 ] || echo "time: $(cat "$work/time.$i") s  $t" >&2
  cat "$work/log.$i"
  p=$(grep -c '^PASS: ' "$work/log.$i")
  f=$(grep -c '^FAIL: ' "$work/log.$i")
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
    echo "FAIL: $name exited with status $rc"
    f=1
  fi
  passed=$((passed + p)); failed=$((failed + f))
done
wait
if [ $tree = yes ]; then
  untracked > "$log.after"
  new=$(LC_ALL=C comm -13 "$log.before" "$log.after" | tr '\n' ' ')
  if [ -n "$new" ]; then
    echo "FAIL: the tests left files that git neither tracks nor ignores: $new"
    failed=$((failed + 1))
  fi
  rm -f "$log.before" "$log.after"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
