#!/bin/sh
# test_deps.sh: the dependency step mk/deps.sh with fake pkg-config, cc, id
# and apt-get on the PATH (and CXX a fake path), so that nothing is
# installed: as non-root with GSL missing it names the exact apt-get command
# and fails; as root it calls apt-get install with the missing packages,
# the build's first (libgsl-dev), then make test's (g++, and gcc's static
# libgfortran, which the static link probe asks for); with everything
# present it prints the make variables and installs nothing; as non-root
# with only make test's packages missing it succeeds and leaves them in
# TEST_NEEDS, where make test stops with the apt-get command.
unset MAKEFLAGS MFLAGS SANITIZE
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin"
# pkg-config that knows lapacke but not gsl (until apt-get "installs" it).
cat > "$tmp/bin/pkg-config" <<'EOS'
#!/bin/sh
case "$*" in
  "--exists gsl") [ -f "$FAKE_DIR/gsl-installed" ] ;;
  "--exists lapacke") exit 0 ;;
  *--cflags*) echo "-I/fake/include" ;;
  *--static*) echo "-lfake -lfakelapack" ;;
  *--libs*) echo "-lfake" ;;
esac
EOS
# cc whose static links fail on the Fortran runtime until libgfortran-12-dev
# is "installed", as Debian 12's reference LAPACK does.
cat > "$tmp/bin/cc" <<'EOS'
#!/bin/sh
case "$*" in
  -print-file-name=libgfortran.a)
    if [ -f "$FAKE_DIR/gfortran-installed" ]; then echo /fake/gcc/12/libgfortran.a; else echo libgfortran.a; fi
    exit 0 ;;
  -print-libgcc-file-name) echo /usr/lib/gcc/x86_64-linux-gnu/12/libgcc.a; exit 0 ;;
esac
case "$*" in
  *-static*-lgfortran*)
    [ -f "$FAKE_DIR/gfortran-installed" ] && exit 0
    echo "/usr/bin/ld: cannot find -lgfortran: No such file or directory" >&2 ;;
  *-static*) echo "liblapack.a(xerbla.o): undefined reference to \`_gfortran_st_write'" >&2 ;;
  *) echo "fake cc: unexpected call $*" >&2 ;;
esac
exit 1
EOS
cat > "$tmp/bin/apt-get" <<'EOS'
#!/bin/sh
echo "$*" >> "$FAKE_DIR/apt-get.log"
case "$*" in *libgsl-dev*) touch "$FAKE_DIR/gsl-installed" ;; esac
case "$*" in *libgfortran-12-dev*) touch "$FAKE_DIR/gfortran-installed" ;; esac
case "$*" in *g++*) printf '#!/bin/sh\n' > "$FAKE_DIR/cxx/g++"; chmod +x "$FAKE_DIR/cxx/g++" ;; esac
EOS
printf '#!/bin/sh\necho 1000\n' > "$tmp/bin/id.user"
printf '#!/bin/sh\necho 0\n' > "$tmp/bin/id.root"
chmod +x "$tmp/bin/"*
mkdir "$tmp/cxx"
export FAKE_DIR="$tmp"
ok=1
deps() { PATH="$tmp/bin:$PATH" CC=cc CXX="$tmp/cxx/g++" sh mk/deps.sh > "$tmp/out" 2> "$tmp/err"; }

cp "$tmp/bin/id.user" "$tmp/bin/id"
if deps; then
  echo "FAIL: deps.sh succeeded as non-root with GSL missing"; ok=0
elif ! grep -q "apt-get install libgsl-dev" "$tmp/err" || [ -f "$tmp/apt-get.log" ]; then
  echo "FAIL: deps.sh as non-root: '$(cat "$tmp/err")'"; ok=0
fi

cp "$tmp/bin/id.root" "$tmp/bin/id"
if ! deps; then
  echo "FAIL: deps.sh as root: $(cat "$tmp/err")"; ok=0
elif [ "$(cat "$tmp/apt-get.log")" != "install -y --no-install-recommends libgsl-dev
install -y --no-install-recommends g++ libgfortran-12-dev" ] ||
     ! grep -qx "PKG_LIBS := -lfake" "$tmp/out" ||
     ! grep -qx "PKG_LIBS_STATIC := -lfake -lfakelapack -lgfortran -lquadmath -lm" "$tmp/out" ||
     ! grep -qx "TEST_NEEDS := " "$tmp/out"; then
  echo "FAIL: deps.sh as root: apt-get log '$(cat "$tmp/apt-get.log")', output '$(cat "$tmp/out")'"; ok=0
fi

rm -f "$tmp/apt-get.log"
if ! deps || [ -f "$tmp/apt-get.log" ] || ! grep -qx "TEST_NEEDS := " "$tmp/out"; then
  echo "FAIL: deps.sh with everything present ran apt-get or failed: $(cat "$tmp/err")"; ok=0
fi

cp "$tmp/bin/id.user" "$tmp/bin/id"
rm -f "$tmp/gfortran-installed" "$tmp/cxx/g++"
if ! deps || [ -f "$tmp/apt-get.log" ]; then
  echo "FAIL: deps.sh as non-root with make test's packages missing failed or ran apt-get: $(cat "$tmp/err")"; ok=0
elif ! grep -qx "TEST_NEEDS := g++ libgfortran-12-dev" "$tmp/out" ||
     ! grep -q "apt-get install g++ libgfortran-12-dev" "$tmp/err"; then
  echo "FAIL: deps.sh as non-root, make test's packages missing: output '$(cat "$tmp/out")', stderr '$(cat "$tmp/err")'"; ok=0
fi

# make test stops at once with that command (TEST_NEEDS from the command
# line overrides build/config.mk's; -n: nothing is built either way).
if make -n test TEST_NEEDS="g++ libgfortran-12-dev" > "$tmp/make" 2>&1 ||
   ! grep -q "make test needs the Debian packages g++ libgfortran-12-dev: run as root apt-get install g++ libgfortran-12-dev" "$tmp/make"; then
  echo "FAIL: make test with TEST_NEEDS set: $(cat "$tmp/make")"; ok=0
fi
[ $ok = 1 ] && echo "PASS: dependency step: names the apt-get command as non-root, installs the build's and make test's packages as root, idle when complete; make test names what it lacks"
