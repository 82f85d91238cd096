#!/bin/sh
# layers.sh: the build's check that lib/ runs one way.  Usage:
#   sh mk/layers.sh ARCHIVE LAYERS...
# where each LAYERS word is one floor of lib/, lowest first, and a floor
# may name several folders joined by commas (folders of one floor stand
# beside each other and must not use each other).  It fails (exit 1,
# naming the offending objects or headers) when
#   - an object of the archive needs a symbol defined in an object of a
#     higher floor, or of another folder of its own floor;
#   - objects use each other, directly or around a loop (nm: an object
#     uses another when it needs a symbol the other defines);
#   - a header or source of lib/ includes a file of a higher floor, or the
#     #include graph of lib/ has a cycle.
# An object's folder is taken from its name, which the Makefile gives as
# folder__file.o (lib/core/num.c -> core__num.o).
set -u
ar=$1
shift
[ -f "$ar" ] || { echo "layers.sh: no archive $ar" >&2; exit 1; }
floors=$*
NM=${NM:-nm}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$NM" -A --defined-only "$ar" 2>/dev/null | awk '$2 ~ /^[TDBRVWG]$/ { n = split($1, p, ":"); print p[n - 1], $3 }' > "$tmp/def.txt"
"$NM" -A -u "$ar" 2>/dev/null | awk '$2 == "U" { n = split($1, p, ":"); print p[n - 1], $3 }' > "$tmp/use.txt"
# The #include graph of lib/: "file included-file" with paths under lib/.
for f in $(find lib -name '*.[ch]' | LC_ALL=C sort); do
  d=$(dirname "$f")
  sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" | while read -r inc; do
    if [ -f "$d/$inc" ]; then
      echo "$f $d/$inc"
    elif [ -f "lib/$inc" ]; then
      echo "$f lib/$inc"
    fi
  done
done | sed 's|/\./|/|g' > "$tmp/inc.txt"
awk -v floors="$floors" '
function floor_of(folder) { return (folder in rank) ? rank[folder] : -1 }
function obj_folder(o,   p) { p = index(o, "__"); return p > 0 ? substr(o, 1, p - 1) : "" }
function file_folder(f,   n, q) { n = split(f, q, "/"); return n >= 3 ? q[2] : "" }
function visit(v,   w, k, n, nb) {
  state[v] = 1
  n = split(adj[v], nb, " ")
  for (k = 1; k <= n; k++) {
    w = nb[k]
    if (w == "") continue
    if (state[w] == 1) { cyc = cyc "\n  " v " -> " w; found = 1 }
    else if (state[w] == 0) visit(w)
  }
  state[v] = 2
}
BEGIN {
  nf = split(floors, fl, " ")
  for (i = 1; i <= nf; i++) { m = split(fl[i], parts, ","); for (j = 1; j <= m; j++) rank[parts[j]] = i }
}
FILENAME ~ /def.txt$/ { def[$2] = $1; next }
FILENAME ~ /use.txt$/ {
  if (!($2 in def) || def[$2] == $1) next
  o = $1; t = def[$2]
  key = o " " t
  if (!(key in seen)) { seen[key] = 1; adj[o] = adj[o] " " t; nodes[o] = 1; nodes[t] = 1 }
  fo = obj_folder(o); ft = obj_folder(t)
  if (floor_of(fo) < 0) bad = bad "\n  " o ": its folder is not a floor of lib/"
  else if (floor_of(ft) > floor_of(fo) || (floor_of(ft) == floor_of(fo) && ft != fo))
    bad = bad "\n  " o " uses " t " (" $2 ")"
  next
}
FILENAME ~ /inc.txt$/ {
  f = $1; t = $2
  key = f " " t
  if (!(key in seen)) { seen[key] = 1; adj[f] = adj[f] " " t; nodes[f] = 1; nodes[t] = 1 }
  ff = file_folder(f); ft = file_folder(t)
  if (ff != "" && ft != "" && (floor_of(ft) > floor_of(ff) || (floor_of(ft) == floor_of(ff) && ft != ff)))
    bad = bad "\n  " f " includes " t
  next
}
END {
  for (v in nodes) if (state[v] == 0) visit(v)
  if (found) bad = bad "\n  a cycle:" cyc
  if (bad != "") { print "layers.sh: lib/ does not run one way:" bad > "/dev/stderr"; exit 1 }
}' "$tmp/def.txt" "$tmp/use.txt" "$tmp/inc.txt"
