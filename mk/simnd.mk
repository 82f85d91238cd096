# simnd.mk: the 2D/3D integrator against the analysis, beyond what make test runs:
#   make test-nd-sim        tests/test_nd_jacobian.c (every pair of values of its factors, 40
#                           cases) and tests/test_nd_growth.c alone, as make test runs them
#                           (make check-deep runs test_nd_jacobian --stratified, 320 cases)
#   make test-nd-sim-full   the whole Jacobian matrix (11520 cases; long: see NEWS.md; also
#                           part of make check-full)
#   make test-nd-sim-1d     test_nd_growth --1d: the growth harness on the chain

ND_SIM_PROGS := $(B)/tests/test_nd_jacobian $(B)/tests/test_nd_growth

.PHONY: test-nd-sim test-nd-sim-full test-nd-sim-1d

test-nd-sim: $(ND_SIM_PROGS)
	@B=$(B) sh tests/run.sh $(ND_SIM_PROGS)

test-nd-sim-full: $(B)/tests/test_nd_jacobian
	@$(B)/tests/test_nd_jacobian --full

test-nd-sim-1d: $(B)/tests/test_nd_growth
	@$(B)/tests/test_nd_growth --1d
