#!/bin/sh
# test_help.sh: `make help` lists every target once, one line each, and
# plain `make` builds the libraries, every example and the program sphstab-map.
# The targets are the phony ones declared in the Makefile and mk/*.mk (every
# user-facing target is declared .PHONY there); a line of make help is
# "make TARGET  description".  The default goal is read from make's own
# database (make -p), so no build runs here.
unset MAKEFLAGS MFLAGS SANITIZE
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }

sed -n 's/^\.PHONY:[[:space:]]*//p' Makefile mk/*.mk | tr ' \t' '\n\n' | sed '/^$/d' | sort -u > "$tmp/phony"
make -s help > "$tmp/help" 2>&1 || fail "make help exited with status $?"
bad=$(grep -v -E '^make [a-z][a-z0-9-]* +[^ ]' "$tmp/help")
[ -z "$bad" ] || fail "make help: lines that are not 'make TARGET  description': $bad"
awk '{ print $2 }' "$tmp/help" | sort > "$tmp/listed"
dup=$(uniq -d "$tmp/listed")
[ -z "$dup" ] || fail "make help lists more than once: $dup"
missing=$(sort -u "$tmp/listed" | comm -13 - "$tmp/phony" | tr '\n' ' ')
[ -z "$missing" ] || fail "make help does not list the targets: $missing"
extra=$(sort -u "$tmp/listed" | comm -23 - "$tmp/phony" | tr '\n' ' ')
[ -z "$extra" ] || fail "make help lists targets that do not exist: $extra"

# The default goal and what it depends on.
make -s -p -n help > "$tmp/db" 2>/dev/null
goal=$(sed -n 's/^\.DEFAULT_GOAL := //p' "$tmp/db")
[ "$goal" = all ] || fail "the default goal is '$goal', want all"
alldeps=$(sed -n 's/^all: //p' "$tmp/db")
for d in lib examples build/sphstab-map; do
  echo " $alldeps " | grep -q " $d " || fail "all does not depend on $d (all: $alldeps)"
done
libdeps=$(sed -n 's/^lib: //p' "$tmp/db")
for l in libsphstab.a libsphstab.so; do
  echo "$libdeps" | grep -q "build/$l" || fail "make lib does not build build/$l* (lib: $libdeps)"
done
exdeps=$(sed -n 's/^examples: //p' "$tmp/db")
for f in examples/*.c; do
  e=build/examples/$(basename "$f" .c)
  echo " $exdeps " | grep -q " $e " || fail "plain make does not build $e"
done
n=$(wc -l < "$tmp/phony")
[ $ok = 1 ] && echo "PASS: make help lists each of the $n targets once; the default goal builds the libraries, every example and sphstab-map"
