# bench.mk: make bench: the benchmarks of docs/benchmarks.md (bench/).  Not
# part of make test: timings never are.  Takes about two minutes of CPU (most
# of it the simulated rows of bench_error_time; longer on a loaded machine);
# rewrites docs/benchmarks.md and docs/figures/bench_error_time.png.
GNUPLOT ?= gnuplot
BENCH_BIN := $(B)/bench/bench_map $(B)/bench/bench_error_time $(B)/bench/bench_sim

.PHONY: bench

$(B)/bench/%: bench/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

bench: $(BENCH_BIN)
	@if [ "$(SANITIZE)" = 1 ]; then echo "make bench: not with SANITIZE=1 (sanitized timings)"; exit 1; fi
	@B=$(B) BENCH_CC='$(CC)' BENCH_CFLAGS='$(CFLAGS)' GNUPLOT='$(GNUPLOT)' sh bench/report.sh

-include $(wildcard $(B)/bench/*.d)
