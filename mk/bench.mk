# bench.mk: make bench: the benchmarks of docs/benchmarks.md (bench/).  Not
# part of make test: timings never are.  Takes about two minutes of CPU (most
# of it the simulated rows of bench_error_time, plus the callgrind counts of
# bench_speed and of bench_sim --only, about a minute, when valgrind is
# installed; then bench/against020.sh builds release 0.2.0 from the clone's
# history and measures the 2D/3D figures against it, about a minute more;
# longer on a loaded machine).
# make bench writes the report under $(B)/bench/report/ (benchmarks.md and
# figures/bench_error_time.png), since its timings change on every run;
# make update-bench copies them over the committed docs/.
GNUPLOT ?= gnuplot
BENCH_BIN := $(B)/bench/bench_map $(B)/bench/bench_error_time $(B)/bench/bench_sim $(B)/bench/bench_speed
BENCH_BIN += $(B)/bench/bench_nd $(B)/bench/bench_mapcost
BENCH_OUT := $(B)/bench/report

.PHONY: bench update-bench

$(B)/bench/%: bench/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

bench: $(BENCH_BIN) $(B)/sphstab-map
	@if [ "$(SANITIZE)" = 1 ]; then echo "make bench: not with SANITIZE=1 (sanitized timings)"; exit 1; fi
	@B=$(B) BENCH_OUT=$(BENCH_OUT) BENCH_CC='$(CC)' BENCH_CFLAGS='$(CFLAGS)' BENCH_LIBS='$(LIBS)' GNUPLOT='$(GNUPLOT)' \
	    sh bench/report.sh

update-bench: bench
	cp $(BENCH_OUT)/benchmarks.md docs/benchmarks.md
	cp $(BENCH_OUT)/figures/bench_error_time.png docs/figures/bench_error_time.png

# tests/test_bench_args.sh runs the programs (their command-line checks only).
test: $(BENCH_BIN)

-include $(wildcard $(B)/bench/*.d)
