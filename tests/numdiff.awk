# numdiff.awk: compare two text files field by field, numbers with a tolerance, everything else exactly.
# Usage: awk -v rtol=R -v atol=A -v name=NAME -f tests/numdiff.awk EXPECTED ACTUAL
# Fields are separated by blanks and commas.  Two numbers a (expected) and b
# agree when |a - b| <= atol + rtol |a|; other fields (words, inf, nan, map
# glyphs) must be equal.  Prints one PASS or FAIL line (tests/run.sh counts
# them) with the worst error as a fraction of the tolerance, and the first few
# differences.  POSIX awk; no gawk extensions.

function isnum(s) {
  return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/
}

function fail(msg) {
  nbad++
  if (nbad <= 8)
    printf "  %s\n", msg
}

BEGIN {
  if (rtol == "") rtol = 1e-9
  if (atol == "") atol = 0
  if (name == "") name = ARGV[2]
  nbad = 0; nnum = 0; worst = 0
}

# First file: keep its lines.
FILENAME == ARGV[1] { exp_line[FNR] = $0; nexp = FNR; next }

{
  nact = FNR
  if (FNR > nexp) { fail(sprintf("line %d: extra line '%s'", FNR, $0)); next }
  ne = split(exp_line[FNR], e, /[ \t,]+/)
  na = split($0, a, /[ \t,]+/)
  if (ne != na) {
    fail(sprintf("line %d: %d fields, want %d", FNR, na, ne))
    next
  }
  for (i = 1; i <= ne; i++) {
    if (isnum(e[i]) && isnum(a[i])) {
      x = e[i] + 0; y = a[i] + 0
      d = x - y; if (d < 0) d = -d
      ax = x < 0 ? -x : x
      tol = atol + rtol * ax
      nnum++
      r = tol > 0 ? d / tol : (d > 0 ? 1e300 : 0)
      if (r > worst) worst = r
      if (d > tol)
        fail(sprintf("line %d field %d: got %s, want %s (|diff| %.3g > %.3g)", FNR, i, a[i], e[i], d, tol))
    } else if (e[i] != a[i]) {
      fail(sprintf("line %d field %d: got '%s', want '%s'", FNR, i, a[i], e[i]))
    }
  }
}

END {
  if (nact < nexp) fail(sprintf("%d lines, want %d", nact, nexp))
  if (nbad == 0)
    printf "PASS: %s (%d numbers within %g + %g |x|, worst %.3g of tolerance)\n", name, nnum, atol, rtol, worst
  else
    printf "FAIL: %s (%d differences)\n", name, nbad
}
