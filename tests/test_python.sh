#!/bin/sh
# test_python.sh: the Python binding (python/sphstab) against the C library.
#   0. its generated part, python/sphstab/_api.json, is what tools/bindgen.py
#      makes of the headers (else: run make bindings), and the check sees a
#      header change: a member and a parameter added to a copy of the
#      headers make the generator's output differ, naming both;
#   1. its structs, constants and prototypes against the headers
#      (tools/bind_api.py: sizes, offsets, kinds, values, argument kinds of
#      every public function; the header's names and the binding's, name for
#      name), with the check's own negative tests: a member added to
#      sphstab_params inside its padding, and a parameter added to a
#      function, must each be reported;
#   2. python/tests/test_api.py: the C programs' numbers, batch = per mode,
#      every status as an exception, the integrator's growth, threads;
#   3. python/tests/test_map.py: strain_map = sphstab-map's CSV, cell for
#      cell;
#   4. the example python/examples/plots.py renders its two figures (into a
#      scratch directory here).
# The package is used uninstalled (PYTHONPATH=python) with the build's
# library (SPHSTAB_LIBRARY=$B/libsphstab.so.2); under make test SANITIZE=1
# that library needs the sanitizer runtimes first in the process, so they
# are preloaded (leak checking off: the interpreter's own allocations are
# not ours).  No bytecode is written into the source tree.
B=${B:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }

top=$(pwd)
export PYTHONPATH=$top/python:$top/python/tests PYTHONDONTWRITEBYTECODE=1 SPHSTAB_LIBRARY=$top/$B/libsphstab.so.2
unset PYTHONHOME
if readelf -d "$B/libsphstab.so.2" 2>/dev/null | grep -q 'libasan'; then
  LD_PRELOAD="$($CC -print-file-name=libasan.so) $($CC -print-file-name=libubsan.so)"
  ASAN_OPTIONS=detect_leaks=0
  export LD_PRELOAD ASAN_OPTIONS
fi
py() { "$PYTHON" "$@"; }

# The probe headers (tests/probe_headers.sh) for the negative tests of 0 and 1.
. tests/probe_headers.sh
probe_headers "$tmp/neg"

# 0. The generated part.
ok=1
gen=python/sphstab/_api.json
if py tools/bindgen.py --check $gen include/sphstab.h > "$tmp/gen.out" 2>&1; then
  echo "PASS: python generated: $gen is what tools/bindgen.py makes of the headers"
else
  fail "$(cat "$tmp/gen.out")"
fi
ok=1
if py tools/bindgen.py --check $gen "$tmp/neg/sphstab.h" > "$tmp/gen.out" 2>&1; then
  fail "negative test: a member and a parameter added to the headers left $gen as the generator makes it"
elif ! grep -q 'struct sphstab_params: changed (+.*probe_member' "$tmp/gen.out" || ! grep -q 'function sphstab_growth_rate: changed (+.*probe' "$tmp/gen.out"; then
  fail "negative test: the added member and parameter are not both named: $(cat "$tmp/gen.out")"
fi
[ $ok = 1 ] && echo "PASS: python generated: a member and a parameter added to the headers are named as what $gen lacks (make test fails until make bindings)"

