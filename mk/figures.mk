# figures.mk: `make figures` renders the documentation's PNGs into docs/figures/ (mk/figures.sh, gnuplot).
.PHONY: figures

$(B)/tools/%: tools/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

# Every example is built first, so that examples/fig13 (the integrator's
# kicked-particle run) is used as soon as its source exists.
figures: $(B)/tools/figdata $(B)/tools/kick $(EXAMPLE_BIN)
	@sh mk/figures.sh $(B) docs/figures

# tests/test_docs.sh runs the tools behind the documentation's statements.
test: $(B)/tools/figdata $(B)/tools/kick

-include $(wildcard $(B)/tools/*.d)
