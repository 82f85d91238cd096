#!/bin/sh
# test_write_errors.sh: every example and tool fails (exit 1, a message on stderr) when its output cannot be written.
#
# Each program runs with its smallest options, once with stdout on
# /dev/null (it must succeed: the failure below is then the write's) and
# once on /dev/full (every write fails with ENOSPC): the second must exit
# with status 1 and say "write error" on stderr.  clump2d also writes
# files: into a directory that does not exist, and into files that are
# symbolic links to /dev/full (a read-only directory would not do: the
# tests may run as root).  sphstab-map has its own checks in
# tests/test_map_cli.sh.  Nothing is written outside a scratch directory.
set -u
B=${B:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

pass() { echo "PASS: $*"; }
fail() { echo "FAIL: $*"; }

# full NAME ARGS...: NAME > /dev/null exits 0 and NAME > /dev/full exits 1
# with "write error" on stderr; prints what went wrong, returns 1 on failure.
full() {
  prog=$1
  shift
  "$B/$prog" "$@" > /dev/null 2> "$tmp/err0"
  rc0=$?
  "$B/$prog" "$@" > /dev/full 2> "$tmp/err"
  rc=$?
  if [ "$rc0" -ne 0 ]; then
    echo "  $prog $* > /dev/null exited $rc0: $(head -c 300 "$tmp/err0")"
    return 1
  fi
  if [ "$rc" -ne 1 ] || ! grep -q "write error" "$tmp/err"; then
    echo "  $prog $* > /dev/full exited $rc, stderr '$(head -c 300 "$tmp/err")'"
    return 1
  fi
  return 0
}

# check NAME "ARGS" "ARGS"...: every argument list of NAME through full.
check() {
  name=$1
  shift
  bad=0
  for args in "$@"; do
    # shellcheck disable=SC2086  # args is a word list on purpose
    full $name $args || bad=$((bad + 1))
  done
  if [ "$bad" -eq 0 ]; then
    pass "$name: $# output paths to /dev/full exit 1 with 'write error', to /dev/null exit 0"
  else
    fail "$name: $bad of $# output paths not reported as write errors"
  fi
}

check examples/fig13 "--help" "--n 7 --time 1 --strains -0.01"
check examples/growth_check "--help" "16"
check examples/readme_example ""
check examples/remedy_figdata "--help" "dtmax --help" "dtmax" "speed" \
  "intervals --axis hdx --lo 1 --hi 1.5" "map --cols 2 --rows 2"
check tools/figdata "kernels" "sigma cubic" "shells cubic 1.3"
check tools/kick "--help" "--n 7 --time 1"
check tools/dehnen_aly "--help" "--nk 2 --dh 2.1"

# clump2d: stdout, a missing directory, and each kind of file it writes
# (the growth history, written at the end, and a snapshot) on /dev/full.
c=$B/examples/clump2d
bad=""
mkdir "$tmp/ok" "$tmp/out" "$tmp/g" "$tmp/s"
"$c" "$tmp/ok" > /dev/null 2> "$tmp/err" || bad="$bad; to a writable directory it exited $? ($(cat "$tmp/err"))"
[ -s "$tmp/ok/clump2d_growth.dat" ] && [ -s "$tmp/ok/clump2d_after.dat" ] || bad="$bad; no files written"
"$c" "$tmp/out" > /dev/full 2> "$tmp/err"
rc=$?
[ $rc -eq 1 ] && grep -q "write error on standard output" "$tmp/err" ||
  bad="$bad; stdout on /dev/full: exit $rc, '$(cat "$tmp/err")'"
"$c" "$tmp/none/sub" > /dev/null 2> "$tmp/err"
rc=$?
[ $rc -eq 1 ] && grep -q "$tmp/none/sub/clump2d_before.dat: No such file" "$tmp/err" ||
  bad="$bad; a missing directory: exit $rc, '$(cat "$tmp/err")'"
ln -s /dev/full "$tmp/g/clump2d_growth.dat"
"$c" "$tmp/g" > /dev/null 2> "$tmp/err"
rc=$?
[ $rc -eq 1 ] && grep -q "clump2d_growth.dat: write error" "$tmp/err" ||
  bad="$bad; clump2d_growth.dat on /dev/full: exit $rc, '$(cat "$tmp/err")'"
ln -s /dev/full "$tmp/s/clump2d_during.dat"
"$c" "$tmp/s" > /dev/null 2> "$tmp/err"
rc=$?
[ $rc -eq 1 ] && grep -q "clump2d_during.dat: write error" "$tmp/err" ||
  bad="$bad; clump2d_during.dat on /dev/full: exit $rc, '$(cat "$tmp/err")'"
if [ -z "$bad" ]; then
  pass "clump2d: stdout, a missing OUTDIR and an output file on /dev/full exit 1 naming what failed; a writable OUTDIR exits 0"
else
  fail "clump2d${bad}"
fi

# python/examples/plots.py (Debian's /usr/bin/python3 with numpy and
# matplotlib, as tests/test_python.sh runs it): stdout on /dev/full, and
# its first figure written through a link to /dev/full.
PY=${PYTHON:-/usr/bin/python3}
bad=""
mkdir "$tmp/py" "$tmp/pyf"
ln -s /dev/full "$tmp/pyf/map.png"
export PYTHONPATH="$(pwd)/python" PYTHONDONTWRITEBYTECODE=1 SPHSTAB_LIBRARY="$(pwd)/$B/libsphstab.so.2"
if readelf -d "$B/libsphstab.so.2" 2>/dev/null | grep -q 'libasan'; then
  LD_PRELOAD="$(${CC:-cc} -print-file-name=libasan.so) $(${CC:-cc} -print-file-name=libubsan.so)"
  ASAN_OPTIONS=detect_leaks=0
  export LD_PRELOAD ASAN_OPTIONS
fi
"$PY" python/examples/plots.py "$tmp/py" > /dev/full 2> "$tmp/err"
rc=$?
[ $rc -eq 1 ] && grep -q "^plots.py: standard output: write error" "$tmp/err" && ! grep -q Traceback "$tmp/err" ||
  bad="$bad; stdout on /dev/full: exit $rc, '$(head -c 300 "$tmp/err")'"
"$PY" python/examples/plots.py "$tmp/pyf" > /dev/null 2> "$tmp/err"
rc=$?
[ $rc -eq 1 ] && grep -q "map.png: write error" "$tmp/err" && ! grep -q Traceback "$tmp/err" ||
  bad="$bad; map.png on /dev/full: exit $rc, '$(head -c 300 "$tmp/err")'"
unset LD_PRELOAD ASAN_OPTIONS
if [ -z "$bad" ]; then
  pass "python/examples/plots.py: stdout and a figure on /dev/full exit 1 with one line naming what failed, no traceback"
else
  fail "python/examples/plots.py${bad}"
fi

# Every program of examples/ and tools/ is covered here (sphstab-map, in
# sphstab-map/, by tests/test_map_cli.sh), so that a new one cannot skip the check.
missing=""
for f in examples/*.c tools/*.c; do
  n=$(basename "$f" .c)
  grep -q "^check [a-z]*/$n \|^c=\$B/examples/$n\$" "$0" || missing="$missing $f"
done
if [ -z "$missing" ]; then
  pass "every program of examples/ and tools/ has its write errors checked"
else
  fail "programs whose write errors nothing checks:$missing"
fi
