# ndtest.mk: the 2D/3D analysis against the long-double ND oracle, and the Dehnen & Aly data tool.
#   make test-nd       tests/test_nd_analysis.c and tests/test_nd_dehnen_aly.c alone (both are
#                      part of make test)
#   make dehnen-aly    build/tools/dehnen_aly, the data of the FCC omega^2/(c^2 k^2) figure
#   make nd-reference  the oracle's S, R and criterion of a reference scene on every lattice
ND_TEST_BIN := $(B)/tests/test_nd_analysis $(B)/tests/test_nd_dehnen_aly

.PHONY: test-nd dehnen-aly nd-reference

# The tests of the generic path include the oracle and the harnesses.
$(B)/tests/test_nd_%: tests/test_nd_%.c tests/oracle_nd.h tests/jacobian.h tests/cases.h tests/dehnen_aly.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

$(B)/tests/nd_%: tests/nd_%.c tests/oracle_nd.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

test-nd: $(ND_TEST_BIN)
	@sh tests/run.sh $(ND_TEST_BIN)

$(B)/tools/dehnen_aly: tools/dehnen_aly.c tests/oracle_nd.h tests/dehnen_aly.h $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

dehnen-aly: $(B)/tools/dehnen_aly

nd-reference: $(B)/tests/nd_reference
	@$(B)/tests/nd_reference
