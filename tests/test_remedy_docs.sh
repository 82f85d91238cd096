#!/bin/sh
# test_remedy_docs.sh: the statements of docs/theory.md sections 9, 10 and 12.4 and docs/guide.md questions 5-6, rerun against the library.
# 1. Every command block of those docs that runs examples/remedy_figdata is
#    rerun and its output compared with the text, line for line, so that no
#    number shown there can drift from the library.
# 2. The numbers that have a closed form are recomputed independently of the
#    library (the PySPH rings limit from the cubic's 2 dx mode, the
#    background pressure that cancels a Tait tension) and compared with the
#    docs; the prose's rounded numbers are compared with the blocks' output.
# 3. The test counts and worst errors quoted in theory.md 10.4 are those the
#    remedies' tests print in their full tier.  This part alone runs with
#    --full (make check-full), and prints the four programs' own PASS and
#    FAIL lines too; make test runs those programs' make test tiers on
#    their own, and parts 1, 2 and 4 here.
# 4. remedy_figdata refuses bad options (status 2, the option named, nothing
#    on stdout), and the figures are wired and committed.
B=${B:-build}
case "${1:-}" in
--full | "") ;;
*) echo "usage: $0 [--full]" >&2; exit 2 ;;
esac
RF=$B/examples/remedy_figdata
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

pass() { echo "PASS: remedy docs: $*"; }
fail() { echo "FAIL: remedy docs: $*"; }

if [ ! -x "$RF" ]; then
  fail "$RF is not built"
  exit 1
fi

# --- 3. The test counts of theory.md 10.4 ---------------------------------
if [ "${1:-}" = --full ]; then
  for t in '' _generic _nd _vectors; do
    "$B/tests/test_remedies$t" --full || echo "FAIL: remedy docs: test_remedies$t --full exited with status $?"
  done > "$tmp/remedies.out" 2>&1
  grep -v '^# [0-9]* passed' "$tmp/remedies.out"
  awk '/^### 10.4/ { on = 1; next } /^##/ { on = 0 } on' docs/theory.md | tr "\n" " " | tr -s " " > "$tmp/s104"
  # Each "N checks" with its "worst W" or "worst relative error W" must be a
  # pair the tests print.
  grep -o '[0-9][0-9]* checks\(, worst [0-9.e-]*[0-9]\| where[^,]*, worst relative error [0-9.e-]*[0-9]\|, worst relative error [0-9.e-]*[0-9]\)\{0,1\}' \
    "$tmp/s104" > "$tmp/claims"
  missing=""
  n=0
  while read -r claim; do
    n=$((n + 1))
    cnt=${claim%% checks*}
    worst=$(echo "$claim" | sed -n 's/.*worst \(relative error \)\{0,1\}\([0-9.e+-]*[0-9]\).*/\2/p')
    if grep -q "($cnt checks, worst ${worst:-[0-9.e-]*} of tolerance)" "$tmp/remedies.out"; then
      :
    elif grep -q "$cnt meaningful checks, worst relative error ${worst:-[0-9.e-]*}\$" "$tmp/remedies.out"; then
      :
    else
      missing="$missing [$claim]"
    fi
  done < "$tmp/claims"
  fails=$(grep -c '^FAIL' "$tmp/remedies.out")
  if [ "$n" -ge 16 ] && [ -z "$missing" ] && [ "$fails" = 0 ]; then
    pass "the $n test counts and worst errors quoted in theory.md 10.4 are what test_remedies* print"
  else
    fail "theory.md 10.4 quotes counts the tests do not print ($n claims, $fails failing tests):$missing"
  fi
  exit 0
fi

