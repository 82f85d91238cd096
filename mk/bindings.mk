# bindings.mk: the Python and Fortran bindings (python/sphstab, fortran/sphstab.f90): what make
# test and make install need of them.
#   make test       runs tests/test_python*.sh and tests/test_fortran*.sh with the others; they
#                   need the shared library (the Python package loads it, the Fortran programs
#                   link it), PYTHON and FC
#   make install    after mk/install.sh, mk/bindings_install.sh installs the package into
#                   PYTHONDIR/sphstab and sphstab.f90 with sphstab_api.inc (and sphstab.mod,
#                   built by FC) into INCLUDEDIR; make uninstall removes them first
# PYTHON: Debian's python3 (the first python3 on PATH may be another build, without numpy).
# PYTHONDIR: where PYTHON looks for packages under PREFIX/lib (Debian's python3 searches
# /usr/lib/python3/dist-packages for PREFIX=/usr and /usr/local/lib/python3.X/dist-packages for
# PREFIX=/usr/local), else PREFIX/lib/python3/dist-packages (then set PYTHONPATH to it).
PYTHON ?= /usr/bin/python3
ifeq ($(origin FC),default)
  FC := gfortran
endif
PYTHONDIR ?= $(shell $(PYTHON) -c 'import site, sys; p = sys.argv[1].rstrip("/") + "/lib/"; \
  d = sorted((s for s in site.getsitepackages() if s.startswith(p)), key=lambda s: "/python3/" not in s); \
  print(d[0] if d else p + "python3/dist-packages")' '$(PREFIX)' 2>/dev/null || echo '$(PREFIX)/lib/python3/dist-packages')
export PYTHON FC

test: $(SHARED)

# The .mod of the module, for make install (compiler-specific: gfortran's own format).
$(B)/fortran/sphstab.mod: fortran/sphstab.f90 fortran/sphstab_api.inc
	@mkdir -p $(@D)
	$(FC) -std=f2003 -J$(@D) -c $< -o $(@D)/sphstab.o

FMOD = $(if $(shell command -v $(FC) 2>/dev/null),$(B)/fortran/sphstab.mod)
install: $(FMOD)
BINDINGS_INSTALL = DESTDIR='$(DESTDIR)' LIBDIR='$(LIBDIR)' INCLUDEDIR='$(INCLUDEDIR)' DATADIR='$(DATADIR)' \
                   PYTHONDIR='$(PYTHONDIR)' SOVERSION='$(SOVERSION)' FMOD='$(FMOD)' sh mk/bindings_install.sh

# make bench: the Python binding's map against the same map from C (bench/bench_pymap.c and
# bench/bench_pymap.py, a section of bench/report.sh); make test runs bench_pymap's argument checks.
bench: $(B)/bench/bench_pymap $(SHARED)
test: $(B)/bench/bench_pymap

# make bindings: what the bindings mirror of the headers, written by tools/bindgen.py from
# include/sphstab.h and the headers it includes: python/sphstab/_api.json (the structs,
# constants, enums and prototypes python/sphstab/_lib.py makes into ctypes) and
# fortran/sphstab_api.inc (the types, enumerators, parameters and interfaces that
# fortran/sphstab.f90 includes).  Committed, so that neither make install nor a user runs the
# generator; make test fails while they are not what it makes of the headers
# (tests/test_python.sh, tests/test_fortran.sh).
.PHONY: bindings
bindings:
	$(PYTHON) tools/bindgen.py include/sphstab.h
