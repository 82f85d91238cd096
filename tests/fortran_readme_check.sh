#!/bin/sh
# fortran_readme_check.sh: the README's Fortran program printed the numbers of the README's C program.
# Usage: sh tests/fortran_readme_check.sh FORTRAN_OUTPUT C_PROGRAM   (exit 0 when they agree)
# The C program (examples/readme_example) prints 6 significant digits (%.6g;
# theta %.6f), the Fortran one 7 (es13.6): each number must agree to 6e-6 of
# its size (half a unit of the sixth digit is up to 5e-6 of the number, the
# Fortran's seventh adds 5e-7), zero exactly; the Fortran's "unstable for
# every dt: T/F" must match the C's verdict line.
f=$1
c=$("$2") || exit 1
printf '%s\n' "$c" | awk -v fout="$f" '
  function num(s) { gsub(/,/, "", s); return s + 0 }
  function near(a, b) { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; return (b == 0) ? a == 0 : d <= 6e-6 * m }
  /^criterion/ { cc = num($NF) }
  /^verdict:/ { cu = ($0 ~ /unstable for every dt/) }
  /^dt_max/ { cd = num($3); ct = num($8); cr = num($12) }
  END {
    while ((getline line < fout) > 0) {
      n = split(line, w, " ")
      if (w[1] == "criterion") { fc = num(w[2]); fu = (w[n] == "T"); seen++ }
      if (w[1] == "dt_max") { fd = num(w[2]); ft = num(w[6]); fr = num(w[8]); seen++ }
    }
    ok = seen == 2 && near(fc, cc) && fu == cu && near(fd, cd) && near(ft, ct) && near(fr, cr)
    if (!ok) printf "fortran: criterion %s unstable %d dt_max %s theta %s rate %s; C: %s %d %s %s %s\n", fc, fu, fd, ft, fr, cc, cu, cd, ct, cr
    exit !ok
  }'
