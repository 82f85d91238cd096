# figures.mk: `make figures` renders the documentation's PNGs into docs/figures/ (mk/figures.sh, gnuplot).
.PHONY: figures

$(B)/tools/figdata: tools/figdata.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

# Every example is built first, so that examples/fig13 (the integrator's
# kicked-particle run) is used as soon as its source exists.
figures: $(B)/tools/figdata $(EXAMPLE_BIN)
	@sh mk/figures.sh $(B) docs/figures

-include $(wildcard $(B)/tools/*.d)
