#!/bin/sh
# test_python_deps.sh: the bindings' part of the dependency step mk/deps.sh:
# with a fake python3 that lacks numpy and matplotlib and no gfortran on
# the PATH (and fake pkg-config, cc, id and apt-get, so that nothing is
# installed and the build's own packages are all present), as root it
# installs python3-numpy, python3-matplotlib and gfortran with apt-get; as
# non-root it names them in TEST_NEEDS and in the apt-get command it
# prints; with no python3 at all it names python3 too; with everything
# present it installs nothing.
unset MAKEFLAGS MFLAGS SANITIZE
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin" "$tmp/fc"
cat > "$tmp/bin/pkg-config" <<'EOS'
#!/bin/sh
case "$*" in
  --exists*) exit 0 ;;
  *--cflags*) echo "-I/fake/include" ;;
  *) echo "-lfake" ;;
esac
EOS
cat > "$tmp/bin/cc" <<'EOS'
#!/bin/sh
case "$*" in
  -print-file-name=libgfortran.a) echo /fake/gcc/12/libgfortran.a ;;
  -print-libgcc-file-name) echo /fake/gcc/12/libgcc.a ;;
esac
exit 0
EOS
# python3 whose imports succeed once apt-get has "installed" the package.
cat > "$tmp/python3" <<'EOS'
#!/bin/sh
case "$*" in
  *"import numpy"*) [ -f "$FAKE_DIR/python3-numpy" ] ;;
  *"import matplotlib"*) [ -f "$FAKE_DIR/python3-matplotlib" ] ;;
  *) exit 1 ;;
esac
EOS
cat > "$tmp/bin/apt-get" <<'EOS'
#!/bin/sh
echo "$*" >> "$FAKE_DIR/apt-get.log"
for p in "$@"; do touch "$FAKE_DIR/$p"; done
case "$*" in *gfortran*) printf '#!/bin/sh\n' > "$FAKE_DIR/fc/fake-gfortran"; chmod +x "$FAKE_DIR/fc/fake-gfortran" ;; esac
EOS
printf '#!/bin/sh\necho 1000\n' > "$tmp/bin/id.user"
printf '#!/bin/sh\necho 0\n' > "$tmp/bin/id.root"
printf '#!/bin/sh\n' > "$tmp/bin/c++"
chmod +x "$tmp/bin/"* "$tmp/python3"
export FAKE_DIR="$tmp"
ok=1
fail() { echo "FAIL: $1"; ok=0; }
# FC is the fake compiler's name, on the PATH only once "installed".
deps() { # python
  PATH="$tmp/bin:$tmp/fc:$PATH" CC=cc CXX=c++ PYTHON="$1" FC=fake-gfortran sh mk/deps.sh > "$tmp/out" 2> "$tmp/err"
}

cp "$tmp/bin/id.user" "$tmp/bin/id"
if ! deps "$tmp/python3"; then
  fail "deps.sh as non-root with the bindings' packages missing failed: $(cat "$tmp/err")"
elif [ -f "$tmp/apt-get.log" ]; then
  fail "deps.sh as non-root ran apt-get"
elif ! grep -qx "TEST_NEEDS := python3-numpy python3-matplotlib gfortran" "$tmp/out" ||
     ! grep -q "apt-get install python3-numpy python3-matplotlib gfortran" "$tmp/err"; then
  fail "deps.sh as non-root: output '$(cat "$tmp/out")', stderr '$(cat "$tmp/err")'"
fi
if ! deps "$tmp/no-such-python3" || ! grep -qx "TEST_NEEDS := python3 python3-numpy python3-matplotlib gfortran" "$tmp/out"; then
  fail "deps.sh without python3: output '$(cat "$tmp/out")', stderr '$(cat "$tmp/err")'"
fi

cp "$tmp/bin/id.root" "$tmp/bin/id"
if ! deps "$tmp/python3"; then
  fail "deps.sh as root: $(cat "$tmp/err")"
elif [ "$(cat "$tmp/apt-get.log")" != "install -y --no-install-recommends python3-numpy python3-matplotlib gfortran" ] ||
     ! grep -qx "TEST_NEEDS := " "$tmp/out"; then
  fail "deps.sh as root: apt-get log '$(cat "$tmp/apt-get.log")', output '$(cat "$tmp/out")'"
fi
rm -f "$tmp/apt-get.log"
if ! deps "$tmp/python3" || [ -f "$tmp/apt-get.log" ] || ! grep -qx "TEST_NEEDS := " "$tmp/out"; then
  fail "deps.sh with everything present ran apt-get or failed: $(cat "$tmp/err")"
fi
[ $ok = 1 ] && echo "PASS: dependency step, bindings: installs python3-numpy, python3-matplotlib and gfortran as root, names them (and python3) otherwise, idle when present"
