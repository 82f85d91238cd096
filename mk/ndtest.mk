# ndtest.mk: the 2D/3D analysis against the long-double ND oracle (issue 10), and the Dehnen & Aly data tool.
#   make test-nd     tests/nd_analysis.c and tests/nd_dehnen_aly.c (not in `make test` until the
#                    2D/3D analysis lands; then rename them test_nd_*.c or add them to TEST_PROGS)
#   make dehnen-aly  build/tools/dehnen_aly, the data of the FCC omega^2/(c^2 k^2) figure
ND_TEST_BIN := $(B)/tests/nd_analysis $(B)/tests/nd_dehnen_aly

.PHONY: test-nd dehnen-aly

$(B)/tests/nd_%: tests/nd_%.c tests/oracle_nd.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

test-nd: $(ND_TEST_BIN)
	@sh tests/run.sh $(ND_TEST_BIN)

$(B)/tools/dehnen_aly: tools/dehnen_aly.c tests/oracle_nd.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

dehnen-aly: $(B)/tools/dehnen_aly

# The oracle's reference numbers (S, R, criterion) for a cubic h/dx 1.3 scene on every lattice.
.PHONY: nd-reference
nd-reference: $(B)/tests/nd_reference
	@$(B)/tests/nd_reference
