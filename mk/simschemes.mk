# simschemes.mk: the integrator against the analysis for the schemes of issue 13 (artificial stress,
# XSPH, equations of state, KDK and PEC), beyond what make test runs:
#   make test-simschemes            tests/sch_jacobian.c (stratified subset), sch_growth.c and
#                                   sch_rings.c: they need the analysis of those schemes
#   make test-simschemes-full       sch_jacobian --full (1D: the whole product; 2D/3D: lattice x
#                                   form x density x scheme; long, see docs/api.md)
#   make test-simschemes-defaults   the same programs on the defaults only (leapfrog, no remedy,
#                                   linear EOS; SCH_DEFAULTS=1 in the environment, or --defaults),
#                                   where the analysis exists on every branch
# tests/test_sim_schemes.c (the integrator against a brute-force oracle of the definitions) is part
# of make test.

SCH_PROGS := $(B)/tests/sch_jacobian $(B)/tests/sch_growth $(B)/tests/sch_rings

.PHONY: test-simschemes test-simschemes-full test-simschemes-defaults

$(B)/tests/sch_%: tests/sch_%.c tests/sch_harness.h tests/nd_harness.h tests/nd_cases.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

test-simschemes: $(SCH_PROGS)
	@B=$(B) sh tests/run.sh $(SCH_PROGS)

test-simschemes-full: $(B)/tests/sch_jacobian
	@$(B)/tests/sch_jacobian --full

test-simschemes-defaults: $(SCH_PROGS)
	@SCH_DEFAULTS=1 B=$(B) sh tests/run.sh $(SCH_PROGS)