# --- 1. The command blocks ------------------------------------------------
# In a fenced block (its lines taken without the fence's own indentation,
# as in a list item), a command starts with "$ " and continues over the
# indented lines after it; the other lines are its expected output.  Only
# blocks whose commands run remedy_figdata are taken (the others belong to
# tests/test_docs.sh and tests/test_map*.sh).  build/ in a command is $B.
for doc in docs/theory.md docs/guide.md; do
  awk -v dir="$tmp" -v tag="$(basename "$doc" .md)" '
    function flush() { if (n && ours) { k++; f = dir "/" tag "_" k; printf "%s", cmd > (f ".sh"); printf "%s", out > (f ".want"); close(f ".sh"); close(f ".want"); print NR0 > (f ".line"); close(f ".line") } n = 0; ours = 0; cmd = ""; out = "" }
    /^[ \t]*```/ { if (fence) flush(); else { match($0, /^[ \t]*/); ind = RLENGTH } fence = !fence; next }
    fence { $0 = substr($0, ind + 1) }
    fence && /^\$ / { if (!n) NR0 = NR; n = 1; line = substr($0, 3); cmd = cmd line "\n"; if (line ~ /remedy_figdata/) ours = 1; incmd = 1; next }
    fence && incmd && /^[ \t]/ { cmd = cmd $0 "\n"; if ($0 ~ /remedy_figdata/) ours = 1; next }
    fence && n { incmd = 0; out = out $0 "\n"; next }
    END { if (fence) print "unterminated fence" > "/dev/stderr" }' "$doc"
done
nblocks=0
bad=""
for f in "$tmp"/*.sh; do
  [ -e "$f" ] || continue
  nblocks=$((nblocks + 1))
  b=${f%.sh}
  sed "s#build/examples/#$B/examples/#g" "$f" > "$b.run"
  sh "$b.run" > "$b.got" 2> "$b.err"
  if ! cmp -s "$b.got" "$b.want"; then
    bad="$bad
$(basename "$b") (line $(cat "$b.line")): $(diff "$b.want" "$b.got" | head -6)"
  fi
done
if [ "$nblocks" -lt 9 ]; then
  fail "only $nblocks remedy_figdata blocks found in theory.md and guide.md (expected 9 or more)"
elif [ -n "$bad" ]; then
  fail "blocks whose output differs from the docs ($nblocks blocks):$bad"
else
  pass "each of the $nblocks remedy_figdata command blocks of theory.md 9, 10 and 12.4 and guide.md 5-6 prints what the docs show"
fi

# --- 2. Closed forms and prose -------------------------------------------
# The rings setting (cubic, h = 1.5 dx0, dp = dx0, dx = dx0 (1 - eta)): for
# dx in (1, 4/3) only the first shell is odd and inside the support, so the
# 2 dx mode's s(pi) of the symmetric form in tension has the sign of
#   w'' - eps f^4 (w'' + 4 w'^2 / w),  q = dx / 1.5,  f = w(q) / w(2/3),
# with w = 1 - 1.5 q^2 + 0.75 q^3 the cubic's inner piece (its constant
# C/h^3 is common to both terms).  The limit is its root, by bisection in
# awk; the docs print it to 4 decimals (5e-5), so 1e-4 is allowed.
rings_doc=$(awk '/rings --eps \$e/ { getline; getline a; getline b; getline c; print a, b, c; exit }' docs/guide.md)
rings_cf=$(awk 'function g(eta, e,   dx, q, w, w1, w2, f) { dx = 1 - eta; q = dx / 1.5
                    w = 1 - 1.5 * q * q + 0.75 * q * q * q; w1 = -3 * q + 2.25 * q * q; w2 = -3 + 4.5 * q
                    f = w / (1 - 1.5 * 4 / 9 + 0.75 * 8 / 27); return w2 - e * f ^ 4 * (w2 + 4 * w1 * w1 / w) }
                BEGIN { split("0.2 0.3 0.5", E, " ")
                  for (i = 1; i <= 3; i++) { lo = -0.01; hi = -0.33
                    for (k = 0; k < 60; k++) { m = (lo + hi) / 2; if (g(m, E[i]) > 0) hi = m; else lo = m }
                    printf "%s%.6f", (i > 1 ? " " : ""), lo } }')
check_rings=$(echo "$rings_doc $rings_cf" | awk '{ for (i = 1; i <= 3; i++) { d = $i - $(i + 3); if (d > 1e-4 || -d > 1e-4) bad = bad " eps#" i ": docs " $i ", closed form " $(i + 3) }
                                               print (NF == 6 && bad == "") ? "ok" : "got: " $0 bad }')
if [ "$check_rings" = ok ]; then
  pass "rings working range -0.2050, -0.2464, -0.3003 (eps 0.2, 0.3, 0.5) = the root of the cubic's 2 dx mode ($rings_cf)"
else
  fail "rings limit against the closed form: $check_rings"
fi

# Tait: the smallest P_b that cures the cubic at h = 1.3 dx (a scene that is
# stable at zero stress and in compression) is the tension itself,
# T = (K/gamma) (1 - (1 - eta)^-gamma); the docs print 6 digits of a
# bisection to 1e-11, so 1e-7 is allowed.
pb=$(awk '/--axis pb --lo 0 --hi 0.1 --eos tait/ { getline; getline a; getline b; print a, b; exit }' docs/theory.md)
check_pb=$(echo "$pb" | awk '{ t1 = (1 - 1.02 ^ -7) / 7; t2 = (1 - 1.05 ^ -7) / 7
                               d1 = $1 - t1; d2 = $3 - t2; if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2
                               print (NF == 4 && $2 == 0.1 && $4 == 0.1 && d1 < 1e-7 && d2 < 1e-7) ? "ok" : "got " $0 ", want " t1 " and " t2 }')
if [ "$check_pb" = ok ]; then
  pass "Tait: the P_b that removes the tensile instability is the tension (1 - (1 - eta)^-7)/7 at strain -0.02 and -0.05"
else
  fail "background pressure against the closed form: $check_pb"
fi

# Prose against the blocks: rounded numbers quoted in the text.
prose_ok=1
want_phrase() { # file phrase what
  if ! grep -F -q -- "$2" "$1"; then
    fail "$1 does not say '$2' ($3)"
    prose_ok=0
  fi
}
lim=$("$RF" rings --eps 0.3 | tail -1)
want_phrase docs/guide.md "about $(awk -v l="$lim" 'BEGIN { printf "%.0f", -100 * l }')% stretch" "rings, eps 0.3: $lim"
want_phrase docs/guide.md "(dx = $(awk -v l="$lim" 'BEGIN { printf "%.3f", 1 - l }') dx0, where h/dx has fallen to $(awk -v l="$lim" 'BEGIN { printf "%.1f", 1.5 / (1 - l) }'))" "rings, eps 0.3"
l5=$("$RF" rings --eps 0.5 | tail -1)
want_phrase docs/guide.md "($(awk -v l="$l5" 'BEGIN { printf "%.0f", -100 * l }')% with eps = 0.5)" "rings, eps 0.5: $l5"
l0=$("$RF" rings --eps 0 | tail -1)
want_phrase docs/guide.md "up to a stretch of $(awk -v l="$l0" 'BEGIN { printf "%.2f", -100 * l }')%" "rings without AS: $l0"
lf=$("$RF" rings --eps 0.3 --h 2 --frozen | tail -1)
want_phrase docs/guide.md "(frozen R would hold to $(awk -v l="$lf" 'BEGIN { printf "%.0f", -100 * l }')%)" "rings h = 2 dx0 frozen: $lf"
e2=$("$RF" intervals --axis strain --lo -0.2 --hi -0.001 --hdx 2 --eps 0.3 | awk 'NR == 2 { printf "%.1f", -100 * $1 }')
e25=$("$RF" intervals --axis strain --lo -0.2 --hi -0.001 --hdx 2.5 --eps 0.3 | awk 'NR == 2 { printf "%.1f", -100 * $1 }')
want_phrase docs/guide.md "beyond $e2% tension, at 2.5 dx beyond $e25%" "h/dx 2 and 2.5, per particle"
kdk=$("$RF" dtmax --hdx 1.2 --density summation --strain 0.02 | awk '$1 == "leapfrog" { l = $3 } $1 == "kdk" { k = $3 } $1 == "pec" { p = $3 } END { print (l == k && p == 0) ? "ok" : l " " k " " p }')
[ "$kdk" = ok ] || { fail "without viscosity KDK = leapfrog and PEC 0: $kdk"; prose_ok=0; }
[ $prose_ok = 1 ] && pass "the rounded numbers of guide.md question 5 and 6 are the program's (25% and 30% stretch, h/dx 1.2, 0.42%, 52%, 4.5% and 6.5% tension; KDK = leapfrog, PEC 0 without viscosity)"

# The integrator's confirmation of the rings limit (guide.md question 5)
# comes from tests/test_scheme_rings.c, part of make test (which builds it
# before running this script).
if [ -x "$B/tests/test_scheme_rings" ]; then
  "$B/tests/test_scheme_rings" > "$tmp/rings.out" 2>&1
  miss=""
  for x in "eta -0.2264: 2 dx mode measured |lambda| - 1 = 4.45e-13 (analysis 0)" \
    "largest RMS over 20000 steps 1 times the first" "rate 0.3044784063 c/dx0 units, predicted 0.3044784094" \
    "rate 0.303077018 c/dx0 units, predicted 0.3030770287"; do
    grep -F -q -- "$x" "$tmp/rings.out" || miss="$miss [$x]"
  done
  if [ -z "$miss" ] && ! grep -q '^FAIL' "$tmp/rings.out"; then
    pass "the integrator's rings numbers quoted in guide.md are what tests/test_scheme_rings prints"
  else
    fail "tests/test_scheme_rings does not print what guide.md quotes:$miss"
  fi
else
  fail "$B/tests/test_scheme_rings is not built (make test builds it; the rings numbers of guide.md are unchecked)"
fi

# The per-lattice numbers of guide.md question 5 come from
# tests/test_as_lattices.c, part of make test (its quick tier: the parts
# these numbers come from, without part 1's interval scans, which make
# test runs in the program itself).
if [ -x "$B/tests/test_as_lattices" ]; then
  SPHSTAB_TEST_QUICK=1 "$B/tests/test_as_lattices" > "$tmp/lat.out" 2>&1
  miss=""
  for x in "eps 0: S_xx 0.02848, S_yy 4.61e-05 (rate 0.1688); eps 0.3: S_xx -0.02332, S_yy 0.005298 (rate 0.07279)" \
    "(pi, 0) transverse: measured 0.07278713, predicted 0.07278713 per unit time" \
    "eta -0.001: stress -0.00143 (compression), fastest theta/pi (0.450, 0.450)" \
    "eta -0.05: stress 0.0996, fastest (pi, 0) transverse: S_xx -0.0872, S_yy 0.04, rate 0.2"; do
    grep -F -q -- "$x" "$tmp/lat.out" || miss="$miss [$x]"
  done
  for x in "(S_xx = +0.0285 in units dx = m = K = 1, growth 0.169)" "(S_yy = +4.6e-5)" "(S_xx = -0.0233)" \
    "(S_yy = +0.0053, growth 0.0728 per unit time)" "grows at 0.07278713 per unit" "the analysis' 0.07278713" \
    "(the stress is -0.00143 K)" "(theta = (0.45," "(S_xx = -0.087 but S_yy = +0.040, growth 0.2 per unit time)"; do
    grep -F -q -- "$x" docs/guide.md || miss="$miss [guide: $x]"
  done
  if [ -z "$miss" ] && ! grep -q '^FAIL' "$tmp/lat.out"; then
    pass "the per-lattice artificial-stress numbers of guide.md are what tests/test_as_lattices prints"
  else
    fail "guide.md and tests/test_as_lattices disagree:$miss"
  fi
else
  fail "$B/tests/test_as_lattices is not built (make test builds it)"
fi

# --- 4. Bad options and the figures -------------------------------------
refused=""
# Each case: the arguments, then after "|" the name the message must contain.
while IFS='|' read -r args name; do
  # shellcheck disable=SC2086
  "$RF" $args > "$tmp/out" 2> "$tmp/err"
  st=$?
  if [ $st -ne 2 ] || [ -s "$tmp/out" ] || ! grep -q -- "$name" "$tmp/err"; then
    refused="$refused [$args: status $st, stdout '$(head -c 80 "$tmp/out")', stderr '$(cat "$tmp/err")']"
  fi
done << 'EOF'
bogus|'bogus'
|COMMAND
rings --eps abc|--eps
map --cols 0|--cols
map --cols 2.5|--cols
rings --hdx -1|--hdx
dtmax --kernel nosuch|--kernel
intervals --axis dt --lo 0.1|--lo and --hi
intervals --axis nosuch --lo 0 --hi 1|--axis
intervals --axis pb --lo 0 --hi 1|--eos tait
intervals --axis strain --lo 0 --hi -1|--lo
dtmax --strain 1|--strain
dtmax --unknown 1|--unknown
dtmax --alpha|--alpha
dtmax --alpha nan|--alpha
range --eps 1:0|--eps
dtmax --dim 2 --density neighbour|--density
dtmax --dim 4|--dim
rings --h 0|--h
dtmax --cfl 0|--cfl
EOF
# A parameter set the library refuses: status 1, the field named, no output.
"$RF" dtmax --eps 0.3 --dp 5 > "$tmp/out" 2> "$tmp/err"
st=$?
if [ $st -ne 1 ] || [ -s "$tmp/out" ] || ! grep -q as_dp "$tmp/err"; then
  refused="$refused [--dp 5: status $st, stderr '$(cat "$tmp/err")']"
fi
if "$RF" --help > "$tmp/out" 2>&1 && grep -q '^usage: remedy_figdata' "$tmp/out" && [ -z "$refused" ]; then
  pass "remedy_figdata refuses bad options (status 2, the option named, no output) and bad scenes (status 1, the field named); --help prints the usage"
else
  fail "remedy_figdata's bad input:$refused"
fi

figs=ok
for f in remedy_map remedy_range; do
  [ -f "docs/gp/$f.gp" ] || figs="docs/gp/$f.gp is missing"
  grep -q "plot $f.gp $f.png" mk/figures.sh || figs="mk/figures.sh does not render $f.png"
  [ -s "docs/figures/$f.png" ] || figs="docs/figures/$f.png is not committed"
  grep -q "(figures/$f.png)" docs/guide.md || figs="guide.md does not show $f.png"
done
if [ "$figs" = ok ]; then
  pass "remedy_map.png and remedy_range.png: scripts, rendered by mk/figures.sh, committed, shown in guide.md"
else
  fail "figures: $figs"
fi
