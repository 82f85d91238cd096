# Makefile for sphstab: plain make, no configure step.  `make help` lists the
# targets.  The first make runs the dependency step mk/deps.sh (apt-get as
# root when GSL, LAPACKE or what make test needs is missing) and keeps its
# answer in build/config.mk; `make distclean` forgets it.

PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
DATADIR ?= $(PREFIX)/share
MANDIR ?= $(DATADIR)/man
CC ?= cc
CXX ?= c++
CFLAGS ?= -O2 -g
CXXFLAGS ?= -O2 -g
AR ?= ar
LDCONFIG ?= ldconfig

# The version has one source, the header; the soname's number changes only
# when the ABI does (1: sphstab_params grew the lattice field in 0.2.0; 2: it gained
# its size member in 0.3.0, after which fields are appended without a new soname).
VERSION := $(shell sed -n 's/^\#define SPHSTAB_VERSION "\(.*\)"/\1/p' include/sphstab/status.h)
SOVERSION := 2
B := build

# The first rule is the default goal: plain `make` builds the libraries,
# every example and the program sphstab-map (mk/map.mk).
all: lib examples

WARN := -std=c99 -pedantic -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes \
        -Wmissing-prototypes -Wdouble-promotion -Wformat=2 -Wundef
ifeq ($(SANITIZE),1)
  B := build/sanitize
  SAN_FLAGS := -fsanitize=address,undefined
  CFLAGS += -O1 -g $(SAN_FLAGS) -fno-omit-frame-pointer -fno-sanitize-recover=all
  LDFLAGS += $(SAN_FLAGS)
endif

# The dependency step runs for every goal except these (and their mixes).
NODEPS := clean distclean uninstall help bindings
ifneq ($(if $(MAKECMDGOALS),$(filter-out $(NODEPS),$(MAKECMDGOALS)),all),)
-include build/config.mk
build/config.mk: mk/deps.sh
	@mkdir -p build
	@CC='$(CC)' CXX='$(CXX)' sh mk/deps.sh > $@.tmp && mv $@.tmp $@ || { rm -f $@.tmp; exit 1; }
endif

# What make test needs beyond the build (a C++ compiler for the header test,
# the static Fortran runtime of LAPACK for the static link test): mk/deps.sh
# installs it as root and otherwise names it in TEST_NEEDS; make test then
# stops before building anything.
ifneq ($(filter test check,$(MAKECMDGOALS)),)
ifneq ($(strip $(TEST_NEEDS)),)
$(error make test needs the Debian packages $(strip $(TEST_NEEDS)): run as root apt-get install $(strip $(TEST_NEEDS)), then rm build/config.mk so that the dependency step runs again)
endif
endif

ALL_CFLAGS := $(WARN) -Iinclude -Ilib $(PKG_CFLAGS) $(CFLAGS) -MMD -MP
# The library never reads errno or the floating-point exception flags: a
# sqrt that may set errno can neither be inlined as one instruction nor
# vectorised, and an operation that may trap cannot be computed before the
# select that keeps it (the batch loop's lanes, lib/analysis/shells_batch.c).
# Neither flag changes a value (no reassociation, no contraction); gcc and
# clang both take them.  -ffp-contract=off keeps a * b + c two roundings
# on every path: clang contracts it into one fused multiply-add by default
# where the target has FMA (the AVX2 and AVX-512 paths), so that those
# paths' bits would differ from the portable path's and the per-mode
# calls' (gcc in ISO C mode, -std=c99, does not contract).
LIB_CFLAGS := -fno-math-errno -fno-trapping-math -ffp-contract=off
LIBS := $(PKG_LIBS) -lm

