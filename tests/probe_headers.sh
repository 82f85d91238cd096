# probe_headers.sh: sourced by tests/test_python.sh and tests/test_fortran.sh.
# probe_headers DIR: a copy of the public headers in DIR with a probe member
# that fits in the padding after as_frozen (no size or offset changes) and
# an extra parameter of sphstab_growth_rate, for the bindings' negative tests
# (a binding checked against them must report both); fail (the caller's)
# names an edit that did not apply.
probe_headers() {
  mkdir -p "$1/sphstab"
  cp include/sphstab.h "$1/"
  cp include/sphstab/*.h "$1/sphstab/"
  sed -i 's/^\(  int as_frozen;.*\)$/\1\n  int probe_member;/' "$1/sphstab/analysis.h"
  sed -i 's/^int sphstab_growth_rate(const sphstab_scene \*sc, double theta, double \*rate);$/int sphstab_growth_rate(const sphstab_scene *sc, double theta, double *rate, int probe);/' "$1/sphstab/analysis.h"
  grep -q probe_member "$1/sphstab/analysis.h" && grep -q 'int probe);' "$1/sphstab/analysis.h" ||
    fail "negative test: the probe edits of analysis.h did not apply"
}
