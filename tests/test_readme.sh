#!/bin/sh
# test_readme.sh: README.md's three programs (examples/readme_example.c, python/examples/readme.py,
# fortran/examples/readme.f90) ask one 2D question through the dimension-general names and print
# the same words and numbers, byte for byte (tests/readme_check.sh).
#   1. each program sets dim 2 and calls none of the scalar 1D names (sphstab_max_growth,
#      sphstab_growth_rate, ...: ENOTSUP in 2D), but the _k form of the fastest mode;
#   2. the Python and Fortran programs, run against the build's library, print exactly the C
#      program's output.
# (tests/test_install.sh, test_python_install.sh and test_fortran_install.sh run them against
# installs and check that README.md shows these files.)
B=${B:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
FC=${FC:-gfortran}
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
top=$(pwd)
libdir=$(cd "$B" && pwd)

# 1. The names.
one_d='sphstab_(rs|s_roundoff|amplification|eigenvalues|growth_factor|growth_rate|growth_semidiscrete|max_growth)[[:space:]]*\('
for f in examples/readme_example.c fortran/examples/readme.f90; do
  grep -Eq "$one_d" "$f" && fail "$f calls a scalar 1D name: $(grep -Eo "$one_d" "$f" | head -1)"
  grep -q 'sphstab_max_growth_k' "$f" || fail "$f does not ask sphstab_max_growth_k"
done
grep -q 'p\.dim = 2;' examples/readme_example.c || fail "examples/readme_example.c is not a 2D scene"
grep -q 'p%dim = 2' fortran/examples/readme.f90 || fail "fortran/examples/readme.f90 is not a 2D scene"
grep -q 'dim=2' python/examples/readme.py || fail "python/examples/readme.py is not a 2D scene"
[ $ok = 1 ] && echo "PASS: readme: the C, Python and Fortran programs are 2D scenes asked through sphstab_max_growth_k (Scene.max_growth), no scalar 1D name"

# 2. The outputs.
ok=1
san=""
if readelf -d "$B/libsphstab.so.2" 2>/dev/null | grep -q 'libasan'; then # make test SANITIZE=1
  san="-fsanitize=address,undefined"
  LD_PRELOAD="$($CC -print-file-name=libasan.so) $($CC -print-file-name=libubsan.so)"
  ASAN_OPTIONS=detect_leaks=0
  export ASAN_OPTIONS
fi
(PYTHONPATH=$top/python PYTHONDONTWRITEBYTECODE=1 SPHSTAB_LIBRARY=$libdir/libsphstab.so.2 LD_PRELOAD=$LD_PRELOAD \
  "$PYTHON" python/examples/readme.py) > "$tmp/py.out" 2>&1 || fail "readme.py: $(cat "$tmp/py.out")"
sh tests/readme_check.sh "$tmp/py.out" "$B/examples/readme_example" > "$tmp/chk" ||
  fail "python/examples/readme.py does not print what readme_example prints: $(cat "$tmp/chk")"
mkdir "$tmp/f"
if (cd "$tmp/f" && $FC -std=f2008 -Wall -Wextra -pedantic -Werror $san -I"$top/fortran" "$top/fortran/sphstab.f90" \
      "$top/fortran/examples/readme.f90" -L"$libdir" -lsphstab -Wl,-rpath,"$libdir" -o readme) > "$tmp/fc.log" 2>&1; then
  "$tmp/f/readme" > "$tmp/f.out" 2>&1 || fail "readme.f90: $(cat "$tmp/f.out")"
  sh tests/readme_check.sh "$tmp/f.out" "$B/examples/readme_example" > "$tmp/chk" ||
    fail "fortran/examples/readme.f90 does not print what readme_example prints: $(cat "$tmp/chk")"
else
  fail "fortran/examples/readme.f90 does not build: $(cat "$tmp/fc.log")"
fi
[ $ok = 1 ] && echo "PASS: readme: the Python and Fortran programs print the C program's five lines byte for byte ($(sed -n 2p "$tmp/py.out"), fastest mode$(sed -n 4p "$tmp/py.out" | cut -d: -f2))"
exit 0
