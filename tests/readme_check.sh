#!/bin/sh
# readme_check.sh: a README program (Python or Fortran) printed exactly what the README's C program prints.
# Usage: sh tests/readme_check.sh OUTPUT C_PROGRAM   (exit 0 when they agree; else the difference)
# The three programs ask the library the same 2D question with the same
# doubles and print each number in one format (C "% .6E", Python
# f"{x: .6E}", Fortran es13.6: a sign or a space, seven digits, E and a
# two-digit exponent; each correctly rounded), so the outputs are equal
# byte for byte: no tolerance is needed, and none is allowed.  The C
# output must be the five lines of the README (criterion, verdict,
# dt_max, fastest mode with two components, growth rate), so that two
# empty outputs do not agree.
f=$1
c=$("$2") || exit 1
printf '%s\n' "$c" | awk 'NR == 1 && /^criterion: / { n++ } NR == 2 && /^verdict: [a-z]+$/ { n++ }
  NR == 3 && /^dt_max: / { n++ } NR == 4 && NF == 4 && /^fastest mode: / { n++ } NR == 5 && /^growth rate: / { n++ }
  END { exit !(n == 5 && NR == 5) }' || { echo "the C program's output is not the README's five lines: $c"; exit 1; }
if printf '%s\n' "$c" | cmp -s - "$f"; then
  exit 0
fi
echo "it printed:"
cat "$f"
echo "the C program printed:"
printf '%s\n' "$c"
exit 1
