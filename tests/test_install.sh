#!/bin/sh
# test_install.sh: make install into a scratch DESTDIR, then build the README's
# example with pkg-config against the installed library, run it, and uninstall.
set -u
B=${B:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $1"; exit 1; }
# A plain build: under `make test SANITIZE=1` MAKEFLAGS would otherwise pass
# the sanitizer build on to install, and the uninstrumented example below
# could not load it.
unset MAKEFLAGS MFLAGS SANITIZE
make -s install DESTDIR="$tmp" PREFIX=/usr/local SANITIZE= >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "make install"; }
for f in include/sphstab.h lib/libsphstab.a lib/libsphstab.so.1 lib/libsphstab.so lib/pkgconfig/sphstab.pc; do
  [ -e "$tmp/usr/local/$f" ] || fail "make install did not install $f"
done
soname=$(objdump -p "$tmp/usr/local/lib/libsphstab.so.1" 2>/dev/null | awk '/SONAME/ {print $2}')
[ "$soname" = "libsphstab.so.1" ] || fail "soname is '$soname', want libsphstab.so.1"
# The README shows examples/readme_example.c; it must be what README.md contains.
sed -n '/^```c$/,/^```$/p' README.md | sed '1d;$d' > "$tmp/readme.c"
cmp -s "$tmp/readme.c" examples/readme_example.c || fail "README.md's C program differs from examples/readme_example.c"
export PKG_CONFIG_SYSROOT_DIR="$tmp" PKG_CONFIG_PATH="$tmp/usr/local/lib/pkgconfig"
flags=$(pkg-config --cflags --libs sphstab) || fail "pkg-config sphstab"
# Under make test SANITIZE=1 the installed library is the sanitized one, so
# the programs linked against it need the sanitizer runtime too (SAN_FLAGS).
san=${SAN_FLAGS:-}
${CC:-cc} -std=c99 -Wall -Wextra -Werror $san examples/readme_example.c -o "$tmp/readme" $flags \
  $(pkg-config --libs gsl lapacke) -Wl,-rpath,"$tmp/usr/local/lib" || fail "compile README example with pkg-config"
out=$("$tmp/readme") || fail "README example runs"
echo "$out" | grep -q "verdict: unstable for every dt" || fail "README example output: $out"
# The shared library alone resolves everything (no static lib in the link).
${CC:-cc} -std=c99 $san examples/readme_example.c -o "$tmp/readme-so" -I"$tmp/usr/local/include" \
  -L"$tmp/usr/local/lib" -Wl,-rpath,"$tmp/usr/local/lib" -lsphstab 2>"$tmp/err" || { cat "$tmp/err"; fail "link with -lsphstab only"; }
"$tmp/readme-so" >/dev/null || fail "shared-library build runs"
make -s uninstall DESTDIR="$tmp" PREFIX=/usr/local >/dev/null 2>&1 || fail "make uninstall"
left=$(find "$tmp/usr/local" -type f | wc -l)
[ "$left" -eq 0 ] || fail "make uninstall left $left files"
echo "PASS: make install/uninstall, soname, pkg-config build of the README example"