# lib/ is built in floors, lowest first (README.md, "Layout"): a floor uses
# only the floors below it, and the folders of one floor (joined by commas)
# stand beside each other.  Each object is named folder__file.o, so that
# mk/layers.sh can tell the floors apart in the archive; the archive is not
# kept when the check fails.
LAYERS := core kernel scheme plan analysis,sim bridge map
LIB_SRC := $(wildcard lib/*/*.c)
lib_obj = $(B)/lib/$(subst /,__,$(patsubst lib/%.c,%,$(1))).o
LIB_OBJ := $(foreach s,$(LIB_SRC),$(call lib_obj,$(s)))
STATIC := $(B)/libsphstab.a
SHARED := $(B)/libsphstab.so.$(VERSION)

TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(B)/tests/%)
EXAMPLE_SRC := $(wildcard examples/*.c)
EXAMPLE_BIN := $(EXAMPLE_SRC:examples/%.c=$(B)/examples/%)

.PHONY: all lib examples test check map install uninstall clean distclean help
lib: $(STATIC) $(SHARED)
examples: $(EXAMPLE_BIN)

define lib_rule
$(call lib_obj,$(1)): $(1)
	@mkdir -p $$(@D)
	$$(CC) $$(ALL_CFLAGS) $$(LIB_CFLAGS) -fPIC -c $$< -o $$@
endef
$(foreach s,$(LIB_SRC),$(eval $(call lib_rule,$(s))))

$(STATIC): $(LIB_OBJ) mk/layers.sh
	@rm -f $@
	$(AR) rcs $@ $(LIB_OBJ)
	@sh mk/layers.sh $@ $(LAYERS) || { rm -f $@; exit 1; }

$(SHARED): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,libsphstab.so.$(SOVERSION) $(LDFLAGS) -o $@ $^ $(LIBS)
	ln -sf libsphstab.so.$(VERSION) $(B)/libsphstab.so.$(SOVERSION)
	ln -sf libsphstab.so.$(SOVERSION) $(B)/libsphstab.so

$(B)/tests/%: tests/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS) -lpthread

$(B)/examples/%: examples/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

# Allocation-failure injection: the library's malloc and calloc are wrapped.
$(B)/tests/test_nomem: tests/test_nomem.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc $(STATIC) $(LIBS)

# The public header must compile as C++.
$(B)/tests/cxx_header: tests/cxx_header.cc include/sphstab.h $(wildcard include/sphstab/*.h) $(STATIC)
	@mkdir -p $(@D)
	$(CXX) -std=c++11 -Wall -Wextra -pedantic -Iinclude $(CXXFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

TEST_PROGS := $(TEST_BIN) $(B)/tests/cxx_header
TEST_SCRIPTS := $(wildcard tests/test_*.sh)

test: $(TEST_PROGS) $(EXAMPLE_BIN) $(B)/sphstab-map
	@B=$(B) SPHSTAB_TEST_QUICK=$(if $(filter 1,$(SANITIZE)),1,0) sh tests/run.sh $(TEST_PROGS) $(TEST_SCRIPTS)
check: test

map: $(B)/sphstab-map
	@$(B)/sphstab-map

# The .pc is written for the variables of the install that installs it
# (PREFIX, LIBDIR, INCLUDEDIR; the last two relative to ${prefix} when under
# it), every time, under the build directory; its Libs.private is the static
# link line mk/deps.sh found to work.  mk/install.sh does the rest.
PC_REL = $(patsubst $(PREFIX)/%,$${prefix}/%,$(1))
install: lib $(B)/sphstab-map
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(call PC_REL,$(LIBDIR))|' \
	    -e 's|@INCLUDEDIR@|$(call PC_REL,$(INCLUDEDIR))|' -e 's|@VERSION@|$(VERSION)|' \
	    -e 's|@LIBS_PRIVATE@|$(PKG_LIBS_STATIC)|' mk/sphstab.pc.in > $(B)/sphstab.pc
	@$(INSTALL_ENV) sh mk/install.sh install
	@$(BINDINGS_INSTALL) install

uninstall:
	@$(BINDINGS_INSTALL) uninstall
	@$(INSTALL_ENV) sh mk/install.sh uninstall

INSTALL_ENV = DESTDIR='$(DESTDIR)' PREFIX='$(PREFIX)' BINDIR='$(BINDIR)' LIBDIR='$(LIBDIR)' \
              INCLUDEDIR='$(INCLUDEDIR)' PKGCONFIGDIR='$(PKGCONFIGDIR)' DATADIR='$(DATADIR)' \
              MANDIR='$(MANDIR)' VERSION='$(VERSION)' SOVERSION='$(SOVERSION)' B='$(B)' \
              LDCONFIG='$(LDCONFIG)'

# clean keeps the dependency step's answer (build/config.mk); distclean
# removes everything the build wrote, including a sphstab.pc that versions
# before 0.2.0 wrote into the source tree.
clean:
	@if [ -d build ]; then find build -mindepth 1 -maxdepth 1 ! -name config.mk -exec rm -rf {} +; fi
distclean:
	rm -rf build sphstab.pc

# One line per target; tests/test_help.sh checks that every phony target of
# the Makefile and mk/*.mk is here, once.
help:
	@echo 'make all             the static and shared libraries, every example and sphstab-map (the default: plain make)'
	@echo 'make lib             libsphstab.a and libsphstab.so only'
	@echo 'make examples        the example programs, in build/examples/'
	@echo 'make map             the default stability map (builds what it needs first)'
	@echo 'make test            the test suite, ending with "N passed, N failed"; SANITIZE=1: under ASan and UBSan'
	@echo 'make test-python-asan  the Python tests and the randomised driver python/tests/fuzz_api.py under ASan and UBSan (mk/pyasan.mk)'
	@echo 'make check           the same as make test'
	@echo 'make check-deep      the tests'"'"' deep tier (mk/check.mk) but the two whole Jacobian products; .ci/run runs it after make test'
	@echo 'make check-full      make check-deep and the whole Jacobian products of test_nd_jacobian and test_scheme_jacobian (hours)'
	@echo 'make check-against-020  the reliability tests of the edges built against release 0.2.0 and run there, each to fail (a demonstration, not in make test or CI; tests/against020.sh)'
	@echo 'make bindings        regenerates the bindings'"'"' mirror of the headers (python/sphstab/_api.json, fortran/sphstab_api.inc) with tools/bindgen.py, to commit; make test fails until they are current'
	@echo 'make install         headers, libraries, sphstab.pc, sphstab-map and its man page, the Python package sphstab, the Fortran module sphstab.f90; PREFIX=/usr/local, DESTDIR='
	@echo 'make uninstall       removes what make install installed and the directories it created (same variables)'
	@echo 'make clean           removes the build products under build/ (keeps the dependency step'"'"'s build/config.mk)'
	@echo 'make distclean       removes build/ entirely, build/config.mk included'
	@echo 'make figures         renders the documentation'"'"'s figures into build/figures/png/ (gnuplot)'
	@echo 'make update-figures  make figures, then copies the PNGs over docs/figures/ (to commit)'
	@echo 'make figure-clump2d  only the 2D clumping figures of examples/clump2d (particles, growth), into build/figures/png/'
	@echo 'make figure-seed2d   only the seed paper'"'"'s Figs. 1.1-1.2 of examples/seed2d (bodies, kicked particle), into build/figures/png/'
	@echo 'make bench           runs the benchmarks into build/bench/report/ (minutes; never part of make test)'
	@echo 'make update-bench    make bench, then copies the report over docs/benchmarks.md and its figure'
	@echo 'make valgrind        the test programs under valgrind memcheck (several minutes)'
	@echo 'make cppcheck        cppcheck on lib/, tests/, examples/ and bench/'
	@echo 'make tidy            clang-tidy on the same files'
	@echo 'make tsan            the thread test under ThreadSanitizer (build/tsan)'
	@echo 'make fuzz            libFuzzer on scene planning, the map'"'"'s options and the integrator with the fits, FUZZ_SECONDS=60 each (clang)'
	@echo 'make fuzz-scene      libFuzzer on scene planning and the analysis of every dimension alone, FUZZ_SECONDS (tests/fuzz_scene.c)'
	@echo 'make fuzz-map        libFuzzer on the map'"'"'s options alone, FUZZ_SECONDS (tests/fuzz_map_options.c)'
	@echo 'make fuzz-sim        libFuzzer on the integrator of every dimension and the fits alone, FUZZ_SECONDS (tests/fuzz_sim.c)'
	@echo 'make quality         cppcheck, tidy, tsan, fuzz and valgrind'
	@echo 'make test-nd         the 2D/3D analysis against the long-double oracle, and Dehnen & Aly (2012)'
	@echo 'make nd-reference    prints the oracle'"'"'s S, R and criterion of a reference scene on every lattice'
	@echo 'make dehnen-aly      the data of the FCC pairing figure (omega^2 / c^2 k^2 against |k| d_nn and h)'
	@echo 'make test-nd-sim     the 2D/3D integrator against the analysis: the stratified Jacobian set and the growth test'
	@echo 'make test-nd-sim-full  the full 2D/3D Jacobian matrix (every lattice, kernel, form, density, h/dx, strain, viscosity, k)'
	@echo 'make test-nd-sim-1d  the same harness on the 1D chain'
	@echo 'make test-simschemes  the schemes (remedies, EOS, integrators) beyond make test: the stratified Jacobian subset, the growth test of every class (test_scheme_*)'
	@echo 'make test-simschemes-full  the whole 1D Jacobian product of those schemes, and every lattice x form x density x scheme'
	@echo 'make test-simschemes-defaults  the same harnesses on the defaults only (leapfrog, no remedy, linear EOS)'
	@echo 'make help            this list'

# Further targets (figures, bench, valgrind, fuzz, ...) live in mk/*.mk.
-include $(wildcard mk/*.mk)
-include $(wildcard $(B)/lib/*.d $(B)/tests/*.d $(B)/examples/*.d)
