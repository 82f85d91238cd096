#!/bin/sh
# against020.sh: the reliability tests of the edges (the general eigen path at any dt, the EOS's units, long-wave bands, scale-free integration, validation, work limits, messages, counts) of this tree, run against release 0.2.0, where each must fail (a demonstration: make check-against-020, never make test or CI).
# Usage: tests/against020.sh   (environment: CC, FC, PYTHON, MAP_TIMEOUT; from the top of the tree)
#
# What it shows: each of these property tests fails on 0.2.0 (commit
# 77cc7f0), and which of its checks fail there.  0.2.0 is taken from
# this clone's history with git archive into a temporary folder and built
# there by its own Makefile, as bench/against020.sh does; the working tree is
# not touched.  Then, for each test:
#   - the C tests (test_general_roots, test_eos_units, test_long_wave_band,
#     test_sim_scales, test_plan_validation, test_intervals_budget): this
#     tree's source and tests/*.h compiled with 0.2.0's include/ and
#     tests/against020/compat020.h forced in (what 0.2.0 lacks: the solid's
#     two fields, EPEC, SPHSTAB_DENSITY_DEFAULT and two prestress helpers,
#     each refused as a library without them would refuse it), linked to
#     0.2.0's libsphstab.a;
#   - tests/test_map_cli.sh with B pointing at a folder whose sphstab-map runs
#     0.2.0's build/examples/stability_map (the program's old name replaced by
#     the new one in its messages, so that what a message says is compared, not
#     the name; a map still running after MAP_TIMEOUT s, default 20, is stopped:
#     0.2.0 accepts maps that would take days).  The reliability checks there are
#     16 (--report --dt/--cfl 1e300 names the option given) and 18 (the work
#     limit in 2D/3D); the other checks of the script test later features
#     and are listed but not counted;
#   - python/tests (test_api.py, and fuzz_api.py as tests/test_python_fuzz.sh
#     runs it) with this tree's binding and SPHSTAB_LIBRARY set to 0.2.0's
#     shared library, when the binding loads it (it does not: it refuses a
#     library that lacks the functions it binds, and its sphstab_params is not
#     0.2.0's; the reason is printed);
#   - fortran/tests/test_counts.f90 against 0.2.0's module fortran/sphstab.f90
#     (whose types are 0.2.0's) and shared library, without its map_eval
#     and struct-size checks (0.2.0 has no sphstab_map_plan_alloc,
#     sphstab_map_eval or _size calls, and its struct no size).
# For each it prints the FAIL lines and the number of failed checks, then a
# summary line.  Exit status 0 when no listed test passes on 0.2.0, 1 when one
# does (named), 2 when 0.2.0 cannot be built.  About a minute and a half of CPU
# time on two cores, most of it the two map checks' timeouts.
set -u
CC=${CC:-cc}
FC=${FC:-gfortran}
PYTHON=${PYTHON:-/usr/bin/python3}
MAP_TIMEOUT=${MAP_TIMEOUT:-20}
rel=77cc7f00ad08cb601d0b609046dc3ee38b6e8a74
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
v=$tmp/v020

if ! git cat-file -e "$rel^{commit}" 2> /dev/null; then
  echo "against020: this copy of the source has no git history holding 0.2.0 (commit 77cc7f0)"
  exit 2
fi
echo "against020: building 0.2.0 (77cc7f0) from this clone's history in $v ..."
mkdir -p "$v"
git archive "$rel" | tar -x -C "$v"
if ! make -C "$v" -j2 lib build/examples/stability_map > "$tmp/build.log" 2>&1; then
  echo "against020: 0.2.0 did not build here:"
  tail -20 "$tmp/build.log"
  exit 2
fi
PKG_CFLAGS=$(sed -n 's/^PKG_CFLAGS := //p' "$v/build/config.mk")
PKG_LIBS=$(sed -n 's/^PKG_LIBS := //p' "$v/build/config.mk")
so=$v/build/libsphstab.so.0.2.0

nfail=0 npass=0 nnot=0 passed="" notrun="" table=""
# verdict NAME STATUS COUNT: record one test's result (STATUS fail, pass or notrun).
verdict() {
  case $2 in
  fail) nfail=$((nfail + 1)) ;;
  pass)
    npass=$((npass + 1))
    passed="$passed $1"
    ;;
  *)
    nnot=$((nnot + 1))
    notrun="$notrun $1"
    ;;
  esac
  table="$table$(printf '  %-22s %s' "$1" "$3")
