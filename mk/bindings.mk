# bindings.mk: the Python and Fortran bindings (python/sphstab, fortran/sphstab.f90): what make
# test needs of them.
#   make test       runs tests/test_python*.sh and tests/test_fortran*.sh with the others; they
#                   need the shared library (the Python package loads it, the Fortran programs
#                   link it), PYTHON and FC
# PYTHON: Debian's python3 (the first python3 on PATH may be another build, without numpy).
PYTHON ?= /usr/bin/python3
ifeq ($(origin FC),default)
  FC := gfortran
endif
export PYTHON FC

test: $(SHARED)

# make bench: the Python binding's map against the same map from C (bench/bench_pymap.c and
# bench/bench_pymap.py, a section of bench/report.sh); make test runs bench_pymap's argument checks.
bench: $(B)/bench/bench_pymap $(SHARED)
test: $(B)/bench/bench_pymap
