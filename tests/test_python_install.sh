#!/bin/sh
# test_python_install.sh: make install and uninstall of the Python package, and README.md's Python program against it.
#   1. README.md's ```python block is python/examples/readme.py, six lines;
#   2. into a scratch prefix: the package lands in PREFIX/lib/python3/
#      dist-packages/sphstab, loads the library of that install (not the
#      build's, not another), and `python3 -c "import sphstab; ..."` as well
#      as README's program, run outside the tree with only PYTHONPATH set,
#      print exactly what the C readme_example prints;
#   3. the default prefix (under DESTDIR): the package goes where
#      /usr/bin/python3 searches without PYTHONPATH for /usr/local;
#   4. uninstall removes the package, the bytecode Python wrote beside it
#      and every directory install created (after two installs, and in a
#      prefix whose include/ existed before).
B=${B:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
unset MAKEFLAGS MFLAGS SANITIZE PYTHONPATH SPHSTAB_LIBRARY LD_LIBRARY_PATH PYTHONDONTWRITEBYTECODE LD_PRELOAD
inst() { # make install|uninstall VAR=VALUE...: quiet unless it fails
  make -s "$@" SANITIZE= > "$tmp/log" 2>&1 || { cat "$tmp/log"; fail "make $*"; return 1; }
}
top=$(pwd)

# 1. The README's program.
sed -n '/^```python$/,/^```$/p' README.md | sed '1d;$d' > "$tmp/readme.py"
cmp -s "$tmp/readme.py" python/examples/readme.py || fail "README.md's Python program differs from python/examples/readme.py"
[ "$(wc -l < "$tmp/readme.py")" = 6 ] || fail "README.md's Python program has $(wc -l < "$tmp/readme.py") lines, not six"
same_as_c() { # output file: the C program's output, byte for byte
  sh tests/readme_check.sh "$1" "$B/examples/readme_example" > "$tmp/chk"
}

# 2. A scratch prefix.
P=$tmp/p1
inst install PREFIX="$P"
site=$P/lib/python3/dist-packages
for f in __init__.py _lib.py _config.py _scene.py; do
  [ -f "$site/sphstab/$f" ] || fail "make install did not install sphstab/$f into $site"
done
grep -qx "LIBRARY = '$P/lib/libsphstab.so.2'" "$site/sphstab/_config.py" ||
  fail "the installed _config.py does not name $P/lib/libsphstab.so.2: $(grep LIBRARY "$site/sphstab/_config.py")"
mkdir "$tmp/elsewhere"
cp python/examples/readme.py "$tmp/elsewhere/"
(cd "$tmp/elsewhere" && PYTHONPATH=$site "$PYTHON" -B readme.py) > "$tmp/py.out" 2>&1
same_as_c "$tmp/py.out" || fail "README's Python program against the install: $(cat "$tmp/chk")"
(cd "$tmp/elsewhere" && PYTHONPATH=$site "$PYTHON" -B -c "import sphstab; print(sphstab.library_path); print(sphstab.__file__)") > "$tmp/where" 2>&1
[ "$(sed -n 1p "$tmp/where")" = "$P/lib/libsphstab.so.2" ] || fail "the installed package loaded $(sed -n 1p "$tmp/where")"
[ "$(sed -n 2p "$tmp/where")" = "$site/sphstab/__init__.py" ] || fail "imported $(sed -n 2p "$tmp/where")"
# The one-liner of the issue.
(cd "$tmp/elsewhere" && PYTHONPATH=$site "$PYTHON" -B -c 'import sphstab; sc = sphstab.Scene(h=1.3); v, dt = sc.stability(); th, r = sc.max_growth(); print("%.6g %s %.6g %.6f %.6g" % (sc.criterion(), v, dt, th, r))') > "$tmp/one" 2>&1
[ "$(cat "$tmp/one")" = "0.00140051 unstable 0 3.141593 0.0748466" ] || fail "python3 -c 'import sphstab; ...' printed: $(cat "$tmp/one")"
# Imported with bytecode allowed (as a user who may write there): uninstall removes it.
(cd "$tmp/elsewhere" && PYTHONPATH=$site "$PYTHON" -c "import sphstab") || fail "import with bytecode"
[ -d "$site/sphstab/__pycache__" ] || fail "no __pycache__ was written (the test of its removal would be empty)"
inst install PREFIX="$P"
inst uninstall PREFIX="$P"
[ -e "$P" ] && fail "make uninstall left $(find "$P" | head -5 | tr '\n' ' ')"

# 3. The default prefix, staged: where the system python looks without PYTHONPATH.
inst install DESTDIR="$tmp/d"
want=$("$PYTHON" -c 'import site; print([s for s in site.getsitepackages() if s.startswith("/usr/local/lib/")][0])' 2>/dev/null)
if [ -z "$want" ]; then
  fail "$PYTHON has no site directory under /usr/local/lib"
elif [ ! -f "$tmp/d$want/sphstab/__init__.py" ]; then
  fail "the default prefix's package is not in $want (a directory $PYTHON searches): $(cd "$tmp/d" && find . -name __init__.py -path '*sphstab*')"
else
  (cd "$tmp/elsewhere" && PYTHONPATH="$tmp/d$want" LD_LIBRARY_PATH="$tmp/d/usr/local/lib" "$PYTHON" -B readme.py) > "$tmp/py.out" 2>&1
  same_as_c "$tmp/py.out" || fail "README's Python program against the default prefix: $(cat "$tmp/chk")"
fi
inst uninstall DESTDIR="$tmp/d"
[ -e "$tmp/d/usr" ] && fail "make uninstall DESTDIR left $(find "$tmp/d/usr" | head -5 | tr '\n' ' ')"

# 4. A prefix with directories of its own: they stay, nothing else does.
mkdir -p "$tmp/p3/include" "$tmp/p3/lib"
inst install PREFIX="$tmp/p3"
inst uninstall PREFIX="$tmp/p3"
left=$(cd "$tmp/p3" && find . | sort | tr '\n' ' ')
[ "$left" = ". ./include ./lib " ] || fail "uninstall from a prefix with include/ and lib/ left: $left"
[ $ok = 1 ] && echo "PASS: python install: README's program = python/examples/readme.py (6 lines); installed into PREFIX/lib/python3/dist-packages it loads its own install's library and prints readme_example's numbers; the default prefix's package is on $PYTHON's path; uninstall leaves nothing (bytecode included)"
exit 0
