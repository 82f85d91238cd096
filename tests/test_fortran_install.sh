#!/bin/sh
# test_fortran_install.sh: make install of the Fortran module, and README.md's Fortran program built against it.
#   1. README.md's ```fortran block is fortran/examples/readme.f90, and it
#      shows two gfortran lines: one with the installed .mod, one compiling
#      the installed sphstab.f90;
#   2. into a scratch prefix: sphstab.f90 and sphstab.mod beside sphstab.h
#      (the installed sphstab.f90 is the source's), each README line builds
#      the program (pkg-config finding the install's .pc), and the program
#      prints exactly what the C readme_example prints;
#   3. uninstall removes both and leaves no directory behind.
B=${B:-build}
FC=${FC:-gfortran}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
unset MAKEFLAGS MFLAGS SANITIZE PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR LD_LIBRARY_PATH LD_PRELOAD
inst() {
  make -s "$@" SANITIZE= > "$tmp/log" 2>&1 || { cat "$tmp/log"; fail "make $*"; return 1; }
}

sed -n '/^```fortran$/,/^```$/p' README.md | sed '1d;$d' > "$tmp/readme.f90"
cmp -s "$tmp/readme.f90" fortran/examples/readme.f90 || fail "README.md's Fortran program differs from fortran/examples/readme.f90"
grep '^gfortran .*readme\.f90' README.md > "$tmp/cmds"
mod=$(grep -v 'sphstab\.f90' "$tmp/cmds")
src=$(grep 'sphstab\.f90' "$tmp/cmds")
for v in mod src; do
  eval "c=\$$v"
  [ "$(printf '%s\n' "$c" | grep -c .)" = 1 ] || fail "README.md: want one gfortran line of kind $v, found: '$c'"
done

P=$tmp/p1
inst install PREFIX="$P"
cmp -s fortran/sphstab.f90 "$P/include/sphstab.f90" || fail "make install did not install fortran/sphstab.f90 as include/sphstab.f90"
[ -f "$P/include/sphstab.mod" ] || fail "make install did not install include/sphstab.mod"
[ -f "$P/include/sphstab.h" ] || fail "sphstab.f90 is not beside sphstab.h"
export PKG_CONFIG_PATH="$P/lib/pkgconfig"
mkdir "$tmp/work"
cp fortran/examples/readme.f90 "$tmp/work/"
for v in mod src; do
  eval "c=\$$v"
  rm -f "$tmp/work/readme" "$tmp/work/"*.mod
  # The README's line, with its compiler replaced by FC.
  c=$(printf '%s\n' "$c" | sed "s|^gfortran |$FC |")
  if (cd "$tmp/work" && eval "$c") > "$tmp/fc.log" 2>&1; then
    if LD_LIBRARY_PATH="$P/lib" "$tmp/work/readme" > "$tmp/out" 2>&1; then
      sh tests/readme_check.sh "$tmp/out" "$B/examples/readme_example" > "$tmp/chk" ||
        fail "README's Fortran program ($v build) does not print what readme_example prints: $(cat "$tmp/chk")"
    else
      fail "README's Fortran program ($v build): $(cat "$tmp/out")"
    fi
  else
    fail "README's $v line: $c: $(cat "$tmp/fc.log")"
  fi
done
unset PKG_CONFIG_PATH
inst uninstall PREFIX="$P"
[ -e "$P" ] && fail "make uninstall left $(find "$P" | head -5 | tr '\n' ' ')"
[ $ok = 1 ] && echo "PASS: fortran install: sphstab.f90 and sphstab.mod installed beside sphstab.h; README's program = fortran/examples/readme.f90, built with the installed .mod and from the installed source, prints readme_example's output byte for byte; uninstall removes them"
exit 0
