#!/bin/sh
# test_deps.sh: the dependency step mk/deps.sh with fake pkg-config, id and
# apt-get on the PATH: as non-root it names the exact apt-get command and
# fails; as root it calls apt-get install with the missing packages; with
# everything present it prints the make variables and installs nothing.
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
  *--libs*) echo "-lfake" ;;
esac
EOS
cat > "$tmp/bin/apt-get" <<'EOS'
#!/bin/sh
echo "$*" >> "$FAKE_DIR/apt-get.log"
case "$*" in *libgsl-dev*) touch "$FAKE_DIR/gsl-installed" ;; esac
EOS
printf '#!/bin/sh\necho 1000\n' > "$tmp/bin/id.user"
printf '#!/bin/sh\necho 0\n' > "$tmp/bin/id.root"
chmod +x "$tmp/bin/"*
export FAKE_DIR="$tmp"
ok=1

cp "$tmp/bin/id.user" "$tmp/bin/id"
if PATH="$tmp/bin:$PATH" sh mk/deps.sh > "$tmp/out" 2> "$tmp/err"; then
  echo "FAIL: deps.sh succeeded as non-root with GSL missing"; ok=0
elif ! grep -q "apt-get install libgsl-dev" "$tmp/err" || [ -f "$tmp/apt-get.log" ]; then
  echo "FAIL: deps.sh as non-root: '$(cat "$tmp/err")'"; ok=0
fi

cp "$tmp/bin/id.root" "$tmp/bin/id"
if ! PATH="$tmp/bin:$PATH" sh mk/deps.sh > "$tmp/out" 2> "$tmp/err"; then
  echo "FAIL: deps.sh as root: $(cat "$tmp/err")"; ok=0
elif ! grep -q "install -y --no-install-recommends libgsl-dev" "$tmp/apt-get.log" ||
     grep -q lapacke "$tmp/apt-get.log" || ! grep -q "PKG_LIBS := -lfake" "$tmp/out"; then
  echo "FAIL: deps.sh as root: apt-get log '$(cat "$tmp/apt-get.log")', output '$(cat "$tmp/out")'"; ok=0
fi

rm -f "$tmp/apt-get.log"
if ! PATH="$tmp/bin:$PATH" sh mk/deps.sh > "$tmp/out" 2> "$tmp/err" || [ -f "$tmp/apt-get.log" ]; then
  echo "FAIL: deps.sh with everything present ran apt-get or failed"; ok=0
fi
[ $ok = 1 ] && echo "PASS: dependency step: names the apt-get command as non-root, installs as root, idle when complete"
