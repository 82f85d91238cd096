# simschemes.mk: the integrator against the analysis for the schemes (artificial stress,
# XSPH, equations of state, KDK and PEC) beyond what make test runs.  make test runs
# tests/test_scheme_jacobian.c, test_scheme_growth.c and test_scheme_rings.c in their make test
# tier (the Makefile picks up tests/test_*.c; SPHSTAB_TEST_QUICK=1, the SANITIZE=1 run, makes the
# first one smaller still); the comments of the programs say what each tier runs.
#   make test-simschemes            test_scheme_jacobian --stratified (1D: every (kernel, form,
#                                   density) cell with each of the 90 scheme settings; 2D/3D: each
#                                   scheme setting once), test_scheme_growth --full (every scheme
#                                   class on FCC) and test_scheme_rings
#   make test-simschemes-full       test_scheme_jacobian --full (1D: the whole product; 2D/3D:
#                                   lattice x form x density x scheme; long, see NEWS.md)
#   make test-simschemes-defaults   test-simschemes on the defaults only (leapfrog, no remedy,
#                                   linear EOS; SCH_DEFAULTS=1 in the environment, or --defaults)
# tests/test_sim_schemes.c (the integrator against a brute-force oracle of the definitions) is part
# of make test too.

SCH_PROGS := $(B)/tests/test_scheme_jacobian $(B)/tests/test_scheme_growth $(B)/tests/test_scheme_rings

.PHONY: test-simschemes test-simschemes-full test-simschemes-defaults

# The generic rule of tests/% builds them; the harness headers are prerequisites here so that a
# first build (before the compiler's .d files exist) sees them too.
$(SCH_PROGS): tests/jacobian.h tests/cases.h

test-simschemes: $(SCH_PROGS)
	@$(B)/tests/test_scheme_jacobian --stratified && $(B)/tests/test_scheme_growth --full && \
	  $(B)/tests/test_scheme_rings

test-simschemes-full: $(B)/tests/test_scheme_jacobian
	@$(B)/tests/test_scheme_jacobian --full

test-simschemes-defaults: $(SCH_PROGS)
	@SCH_DEFAULTS=1 $(MAKE) --no-print-directory test-simschemes
