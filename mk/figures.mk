# figures.mk: `make figures` renders the documentation's PNGs into
# $(B)/figures/png/ (mk/figures.sh, gnuplot; the data next to them in
# $(B)/figures/), so that it leaves the source tree as it was;
# `make update-figures` then copies them over the committed docs/figures/.
# The PNGs are byte-reproducible (gnuplot 5.4.4, pngcairo: two runs gave
# identical files for all of them), so after update-figures git shows only
# the figures whose data or script changed.  The 2D/3D maps (the atlas above
# all) make it take a few minutes: docs/guide.md's "Figures" has the time.
.PHONY: figures update-figures figure-clump2d figure-seed2d
FIG_OUT := $(B)/figures/png

$(B)/tools/%: tools/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

# Every example is built first, so that examples/fig13 (the integrator's
# kicked-particle run) is used as soon as its source exists.  The old PNGs
# are removed first, so that the copy of update-figures never takes a stale
# one.
figures: $(B)/tools/figdata $(B)/tools/kick $(B)/tools/dehnen_aly $(EXAMPLE_BIN)
	@rm -rf $(FIG_OUT)
	@sh mk/figures.sh $(B) $(FIG_OUT)

update-figures: figures
	cp $(FIG_OUT)/*.png docs/figures/

# One figure's pair without the other 24: examples/clump2d's particles and
# growth (seconds; make figures takes minutes).
figure-clump2d: $(B)/examples/clump2d
	@sh mk/figures_sim.sh $(B) $(FIG_OUT) clump2d

# The seed paper's Figs. 1.1-1.2 (examples/seed2d's bodies and kicked
# particle; about a second).
figure-seed2d: $(B)/examples/seed2d
	@sh mk/figures_sim.sh $(B) $(FIG_OUT) seed2d

# tests/test_docs.sh runs the tools behind the documentation's statements;
# tests/test_write_errors.sh runs every tool (dehnen_aly's rule is in
# mk/ndtest.mk).
test: $(B)/tools/figdata $(B)/tools/kick $(B)/tools/dehnen_aly

-include $(wildcard $(B)/tools/*.d)