"
}
# checks LOG: the failed checks of tests/check.h's FAIL lines, summed.
checks() { sed -n 's/^FAIL: .*(\([0-9]*\) of [0-9]* checks failed)$/\1/p' "$1" | awk '{ s += $1 } END { print s + 0 }'; }
# show LOG: the PASS and FAIL lines of a run (PASS lines shortened to their name).
show() { grep -e '^PASS: ' -e '^FAIL: ' "$1" | sed 's/^PASS: \(.*\) ([0-9]* checks, worst .*/PASS: \1/' | cut -c1-240 | sed 's/^/    /'; }

# The C tests.
for t in general_roots eos_units long_wave_band sim_scales plan_validation intervals_budget; do
  name=test_$t
  echo "== $name"
  # shellcheck disable=SC2086
  if ! $CC -std=c99 -O2 -fms-extensions -Wno-microsoft -include tests/against020/compat020.h \
    -Itests -I"$v/include" $PKG_CFLAGS "tests/$name.c" -o "$tmp/$name" "$v/build/libsphstab.a" \
    $PKG_LIBS -lm -lpthread > "$tmp/$name.cc" 2>&1; then
    echo "  cannot build on 0.2.0: $(grep -m 3 'error' "$tmp/$name.cc" | tr '\n' ' ')"
    verdict $name notrun "cannot build: $(grep -m 1 'error' "$tmp/$name.cc" | sed 's/.*error: //')"
    continue
  fi
  "$tmp/$name" > "$tmp/$name.log" 2>&1
  rc=$?
  show "$tmp/$name.log"
  f=$(grep -c '^FAIL: ' "$tmp/$name.log")
  p=$(grep -c '^PASS: ' "$tmp/$name.log")
  c=$(checks "$tmp/$name.log")
  if [ "$f" -gt 0 ] || [ $rc -ne 0 ]; then
    verdict $name fail "FAIL: $f of $((f + p)) tests, $c failed checks (exit status $rc)"
  else
    verdict $name pass "passes on 0.2.0 ($p tests)"
  fi
done

echo "  (compat020.h refuses every solid: test_general_roots' 'random solids' (1 check, no solid planned)"
echo "   and test_sim_scales' '0 of the N scenes run are solids' (1 check) fail for that reason alone)"

# The map program's messages and work limit.
echo "== test_map_cli.sh (checks 16 and 18 are the reliability checks)"
mkdir -p "$tmp/mapbin"
cat > "$tmp/mapbin/sphstab-map" << EOF
#!/bin/sh
# 0.2.0's stability_map under this tree's name, stopped after $MAP_TIMEOUT s.
err=\$(mktemp)
timeout $MAP_TIMEOUT "$v/build/examples/stability_map" "\$@" 2> "\$err"
rc=\$?
sed 's/stability_map/sphstab-map/g' "\$err" >&2
rm -f "\$err"
exit \$rc
EOF
chmod +x "$tmp/mapbin/sphstab-map"
B=$tmp/mapbin sh tests/test_map_cli.sh > "$tmp/map.log" 2>&1
grep -e '^PASS: ' -e '^FAIL: ' "$tmp/map.log" | cut -c1-160 | sed 's/^/    /'
m16=$(grep -c -e '^FAIL: manners:' "$tmp/map.log")
m18=$(grep -c -e '^FAIL: work limit in 2D/3D' "$tmp/map.log")
"$tmp/mapbin/sphstab-map" --report --dt 1e300 > /dev/null 2> "$tmp/dt.err"
echo "  0.2.0 on --report --dt 1e300: $(head -1 "$tmp/dt.err" | cut -c1-150)"
if [ "$m16" -gt 0 ] || [ "$m18" -gt 0 ]; then
  verdict test_map_cli.sh fail "FAIL: the reliability checks: 16 (--dt 1e300 names --dt) $([ "$m16" -gt 0 ] && echo FAIL || echo PASS), 18 (work limit 2D/3D) $([ "$m18" -gt 0 ] && echo FAIL || echo PASS); $(grep -c '^FAIL: ' "$tmp/map.log") of $(grep -c -e '^FAIL: ' -e '^PASS: ' "$tmp/map.log") checks of the script"
