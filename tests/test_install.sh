#!/bin/sh
# test_install.sh: make install and make uninstall into scratch prefixes, and
# the README's three ways of building its program against the installed
# library, each compiled and run: shared (the default prefix; ldconfig's part
# played by LD_LIBRARY_PATH), custom prefix with an rpath, and fully static.
# Also: the .pc belongs to the install that wrote it (prefix P after an
# install to another prefix), uninstall removes exactly what install
# created, and install runs ldconfig only as root, without DESTDIR, into a
# directory ldconfig scans (a fake id and ldconfig decide those here).
set -u
B=${B:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
# A plain build: under `make test SANITIZE=1` MAKEFLAGS would otherwise pass
# the sanitizer build on to install, and the plain programs below could not
# load it.
unset MAKEFLAGS MFLAGS SANITIZE PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR PKG_CONFIG_LIBDIR LD_LIBRARY_PATH
inst() { # make install|uninstall VAR=VALUE...: quiet unless it fails
  make -s "$@" SANITIZE= > "$tmp/log" 2>&1 || { cat "$tmp/log"; fail "make $*"; return 1; }
}
pc_prefix() { sed -n 's/^prefix=//p' "$1"; }
want="verdict: unstable"

# The README's program and its build commands, taken from README.md.
sed -n '/^```c$/,/^```$/p' README.md | sed '1d;$d' > "$tmp/readme.c"
cmp -s "$tmp/readme.c" examples/readme_example.c || fail "README.md's C program differs from examples/readme_example.c"
grep '^cc .*readme_example\.c' README.md > "$tmp/cmds"
shared=$(grep -v -e '-static' -e 'rpath' "$tmp/cmds")
rpath=$(grep -e '-Wl,-rpath' "$tmp/cmds")
static=$(grep -e '^cc -static' "$tmp/cmds")
for v in shared rpath static; do
  eval "c=\$$v"
  [ "$(printf '%s\n' "$c" | grep -c .)" = 1 ] || fail "README.md: want one $v link command (a line 'cc ... readme_example.c ...'), found: '$c'"
done
mkdir "$tmp/work"
cp examples/readme_example.c "$tmp/work/"
build() { # README command line; compiled in $tmp/work into readme_example
  rm -f "$tmp/work/readme_example"
  (cd "$tmp/work" && eval "$1") > "$tmp/cc.log" 2>&1 || { cat "$tmp/cc.log"; return 1; }
}

# 1. A custom prefix that does not exist yet.
P=$tmp/p1
inst install PREFIX="$P"
for f in include/sphstab.h include/sphstab/status.h include/sphstab/analysis.h lib/libsphstab.a \
         lib/libsphstab.so.2 lib/libsphstab.so lib/pkgconfig/sphstab.pc bin/sphstab-map; do
  [ -e "$P/$f" ] || fail "make install did not install $f"
done
for h in include/sphstab/*.h; do
  cmp -s "$h" "$P/$h" || fail "make install did not install $h"
done
if [ -f docs/sphstab-map.1 ]; then
  [ -f "$P/share/man/man1/sphstab-map.1" ] || fail "make install did not install the man page"
fi
soname=$(objdump -p "$P/lib/libsphstab.so.2" 2>/dev/null | awk '/SONAME/ {print $2}')
[ "$soname" = "libsphstab.so.2" ] || fail "soname is '$soname', want libsphstab.so.2"
[ "$(pc_prefix "$P/lib/pkgconfig/sphstab.pc")" = "$P" ] || fail "the .pc of PREFIX=$P says prefix=$(pc_prefix "$P/lib/pkgconfig/sphstab.pc")"
"$P/bin/sphstab-map" --help > "$tmp/map.out" 2>&1 && grep -q 'Usage' "$tmp/map.out" || fail "installed sphstab-map --help: $(head -3 "$tmp/map.out")"

export PKG_CONFIG_PATH="$P/lib/pkgconfig"
# Shared: needs the loader to find the library (ldconfig for the default
# prefix; here LD_LIBRARY_PATH) and does not start without it.
if build "$shared"; then
  LD_LIBRARY_PATH="$P/lib" "$tmp/work/readme_example" > "$tmp/out" 2>&1 && grep -q "$want" "$tmp/out" ||
    fail "shared build: $(cat "$tmp/out")"
  "$tmp/work/readme_example" > "$tmp/out" 2>&1 && fail "shared build started without the loader finding libsphstab.so.2"
  grep -q 'libsphstab.so.2' "$tmp/out" || fail "shared build without loader path: $(cat "$tmp/out")"
else
  fail "README shared link: $shared"
fi
# Custom prefix with the rpath: starts on its own.
if build "$rpath"; then
  "$tmp/work/readme_example" > "$tmp/out" 2>&1 && grep -q "$want" "$tmp/out" || fail "rpath build: $(cat "$tmp/out")"
else
  fail "README rpath link: $rpath"
fi
# Static: no dynamic section at all.
if build "$static"; then
  "$tmp/work/readme_example" > "$tmp/out" 2>&1 && grep -q "$want" "$tmp/out" || fail "static build: $(cat "$tmp/out")"
  readelf -d "$tmp/work/readme_example" 2>&1 | grep -q NEEDED && fail "static build needs shared libraries: $(readelf -d "$tmp/work/readme_example" | grep NEEDED)"
else
  fail "README static link: $static"
fi
unset PKG_CONFIG_PATH

# 2. The .pc follows the install: another prefix, then the default prefix
#    under DESTDIR (where the README's shared command is built through
#    pkg-config's sysroot).
inst install PREFIX="$tmp/p2"
[ "$(pc_prefix "$tmp/p2/lib/pkgconfig/sphstab.pc")" = "$tmp/p2" ] || fail "the .pc of PREFIX=$tmp/p2 is stale"
inst install DESTDIR="$tmp/d"
pc=$tmp/d/usr/local/lib/pkgconfig/sphstab.pc
[ "$(pc_prefix "$pc")" = /usr/local ] || fail "the .pc of the default prefix says prefix=$(pc_prefix "$pc")"
if PKG_CONFIG_SYSROOT_DIR="$tmp/d" PKG_CONFIG_PATH="$tmp/d/usr/local/lib/pkgconfig" build "$shared"; then
  LD_LIBRARY_PATH="$tmp/d/usr/local/lib" "$tmp/work/readme_example" > "$tmp/out" 2>&1 && grep -q "$want" "$tmp/out" ||
    fail "default-prefix shared build: $(cat "$tmp/out")"
else
  fail "README shared link against the default prefix (DESTDIR)"
fi

# 3. Uninstall removes what install created, and nothing else: p1, p2 and
#    DESTDIR's usr/ entirely; in p3, directories that existed before the
#    install (include/, share/man/man1/) stay, after two installs.
inst uninstall PREFIX="$P"
inst uninstall PREFIX="$tmp/p2"
inst uninstall DESTDIR="$tmp/d"
for d in "$P" "$tmp/p2" "$tmp/d/usr"; do
  [ -e "$d" ] && fail "make uninstall left $(find "$d" | head -5 | tr '\n' ' ')"
done
mkdir -p "$tmp/p3/include" "$tmp/p3/share/man/man1"
inst install PREFIX="$tmp/p3"
inst install PREFIX="$tmp/p3"
inst uninstall PREFIX="$tmp/p3"
left=$(cd "$tmp/p3" && find . | sort | tr '\n' ' ')
[ "$left" = ". ./include ./share ./share/man ./share/man/man1 " ] || fail "uninstall after two installs into a prefix with include/ and share/man/man1/ left: $left"

# 4. ldconfig: fake id (root or not) and a fake ldconfig that scans FAKE_LDPATH.
mkdir "$tmp/bin"
cat > "$tmp/bin/ldconfig" <<'EOS'
#!/bin/sh
if [ "$*" = "-v -N -X" ]; then echo "$FAKE_LDPATH: (from fake)"; echo "	libfake.so.1 -> libfake.so.1.0"; exit 0; fi
echo "ldconfig $*" >> "$FAKE_LOG"
EOS
printf '#!/bin/sh\necho "$FAKE_UID"\n' > "$tmp/bin/id"
chmod +x "$tmp/bin/ldconfig" "$tmp/bin/id"
export FAKE_LOG="$tmp/ldconfig.log"
ldc() { # uid ldpath expected-calls make-arguments...: install and uninstall
  uid=$1 ldpath=$2 calls=$3
  shift 3
  rm -f "$FAKE_LOG"
  PATH="$tmp/bin:$PATH" FAKE_UID=$uid FAKE_LDPATH=$ldpath inst install LDCONFIG="$tmp/bin/ldconfig" "$@"
  PATH="$tmp/bin:$PATH" FAKE_UID=$uid FAKE_LDPATH=$ldpath inst uninstall LDCONFIG="$tmp/bin/ldconfig" "$@"
  n=$(cat "$FAKE_LOG" 2>/dev/null | wc -l)
  [ "$n" = "$calls" ] || fail "ldconfig ran $n times (want $calls) for uid $uid, loader path $ldpath, $*"
}
ldc 0 "$tmp/p4/lib" 2 PREFIX="$tmp/p4"
ldc 0 "$tmp/elsewhere" 0 PREFIX="$tmp/p4"
ldc 1000 "$tmp/p4/lib" 0 PREFIX="$tmp/p4"
ldc 0 "$tmp/d4/usr/local/lib" 0 DESTDIR="$tmp/d4"
[ -e "$tmp/p4" ] || [ -e "$tmp/d4/usr" ] && fail "the ldconfig installs were not uninstalled"

[ $ok = 1 ] && echo "PASS: make install/uninstall: headers, libraries, .pc of the install's prefix, sphstab-map; README's shared, rpath and static builds run; uninstall leaves no file or created directory; ldconfig only as root into the loader's path"