# 1. The mirror: C truth from the headers, compiled; the binding's listing.
ok=1
layout() { # header-dir out: the C layout listing of the headers in header-dir
  py tools/bind_api.py c-layout "$1"/sphstab/*.h > "$tmp/layout.c" &&
    $CC -std=c99 -I"$1" "$tmp/layout.c" -o "$tmp/layout" && "$tmp/layout" > "$2"
}
if layout include "$tmp/c.layout" && py python/tests/layout.py layout > "$tmp/py.layout"; then
  if py tools/bind_api.py compare "$tmp/c.layout" "$tmp/py.layout" > "$tmp/diff"; then
    n=$(grep -c '^field' "$tmp/c.layout")
    echo "PASS: python mirror: the sizes of $(grep -c '^struct' "$tmp/c.layout") structs, the offset, size and kind of their $n members and $(grep -c '^const' "$tmp/c.layout") constants equal the C headers'"
  else
    fail "python mirror differs from the C headers: $(cat "$tmp/diff")"
  fi
else
  fail "python mirror: could not list the layouts"
fi
py tools/bind_api.py c-sigs include/sphstab/*.h > "$tmp/c.sigs"
py python/tests/layout.py sigs > "$tmp/py.sigs"
if py tools/bind_api.py compare "$tmp/c.sigs" "$tmp/py.sigs" > "$tmp/diff"; then
  echo "PASS: python prototypes: all $(wc -l < "$tmp/c.sigs") public functions bound, argument and return kinds as the headers declare them"
else
  fail "python prototypes differ from the C headers: $(cat "$tmp/diff")"
fi
# The names alone: every function, struct, member and constant of the
# headers is the binding's, and the binding has no other.
py tools/bind_api.py names "$tmp/c.layout" "$tmp/c.sigs" > "$tmp/c.names"
py tools/bind_api.py names "$tmp/py.layout" "$tmp/py.sigs" > "$tmp/py.names"
if cmp -s "$tmp/c.names" "$tmp/py.names" && [ -s "$tmp/c.names" ]; then
  echo "PASS: python names: the headers' $(grep -c '^function' "$tmp/c.names") functions, $(grep -c '^struct' "$tmp/c.names") structs, $(grep -c '^member' "$tmp/c.names") members and $(grep -c '^constant' "$tmp/c.names") constants are the binding's, name for name"
else
  fail "python names differ from the headers' (< header, > binding): $(diff "$tmp/c.names" "$tmp/py.names" | grep '^[<>]' | tr '\n' ' ')"
fi
# The check's negative tests, on the probe headers.
ok=1
if layout "$tmp/neg" "$tmp/neg.layout"; then
  cmp -s "$tmp/neg.layout" "$tmp/c.layout" && fail "negative test: the probe member changed nothing in the C listing"
  if py tools/bind_api.py compare "$tmp/neg.layout" "$tmp/py.layout" > "$tmp/diff"; then
    fail "negative test: a member added to sphstab_params (in its padding) was not noticed"
  elif ! grep -q 'probe_member' "$tmp/diff"; then
    fail "negative test: the added member is not named: $(cat "$tmp/diff")"
  fi
  # The padding really hides it: same size, same offsets of the others.
  [ "$(grep '^struct sphstab_params' "$tmp/neg.layout")" = "$(grep '^struct sphstab_params' "$tmp/c.layout")" ] ||
    fail "negative test: the probe member was meant to fit in padding"
else
  fail "negative test: the modified headers did not compile"
fi
py tools/bind_api.py c-sigs "$tmp/neg"/sphstab/*.h > "$tmp/neg.sigs"
if py tools/bind_api.py compare "$tmp/neg.sigs" "$tmp/py.sigs" > "$tmp/diff"; then
  fail "negative test: a parameter added to sphstab_growth_rate was not noticed"
elif ! grep -q 'sphstab_growth_rate:' "$tmp/diff"; then
  fail "negative test: the changed function is not named: $(cat "$tmp/diff")"
fi
[ $ok = 1 ] && echo "PASS: python mirror check: a member hidden in padding and an added parameter are both reported"

# 2, 3. The binding's own tests (each prints its PASS and FAIL lines).
py python/tests/test_api.py "$B" || echo "FAIL: python/tests/test_api.py exited with status $?"
py python/tests/test_map.py "$B" || echo "FAIL: python/tests/test_map.py exited with status $?"

# 4. The example: both figures written where it is told, nothing else.
ok=1
mkdir "$tmp/fig"
if MPLBACKEND=Agg MPLCONFIGDIR=$tmp/mpl py python/examples/plots.py "$tmp/fig" > "$tmp/ex.out" 2>&1; then
  for f in map.png growth.png; do
    [ -s "$tmp/fig/$f" ] || fail "python/examples/plots.py did not write $f"
  done
  grep -q 'measured' "$tmp/ex.out" || fail "python/examples/plots.py: no measured rate in: $(cat "$tmp/ex.out")"
else
  fail "python/examples/plots.py: $(cat "$tmp/ex.out")"
fi
[ $ok = 1 ] && echo "PASS: python example: the stability map and the simulated growth against the prediction, as PNGs ($(grep measured "$tmp/ex.out"))"

# 5. make bench's programs refuse what they do not know and write nothing
#    (as tests/test_bench_args.sh checks the others).
ok=1
mkdir "$tmp/cwd"

args() { # status pattern program-and-arguments...
  want=$1 pat=$2
  shift 2
  (cd "$tmp/cwd" && "$@" > "$tmp/out" 2>&1)
  rc=$?
  [ "$rc" = "$want" ] && grep -q -- "$pat" "$tmp/out" || fail "$*: status $rc (want $want): $(cat "$tmp/out")"
  [ -z "$(ls -A "$tmp/cwd")" ] || fail "$*: wrote $(ls -A "$tmp/cwd")"
}
args 0 "^Usage: .*bench_pymap MAP.bin" "$top/$B/bench/bench_pymap" --help
args 2 "unknown option '--bogus'" "$top/$B/bench/bench_pymap" --bogus
args 2 "give the map's output file" "$top/$B/bench/bench_pymap"
args 2 "it takes at most" "$top/$B/bench/bench_pymap" a b
args 2 "usage: bench_pymap.py" py "$top/bench/bench_pymap.py" --help=x
args 2 "usage: plots.py" py "$top/python/examples/plots.py" --bogus
[ $ok = 1 ] && echo "PASS: bench_pymap and bench_pymap.py, plots.py: --help, unknown options and missing or extra arguments refused, no file written"

# 5. Without numpy, importing the package names what to install and which
#    Python (numpy is hidden from Debian's interpreter by a None entry in
#    sys.modules, which makes its import fail as a missing module would).
msg=$(py -c "import sys; sys.modules['numpy'] = None; import sphstab" 2>&1)
case "$msg" in
*"sphstab needs numpy"*"apt-get install python3-numpy"*"/usr/bin/python3"*)
  echo "PASS: python: without numpy, import sphstab says to install python3-numpy and use /usr/bin/python3" ;;
*) echo "FAIL: python: without numpy, import sphstab said: $(echo "$msg" | tail -1)" ;;
esac
exit 0
