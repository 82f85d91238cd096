# bindings.mk: the Python and Fortran bindings (python/sphstab, fortran/sphstab.f90): what make
# test needs of them.  The tests are tests/test_python*.sh and tests/test_fortran*.sh, which
# make test runs with the others.
PYTHON ?= /usr/bin/python3

# The Python tests load the shared library (make test builds only the static one otherwise).
test: $(SHARED)
