# simnd.mk: the 2D/3D integrator tests that need the 2D/3D analysis (issue 10), outside make test until it lands:
#   make test-nd-sim        tests/nd_jacobian.c (stratified subset, 320 cases) and tests/nd_growth.c
#   make test-nd-sim-full   the whole Jacobian matrix (11520 cases; long: see docs/api.md)
#   make test-nd-sim-1d     nd_growth --1d: the growth harness on the chain (runs today)
# After the analysis is merged, rename tests/nd_*.c to tests/test_nd_*.c so
# that make test runs them (the full matrix stays here).

ND_SIM_PROGS := $(B)/tests/nd_jacobian $(B)/tests/nd_growth

.PHONY: test-nd-sim test-nd-sim-full test-nd-sim-1d
$(B)/tests/nd_%: tests/nd_%.c tests/nd_harness.h tests/nd_cases.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

test-nd-sim: $(ND_SIM_PROGS)
	@B=$(B) sh tests/run.sh $(ND_SIM_PROGS)

test-nd-sim-full: $(B)/tests/nd_jacobian
	@$(B)/tests/nd_jacobian --full

test-nd-sim-1d: $(B)/tests/nd_growth
	@$(B)/tests/nd_growth --1d
