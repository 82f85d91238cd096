#!/bin/sh
# test_abi.sh: a program built against this header runs unchanged against a
# later library whose sphstab_params has a field appended (docs/api.md,
# "Binary compatibility").  The later library is this source tree built
# from a copy of the headers with `double future_field;` appended to
# sphstab_params, defaulting to 42, and a check that refuses any other
# value naming the field: the program's shorter struct, followed in memory
# by 0xA5 guard bytes, is accepted only if the library took the default for
# the field it lacks instead of reading past `size`.  The program must print
# the same lines against both libraries, and the library must write no
# byte past `size` (the guard is checked).  A program built against the
# later header is refused by this library (status EINVAL, field "size"),
# not misread.
set -u
B=${B:-build}
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
libs=$(sed -n 's/^PKG_LIBS := //p' "$B/config.mk")
cflags=$(sed -n 's/^PKG_CFLAGS := //p' "$B/config.mk")

# The later headers and library.
cp -r include "$tmp/include"
sed -i 's/^  double deviatoric_prestress\[9\];$/  double deviatoric_prestress[9];\n  double future_field;/' \
  "$tmp/include/sphstab/analysis.h"
mkdir -p "$tmp/lib/plan"
cp lib/plan/params.c "$tmp/lib/plan/params.c"
sed -i -e 's/\.deviatoric_prestress = {0}}/.deviatoric_prestress = {0}, .future_field = 42.0}/' \
  -e 's/^  if (!prestress_ok(p, &v))$/  if (p->future_field != 42.0)\n    return fail(\&v, SPHSTAB_EINVAL, "future_field", "read past size"), v;\n&/' \
  "$tmp/lib/plan/params.c"
if ! grep -q 'double future_field;' "$tmp/include/sphstab/analysis.h" ||
  ! grep -q '\.future_field = 42\.0' "$tmp/lib/plan/params.c" ||
  ! grep -q 'p->future_field != 42.0' "$tmp/lib/plan/params.c"; then
  fail "abi: the edits that make the later library did not apply (the struct's or params.c's text changed)"
  exit 1
fi
mkdir -p "$tmp/later" "$tmp/obj"
n=0
for f in lib/*/*.c; do
  src=$f
  [ "$f" = lib/plan/params.c ] && src=$tmp/lib/plan/params.c
  n=$((n + 1))
  $CC -std=c99 -O0 -fPIC -I"$tmp/include" -Iinclude -Ilib $cflags -c "$src" \
    -o "$tmp/obj/$n.o" 2> "$tmp/cc.err" || { fail "abi: $f does not compile with the later header: $(head -3 "$tmp/cc.err")"; exit 1; }
done
# (-I$tmp/include first: the library's sources see the later header.)
$CC -shared -Wl,-soname,libsphstab.so.2 -o "$tmp/later/libsphstab.so.2" "$tmp"/obj/*.o $libs -lm ||
  { fail "abi: the later library does not link"; exit 1; }

# The program against this header; the same against the later header.
$CC -std=c99 -Iinclude tests/abi_prog.c -o "$tmp/prog" -L"$B" -l:libsphstab.so.2 -lm &&
  $CC -std=c99 -I"$tmp/include" tests/abi_prog.c -o "$tmp/prog_later" -L"$tmp/later" -l:libsphstab.so.2 -lm ||
  { fail "abi: the program does not build"; exit 1; }
LD_LIBRARY_PATH=$B "$tmp/prog" > "$tmp/now.out" 2>&1
LD_LIBRARY_PATH=$tmp/later "$tmp/prog" > "$tmp/later.out" 2>&1
size=$(sed -n 's/^size //p' "$tmp/now.out")
if cmp -s "$tmp/now.out" "$tmp/later.out" && grep -q '^rate [0-9]' "$tmp/now.out" &&
  grep -q "^get_params: status 0, size $size, equal 1, guard intact 1\$" "$tmp/now.out"; then
  echo "PASS: abi: a program built against this header (size $size) prints the same against a library with a field appended: $(sed -n 2p "$tmp/now.out")"
else
  fail "abi: this library and the later one differ for the same program: $(paste -d'|' "$tmp/now.out" "$tmp/later.out" | tr '\n' ' ')"
fi
LD_LIBRARY_PATH=$tmp/later "$tmp/prog_later" > "$tmp/ll.out" 2>&1
later_size=$(sed -n 's/^size //p' "$tmp/ll.out")
LD_LIBRARY_PATH=$B "$tmp/prog_later" > "$tmp/lo.out" 2>&1
if [ "$later_size" -gt "$size" ] &&
  grep -q "^rate $(sed -n 's/^rate \([^ ]*\).*/\1/p' "$tmp/now.out") " "$tmp/ll.out" &&
  grep -q '^alloc: status [0-9]* (size: must be sizeof' "$tmp/lo.out"; then
  echo "PASS: abi: the later program (size $later_size) runs on the later library and is refused by this one naming size"
else
  fail "abi: the later program: on the later library '$(tr '\n' ' ' < "$tmp/ll.out")', on this one '$(tr '\n' ' ' < "$tmp/lo.out")'"
fi
[ $ok = 1 ]