else
  verdict test_map_cli.sh pass "checks 16 and 18 pass on 0.2.0"
fi

# The Python binding's tests, if this tree's binding loads 0.2.0's library.
echo "== python/tests"
export PYTHONDONTWRITEBYTECODE=1
if PYTHONPATH=$top/python:$top/python/tests SPHSTAB_LIBRARY=$so "$PYTHON" -c 'import sphstab' > "$tmp/py.err" 2>&1; then
  for t in test_api fuzz_api; do
    if [ $t = test_api ]; then
      PYTHONPATH=$top/python:$top/python/tests SPHSTAB_LIBRARY=$so "$PYTHON" python/tests/test_api.py "$v/build" > "$tmp/$t.log" 2>&1
    else
      PYTHONPATH=$top/python:$top/python/tests SPHSTAB_LIBRARY=$so "$PYTHON" python/tests/fuzz_api.py --seed 2385 --calls 2000 > "$tmp/$t.log" 2>&1
    fi
    rc=$?
    show "$tmp/$t.log"
    f=$(grep -c '^FAIL: ' "$tmp/$t.log")
    if [ "$f" -gt 0 ] || [ $rc -ne 0 ]; then
      verdict "python $t" fail "FAIL: $f FAIL lines (exit status $rc)"
    else
      verdict "python $t" pass "passes on 0.2.0"
    fi
  done
else
  why=$(tail -1 "$tmp/py.err" | cut -c1-300)
  echo "  cannot run: this tree's binding does not load 0.2.0's library: $why ..."
  verdict "python/tests" notrun "cannot run: the binding refuses 0.2.0's library at import ($(tail -1 "$tmp/py.err" | sed 's/.* lacks \([^,]*\), \([^,]*\),.*/lacks \1, \2, .../'))"
  verdict "python fuzz_api.py" notrun "cannot run: the same import"
fi

# The Fortran module's counts.
echo "== fortran/tests/test_counts.f90 (without its map_eval and struct-size checks)"
if command -v "$FC" > /dev/null 2>&1; then
  mkdir -p "$tmp/f"
  sed -e '/type(sphstab_map_/d' -e '/! sphstab_map_eval(count = -1)/,/call sphstab_map_plan_free(mp)/d' \
    -e '/! The struct sizes/,/params_init_size(c_sizeof(q)): OK/d' \
    fortran/tests/test_counts.f90 > "$tmp/f/test_counts.f90"
  if (cd "$tmp/f" && $FC -std=f2003 -c "$v/fortran/sphstab.f90" -o sphstab.o &&
    $FC -std=f2008 test_counts.f90 sphstab.o -o test_counts "$so" -Wl,-rpath,"$v/build") > "$tmp/f/fc.log" 2>&1; then
    "$tmp/f/test_counts" > "$tmp/f/out" 2>&1
    rc=$?
    show "$tmp/f/out"
    f=$(grep -c '^FAIL: ' "$tmp/f/out")
    if [ $rc -ne 0 ] && [ "$f" -eq 0 ]; then
      at=$(grep ' in sphstab_' "$tmp/f/out" | tail -1 | sed 's/.* in \(sphstab_[a-z_0-9]*\).*/\1/')
      echo "    FAIL: test_counts exited with status $rc${at:+ (a crash in $at)}"
      verdict test_counts.f90 fail "FAIL: exit status $rc${at:+, a crash in $at}, before its PASS/FAIL line"
    elif [ "$f" -gt 0 ]; then
      verdict test_counts.f90 fail "FAIL: $(grep -c '^  failed: ' "$tmp/f/out") failed checks"
    else
      verdict test_counts.f90 pass "passes on 0.2.0"
    fi
  else
    echo "  cannot build on 0.2.0: $(head -5 "$tmp/f/fc.log")"
    verdict test_counts.f90 notrun "cannot build: $(grep -m 1 -i error "$tmp/f/fc.log")"
  fi
else
  verdict test_counts.f90 notrun "not run: no $FC"
fi

echo "== on 0.2.0 (77cc7f0):"
printf '%s' "$table"
echo "against020: $nfail fail on 0.2.0, $npass pass there${passed:+ (}${passed# }${passed:+)}, $nnot cannot run there${notrun:+ (}${notrun# }${notrun:+)}"
[ "$npass" -eq 0 ]
