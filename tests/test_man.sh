#!/bin/sh
# test_man.sh: docs/sphstab-map.1 against the program: every option of --help in the manual and
# every option of the manual in --help, rendered by man -l and groff -ww without a warning, the
# program's installed name throughout.
# Without man or groff (Debian's man-db and groff-base) the rendering is not checked, and the test
# says so in its PASS line.
B=${B:-build}
M=$B/sphstab-map
P=docs/sphstab-map.1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok=1
fail() { echo "FAIL: $1"; ok=0; }
opts() { grep -o -- '--[a-z][a-z0-9-]*' "$1" | sort -u; }

"$M" --help > "$tmp/help" || fail "$M --help exited with status $?"
if ! command -v man > /dev/null 2>&1 || ! command -v groff > /dev/null 2>&1; then
  # The source then: each option as the page writes it, \- for each dash.
  sed 's/\\-/-/g; s/\\f[BIRP]//g' "$P" > "$tmp/man"
  how="its source (man or groff is not installed: the rendering is not checked)"
else
  groff -ww -man -Tutf8 "$P" > /dev/null 2> "$tmp/groff"
  [ -s "$tmp/groff" ] && fail "groff -ww warns about $P: $(head -5 "$tmp/groff")"
  MANWIDTH=80 man -l "$P" 2> "$tmp/manerr" | col -b > "$tmp/man"
  [ -s "$tmp/manerr" ] && fail "man -l $P: $(head -5 "$tmp/manerr")"
  # An option run into the next word (.BR with a sentence after it) renders as --at-strain.In2D.
  glued=$(grep -o -- '--[a-z][a-z0-9-]*[.,;:][A-Za-z][^ ]*' "$tmp/man" | head -3 | tr '\n' ' ')
  [ -n "$glued" ] && fail "options run into the text in the rendered page: $glued"
  how="man -l and groff -ww, without a warning"
fi
opts "$tmp/help" > "$tmp/h.opts"
opts "$tmp/man" > "$tmp/m.opts"
only_help=$(comm -23 "$tmp/h.opts" "$tmp/m.opts" | tr '\n' ' ')
only_man=$(comm -13 "$tmp/h.opts" "$tmp/m.opts" | tr '\n' ' ')
[ -z "$only_help" ] || fail "options of --help missing from $P: $only_help"
[ -z "$only_man" ] || fail "options of $P that --help does not know: $only_man"
grep -q 'stability_map' "$P" "$tmp/help" && fail "the manual or --help says stability_map: $(grep -n stability_map "$P" | head -2)"
v=$(sed -n 's/^#define SPHSTAB_VERSION "\(.*\)"$/\1/p' include/sphstab/status.h)
[ "$("$M" --version)" = "sphstab-map (sphstab) $v" ] || fail "--version: '$("$M" --version)', want 'sphstab-map (sphstab) $v'"
[ "$(head -1 "$tmp/help")" = "Usage: sphstab-map [OPTION]..." ] || fail "--help's usage line: $(head -1 "$tmp/help")"
[ $ok = 1 ] && echo "PASS: the manual and --help name the same $(wc -l < "$tmp/h.opts") options; the page read through $how; --version and usage say sphstab-map $v"
