#!/bin/sh
# test_fortran.sh: the Fortran module fortran/sphstab.f90 with gfortran.
#   0. its generated part, fortran/sphstab_api.inc, is what tools/bindgen.py
#      makes of the headers (else: run make bindings), and the check sees a
#      header change: a member and a parameter added to a copy of the
#      headers make the generator's output differ, naming both;
#   1. it compiles as Fortran 2003 without a warning;
#   2. its mirror of the C structs and constants: a Fortran program
#      generated from the module's own type definitions prints each type's
#      storage size and each component's c_loc offset, size and kind
#      (tools/bind_api.py f-layout), compared with a C program printing
#      sizeof, offsetof and the constants of the headers; the argument
#      kinds of every bind(C) interface against the header's prototype;
#      and the header's names against the module's, name for name;
#   3. the check's negative tests: a member added to sphstab_params inside
#      its padding (no size or offset changes), a mirror missing a
#      component, and an interface passing a value argument by reference
#      must each be reported, by name;
#   4. fortran/tests/test_calls.f90 (its own PASS and FAIL lines), and its
#      numbers against sphstab-map --report to the bit; fortran/tests/
#      test_counts.f90: a negative count refused (EINVAL) by every entry
#      point that takes one;
#   5. the examples: fortran/examples/check_setup.f90 against the report
#      and its refusal of a bad argument; fortran/examples/readme.f90
#      prints exactly what the C readme_example prints (tests/readme_check.sh).
# Programs link the build's shared library with an rpath (under make test
# SANITIZE=1 with the sanitizers, whose runtime must come first).
B=${B:-build}
FC=${FC:-gfortran}
CC=${CC:-cc}
PYTHON=${PYTHON:-/usr/bin/python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $1"; ok=0; }
top=$(pwd)
libdir=$(cd "$B" && pwd)
san=""
if readelf -d "$B/libsphstab.so.2" 2>/dev/null | grep -q 'libasan'; then
  san="-fsanitize=address,undefined"
  ASAN_OPTIONS=detect_leaks=0 # gfortran's runtime keeps its unit buffers
  export ASAN_OPTIONS
fi
FFLAGS="-Wall -Wextra -pedantic -Werror -g $san"
link() { # out source...: a program against the module and the shared library
  out=$1
  shift
  $FC -std=f2008 $FFLAGS -Wno-compare-reals -I"$tmp/mod" -J"$tmp/mod" "$@" "$tmp/mod/sphstab.o" -o "$out" \
    -L"$libdir" -lsphstab -Wl,-rpath,"$libdir" > "$tmp/fc.log" 2>&1 || { cat "$tmp/fc.log"; return 1; }
}

# The probe headers (tests/probe_headers.sh) for the negative tests of 0 and 3.
. tests/probe_headers.sh
probe_headers "$tmp/neg"

# 0. The generated part.
ok=1
gen=fortran/sphstab_api.inc
if "$PYTHON" tools/bindgen.py --check $gen include/sphstab.h > "$tmp/gen.out" 2>&1; then
  echo "PASS: fortran generated: $gen is what tools/bindgen.py makes of the headers"
else
  fail "$(cat "$tmp/gen.out")"
fi
ok=1
if "$PYTHON" tools/bindgen.py --check $gen "$tmp/neg/sphstab.h" > "$tmp/gen.out" 2>&1; then
  fail "negative test: a member and a parameter added to the headers left $gen as the generator makes it"
elif ! grep -q 'type sphstab_params: changed (+.*probe_member' "$tmp/gen.out" || ! grep -q 'interface sphstab_growth_rate: changed (+.*probe' "$tmp/gen.out"; then
  fail "negative test: the added member and parameter are not both named: $(cat "$tmp/gen.out")"
fi
[ $ok = 1 ] && echo "PASS: fortran generated: a member and a parameter added to the headers are named as what $gen lacks (make test fails until make bindings)"

# 1. The module.
ok=1
mkdir "$tmp/mod"
if (cd "$tmp/mod" && $FC -std=f2003 $FFLAGS -c "$top/fortran/sphstab.f90" -o sphstab.o) > "$tmp/fc.log" 2>&1; then
  echo "PASS: fortran module: fortran/sphstab.f90 (with $gen) compiles as Fortran 2003 with -Wall -Wextra -pedantic -Werror ($($FC --version | head -1))"
else
  fail "fortran/sphstab.f90 does not compile cleanly: $(cat "$tmp/fc.log")"
  exit 0
fi

# 2. The mirror.
c_layout() { # include-dir out
  "$PYTHON" tools/bind_api.py c-layout "$1"/sphstab/*.h > "$tmp/layout.c" &&
    $CC -std=c99 -I"$1" "$tmp/layout.c" -o "$tmp/c_layout" && "$tmp/c_layout" > "$2"
}
f_layout() { # module-source out: the layout listing of a (possibly altered) module
  rm -rf "$tmp/fl" && mkdir "$tmp/fl" &&
    "$PYTHON" tools/bind_api.py f-layout "$1" > "$tmp/fl/layout.f90" &&
    (cd "$tmp/fl" && $FC -std=f2008 $san -c "$1" -o sphstab.o && $FC -std=f2008 $san layout.f90 sphstab.o -o layout) \
      > "$tmp/fc.log" 2>&1 && "$tmp/fl/layout" > "$2"
}
c_layout include "$tmp/c.layout" || fail "the C layout program"
if f_layout "$top/fortran/sphstab.f90" "$tmp/f.layout"; then
  if "$PYTHON" tools/bind_api.py compare "$tmp/c.layout" "$tmp/f.layout" > "$tmp/diff"; then
    echo "PASS: fortran mirror: the storage sizes of $(grep -c '^struct' "$tmp/c.layout") types, the c_loc offset, size and kind of their $(grep -c '^field' "$tmp/c.layout") components and $(grep -c '^const' "$tmp/c.layout") constants equal the C headers' sizeof, offsetof and values"
  else
    fail "fortran mirror differs from the C headers: $(cat "$tmp/diff")"
  fi
else
  fail "fortran layout program: $(cat "$tmp/fc.log")"
fi
"$PYTHON" tools/bind_api.py c-sigs include/sphstab/*.h > "$tmp/c.sigs"
"$PYTHON" tools/bind_api.py f-sigs fortran/sphstab.f90 > "$tmp/f.sigs"
if "$PYTHON" tools/bind_api.py compare "$tmp/c.sigs" "$tmp/f.sigs" > "$tmp/diff"; then
  echo "PASS: fortran interfaces: all $(wc -l < "$tmp/c.sigs") public functions have a bind(C) interface ($(wc -l < "$tmp/f.sigs") with the generic forms) whose argument kinds and passing (value or reference) match the prototype"
else
  fail "fortran interfaces differ from the C headers: $(cat "$tmp/diff")"
fi
"$PYTHON" tools/bind_api.py names "$tmp/c.layout" "$tmp/c.sigs" > "$tmp/c.names"
"$PYTHON" tools/bind_api.py names "$tmp/f.layout" "$tmp/f.sigs" > "$tmp/f.names"
if cmp -s "$tmp/c.names" "$tmp/f.names" && [ -s "$tmp/c.names" ]; then
  echo "PASS: fortran names: the headers' $(grep -c '^function' "$tmp/c.names") functions, $(grep -c '^struct' "$tmp/c.names") structs, $(grep -c '^member' "$tmp/c.names") members and $(grep -c '^constant' "$tmp/c.names") constants are the module's, name for name"
else
  fail "fortran names differ from the headers' (< header, > module): $(diff "$tmp/c.names" "$tmp/f.names" | grep '^[<>]' | tr '\n' ' ')"
fi

# 3. Negative tests of the check.
ok=1
if c_layout "$tmp/neg" "$tmp/neg.layout"; then
  [ "$(grep '^struct sphstab_params' "$tmp/neg.layout")" = "$(grep '^struct sphstab_params' "$tmp/c.layout")" ] ||
    fail "negative test: the probe member was meant to fit in padding"
  if "$PYTHON" tools/bind_api.py compare "$tmp/neg.layout" "$tmp/f.layout" > "$tmp/diff"; then
    fail "negative test: a member added to sphstab_params in its padding was not noticed"
  elif ! grep -q 'probe_member' "$tmp/diff"; then
    fail "negative test: the added member is not named: $(cat "$tmp/diff")"
  fi
else
  fail "negative test: the altered header did not compile"
fi
# An altered copy of the module: fortran/sphstab.f90 beside an edited
# sphstab_api.inc.
altered() { # dir: the module's copy there, its include file from stdin
  mkdir -p "$1" && cp fortran/sphstab.f90 "$1/" && cat > "$1/sphstab_api.inc"
}
grep -v '^    integer(c_int) :: as_frozen$' $gen | altered "$tmp/short"
cmp -s "$tmp/short/sphstab_api.inc" $gen && fail "negative test: as_frozen was not removed from the mirror"
if f_layout "$tmp/short/sphstab.f90" "$tmp/short.layout"; then
  if "$PYTHON" tools/bind_api.py compare "$tmp/c.layout" "$tmp/short.layout" > "$tmp/diff"; then
    fail "negative test: a mirror without as_frozen was not noticed"
  elif ! grep -q 'as_frozen' "$tmp/diff" || ! grep -q 'xsph_epsilon' "$tmp/diff"; then
    fail "negative test: the missing as_frozen and the shifted xsph_epsilon are not both named: $(cat "$tmp/diff")"
  fi
else
  fail "negative test: the short mirror did not compile: $(cat "$tmp/fc.log")"
fi
awk '/function sphstab_growth_rate\(/ { in_f = 1 } in_f && /real\(c_double\), value :: theta/ { sub(/, value/, ", intent(in)"); in_f = 0 } { print }' \
  $gen | altered "$tmp/byref"
cmp -s "$tmp/byref/sphstab_api.inc" $gen && fail "negative test: the by-reference edit did not apply"
"$PYTHON" tools/bind_api.py f-sigs "$tmp/byref/sphstab.f90" > "$tmp/byref.sigs"
if "$PYTHON" tools/bind_api.py compare "$tmp/c.sigs" "$tmp/byref.sigs" > "$tmp/diff"; then
  fail "negative test: theta of sphstab_growth_rate passed by reference was not noticed"
elif ! grep -q 'sphstab_growth_rate:' "$tmp/diff"; then
  fail "negative test: the wrong interface is not named: $(cat "$tmp/diff")"
fi
[ $ok = 1 ] && echo "PASS: fortran mirror check: a C member hidden in padding, a mirror missing a component and a value argument passed by reference are each reported by name"

# 4. The calls, and their numbers against the C program's report of the same scene.
ok=1
report() { "$B/sphstab-map" --report "$@"; }
if link "$tmp/test_calls" fortran/tests/test_calls.f90; then
  "$tmp/test_calls" > "$tmp/calls.out" 2>&1
  rc=$?
  grep -v '^value ' "$tmp/calls.out"
  [ $rc = 0 ] || echo "FAIL: fortran/tests/test_calls exited with status $rc"
  scene="--hdx 1.7 --kernel quartic --form symmetric --density continuity --alpha 0.5 --epsilon 0.01"
  report $scene --at-strain 0.02 --at-theta 0.5 > "$tmp/r1"
  report $scene --stress 0.013 --sound-speed 1.37 > "$tmp/r2"
  # report-key fortran-name file [field]: the same double (exact comparison of two decimal forms of it)
  same() {
    want=$(awk -v k="$1:" -v f="${4:-2}" '$1 == k { print $f; exit }' "$3")
    got=$(awk -v k="$2" '$1 == "value" && $2 == k { print $3; exit }' "$tmp/calls.out")
    awk -v a="$want" -v b="$got" 'BEGIN { exit !(a != "" && b != "" && a + 0 == b + 0) }' ||
      fail "fortran $2 = $got, sphstab-map --report $1 = $want"
  }
  same rho rho "$tmp/r1"
  same sound_speed sound_speed "$tmp/r1"
  same criterion criterion "$tmp/r1"
  same dt_max dt_max "$tmp/r1"
  same fastest_theta fastest_theta "$tmp/r1"
  same growth_rate growth_rate "$tmp/r1"
  same long_wave_speed long_wave_speed "$tmp/r1"
  same mode_r mode_r "$tmp/r1"
  same mode_s mode_s "$tmp/r1"
  same mode_eigenvalue_2 mode_eigenvalue_2_re "$tmp/r1"
  same mode_eigenvalue_2 mode_eigenvalue_2_im "$tmp/r1" 3
  same mode_dt_max mode_dt_max "$tmp/r1"
  same rho0 material_rho0 "$tmp/r2"
  same bulk_modulus material_k "$tmp/r2"
  [ $ok = 1 ] && echo "PASS: fortran calls = sphstab-map --report to the bit: density, sound speed, criterion, dt_max, fastest mode, long-wave speed, r, s, an eigenvalue and a mode's dt_max, material_from_stress"
else
  fail "fortran/tests/test_calls.f90 does not build"
fi

# 4b. fortran/tests/test_counts.f90: -1 as integer(c_size_t) (SIZE_MAX in C)
#     refused with EINVAL by every entry point that takes a count.
if link "$tmp/test_counts" fortran/tests/test_counts.f90; then
  "$tmp/test_counts" 2>&1
  rc=$?
  [ $rc = 0 ] || echo "FAIL: fortran/tests/test_counts exited with status $rc"
else
  echo "FAIL: fortran/tests/test_counts.f90 does not build"
fi

# 5. The examples.
ok=1
if link "$tmp/check_setup" fortran/examples/check_setup.f90; then
  "$tmp/check_setup" > "$tmp/cs.out" 2>&1 || fail "check_setup: $(cat "$tmp/cs.out")"
  report --hdx 1.3 --dt 0.1 > "$tmp/r3"
  v=$(sed -n 's/^verdict: //p' "$tmp/cs.out")
  [ "$v" = "$(awk '$1 == "scene_verdict:" { print $2 }' "$tmp/r3")" ] || fail "check_setup verdict '$v'"
  for k in criterion dt_max; do
    got=$(awk -v k="$k:" '$1 == k { print $2 }' "$tmp/cs.out")
    want=$(awk -v k="$k:" '$1 == k { print $2 }' "$tmp/r3")
    awk -v a="$got" -v b="$want" 'BEGIN { exit !(a != "" && a + 0 == b + 0) }' || fail "check_setup $k $got, report $want"
  done
  got=$(awk '$1 == "fastest" { print $4, $6 }' "$tmp/cs.out")
  want=$(awk '$1 == "fastest_theta:" { t = $2 } $1 == "growth_rate:" { r = $2 } END { print t, r }' "$tmp/r3")
  echo "$got $want" | awk '{ exit !($1 + 0 == $3 + 0 && $2 + 0 == $4 + 0) }' || fail "check_setup fastest mode $got, report $want"
  if "$tmp/check_setup" cubic -1 > "$tmp/bad.out" 2>&1; then
    fail "check_setup accepted h/dx = -1"
  elif ! grep -q '^check_setup: h: must be finite and > 0 (argument outside its domain' "$tmp/bad.out"; then
    fail "check_setup cubic -1 does not name the field h: $(cat "$tmp/bad.out")"
  fi
  "$tmp/check_setup" cubical > "$tmp/bad.out" 2>&1 && fail "check_setup accepted an unknown kernel"
else
  fail "fortran/examples/check_setup.f90 does not build"
fi
if link "$tmp/readme" fortran/examples/readme.f90; then
  "$tmp/readme" > "$tmp/readme.out" 2>&1 || fail "readme.f90: $(cat "$tmp/readme.out")"
  sh tests/readme_check.sh "$tmp/readme.out" "$B/examples/readme_example" > "$tmp/chk" || fail "readme.f90 does not print what readme_example prints: $(cat "$tmp/chk")"
else
  fail "fortran/examples/readme.f90 does not build"
fi
[ $ok = 1 ] && echo "PASS: fortran examples: check_setup = sphstab-map --report (verdict, criterion, dt_max, fastest mode), refuses h/dx < 0 naming h; readme.f90 prints readme_example's output, byte for byte"
exit 0
