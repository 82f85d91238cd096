#!/bin/sh
# deps.sh: the build's dependency step.  The build needs pkg-config, GSL and
# LAPACKE; make test needs, besides, a C++ compiler (the public header is
# compiled as C++), whatever a fully static link of GSL and LAPACKE needs
# (the README's static link command is compiled and run), and for the
# bindings' tests Debian's python3 with python3-numpy and python3-matplotlib
# (PYTHON, /usr/bin/python3 by default) and gfortran (FC, gfortran by
# default).  Run as root with
# apt-get, it installs the missing Debian packages.  Otherwise it names them:
# a missing build package fails, a missing test package is printed and left
# in TEST_NEEDS, where make test stops with the apt-get command.
# On success it prints the make variables (the Makefile keeps them in
# build/config.mk):
#   PKG_CFLAGS, PKG_LIBS  compile and link flags of GSL and LAPACKE
#   PKG_LIBS_STATIC       the link line with which a -static program links
#                         GSL and LAPACKE here (the .pc's Libs.private)
#   TEST_NEEDS            the packages make test still needs (empty: none)
# Environment: CC and CXX, as the Makefile's; PYTHON and FC, as mk/bindings.mk's.
set -u
CC=${CC:-cc}
CXX=${CXX:-c++}
PYTHON=${PYTHON:-/usr/bin/python3}
FC=${FC:-gfortran}

root=no
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then root=yes; fi

# install_pkgs PACKAGE...: apt-get install (updating the lists if a first
# attempt fails); apt-get's output goes to stderr.
install_pkgs() {
  echo "deps: installing $*" >&2
  DEBIAN_FRONTEND=noninteractive
  export DEBIAN_FRONTEND
  apt-get install -y --no-install-recommends "$@" >&2 ||
    { apt-get update >&2 && apt-get install -y --no-install-recommends "$@" >&2; }
}

# The build: pkg-config, GSL, LAPACKE.
need=""
if command -v pkg-config >/dev/null 2>&1; then
  pkg-config --exists gsl || need="$need libgsl-dev"
  pkg-config --exists lapacke || need="$need liblapacke-dev"
else
  need="pkg-config libgsl-dev liblapacke-dev"
fi
need=$(echo $need)
if [ -n "$need" ]; then
  if [ $root = yes ]; then
    # shellcheck disable=SC2086 # one word per package
    install_pkgs $need || {
      echo "deps: apt-get failed; install by hand: apt-get install $need" >&2
      exit 1
    }
  else
    echo "deps: missing Debian packages; run as root: apt-get install $need" >&2
    exit 1
  fi
fi
for m in gsl lapacke; do
  pkg-config --exists $m || { echo "deps: pkg-config cannot find $m" >&2; exit 1; }
done
cflags=$(pkg-config --cflags gsl lapacke)
libs=$(pkg-config --libs gsl lapacke)
static=$(pkg-config --static --libs gsl lapacke)

# make test: a fully static link.  Debian's lapack.pc (reference LAPACK,
# written in Fortran) does not declare LAPACK's own dependencies, so
# `pkg-config --static --libs lapacke` lacks the Fortran runtime, which must
# follow -llapack: libgfortran, which needs libquadmath and libm (OpenBLAS
# needs -lpthread too).  The first line that links a probe calling both
# libraries is kept.  Without gcc's static libgfortran (the package
# libgfortran-N-dev, N gcc's version) none links; the Fortran line is kept
# then, and the package is what make test still needs.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/probe.c" <<'EOF'
#include <gsl/gsl_blas.h>
#include <lapacke.h>
int main(void)
{
  double a[4] = {2, 1, 1, 3}, wr[2], wi[2], x[2] = {1, 2};
  gsl_vector_view v = gsl_vector_view_array(x, 2);
  double d;
  gsl_blas_ddot(&v.vector, &v.vector, &d);
  return (int)LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', 2, a, 2, wr, wi, 0, 1, 0, 1) + (d != 5);
}
EOF
fortran="-lgfortran -lquadmath -lm"
static_link() { # extra flags
  # shellcheck disable=SC2086 # flags are words
  $CC -static $cflags "$tmp/probe.c" -o "$tmp/probe" $static $1 > "$tmp/log" 2>&1
}
probe() { # sets static_ok and static_libs
  static_ok=no
  for extra in "" "$fortran" "-lgfortran -lquadmath -lpthread -lm"; do
    if static_link "$extra"; then
      static_ok=yes
      static_libs=$(echo $static $extra)
      return
    fi
  done
  static_libs=$(echo $static $fortran)
}
gfortran_pkg() { # the package of gcc's static libgfortran, when it is missing
  case $($CC -print-file-name=libgfortran.a) in
  /*) ;;
  *) echo "libgfortran-$(basename "$(dirname "$($CC -print-libgcc-file-name)")")-dev" ;;
  esac
}
cxx_pkg() { # the package that provides CXX's first word, when it is missing
  set -- $CXX
  if ! command -v "$1" >/dev/null 2>&1; then
    case ${1##*/} in
    c++ | g++) echo g++ ;;
    clang++) echo clang ;;
    *) echo "deps: the C++ compiler CXX=$CXX is not found; make test's header test will fail" >&2 ;;
    esac
  fi
}
bind_pkgs() { # the bindings' test packages that are missing (mk/bindings.mk)
  if [ -x "$PYTHON" ]; then
    "$PYTHON" -c 'import numpy' >/dev/null 2>&1 || echo python3-numpy
    "$PYTHON" -c 'import matplotlib' >/dev/null 2>&1 || echo python3-matplotlib
  else
    echo python3 python3-numpy python3-matplotlib
  fi
  set -- $FC
  command -v "$1" >/dev/null 2>&1 || echo gfortran
}
test_needs() { # sets tneed from CXX, the static probe and the bindings
  probe
  tneed="$(cxx_pkg) $(bind_pkgs)"
  if [ $static_ok = no ]; then
    case $(cat "$tmp/log") in
    *gfortran*) tneed="$tneed $(gfortran_pkg)" ;;
    esac
  fi
  tneed=$(echo $tneed)
}
test_needs
if [ -n "$tneed" ] && [ $root = yes ]; then
  # shellcheck disable=SC2086 # one word per package
  install_pkgs $tneed || { echo "deps: apt-get failed; install by hand: apt-get install $tneed" >&2; exit 1; }
  test_needs
fi
if [ -n "$tneed" ]; then
  echo "deps: make test will also need the Debian packages $tneed (as root: apt-get install $tneed)" >&2
elif [ $static_ok = no ]; then
  echo "deps: a static link of GSL and LAPACKE fails here, so make test's static link will fail:" >&2
  tail -5 "$tmp/log" >&2
fi

echo "# generated by mk/deps.sh; delete to re-run the dependency step"
echo "PKG_CFLAGS := $cflags"
echo "PKG_LIBS := $libs"
echo "PKG_LIBS_STATIC := $static_libs"
echo "TEST_NEEDS := $tneed"
