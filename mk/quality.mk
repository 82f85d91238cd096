# quality.mk: test programs with special link flags, and the quality targets:
#   make valgrind     memcheck on the test programs (about 5 minutes: test_analysis dominates)
#   make cppcheck     cppcheck on lib/, tests/, examples/, sphstab-map/, bench/ (suppressions: mk/cppcheck.supp)
#   make tidy         clang-tidy on the same files (.clang-tidy, tests/.clang-tidy)
#   make tsan         the thread tests under ThreadSanitizer (build/tsan)
#   make fuzz         libFuzzer on tests/fuzz_scene.c, tests/fuzz_map_options.c and
#                     tests/fuzz_sim.c, FUZZ_SECONDS each, one after the other (build/fuzz);
#                     make fuzz-scene, fuzz-map, fuzz-sim run one
#   make quality      all of them (valgrind last: the slowest)
# make test SANITIZE=1 (ASan + UBSan) lives in the main Makefile.

CLANG ?= clang
CLANG_TIDY ?= clang-tidy
CPPCHECK ?= cppcheck
VALGRIND ?= valgrind
FUZZ_SECONDS ?= 60

.PHONY: valgrind cppcheck tidy tsan fuzz quality

# Leak accounting: the library's malloc, calloc and free are wrapped and
# counted (tests/test_leaks.c); like test_nomem, it needs its own link line.
$(B)/tests/test_leaks: tests/test_leaks.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc,--wrap=free $(STATIC) $(LIBS)

# Memcheck: errors and definite, indirect or possible leaks fail the program
# (exit 99, counted as a FAIL by tests/run.sh).  SPHSTAB_TEST_QUICK divides
# the repetitions of test_stress by 10 (same code paths).  Valgrind computes
# long double in double precision, which the oracles' tolerances allow.
VALGRIND_FLAGS := -q --error-exitcode=99 --leak-check=full \
                  --errors-for-leak-kinds=definite,indirect,possible
valgrind: $(TEST_PROGS)
	@if [ "$(SANITIZE)" = 1 ]; then echo "make valgrind: not with SANITIZE=1"; exit 1; fi
	@B=$(B) SPHSTAB_TEST_QUICK=1 sh tests/run.sh -w "$(VALGRIND) $(VALGRIND_FLAGS)" $(TEST_PROGS)

# Static analysis.  The sources are checked as the build compiles them.
QUALITY_SRC := $(wildcard lib/*/*.c) $(wildcard tests/*.c) $(wildcard examples/*.c) $(wildcard bench/*.c) \
               $(wildcard sphstab-map/*.c)
CPPCHECK_FLAGS := --enable=warning,style,performance,portability --std=c99 --error-exitcode=1 \
                  --inline-suppr --quiet --suppressions-list=mk/cppcheck.supp \
                  -Iinclude -Ilib -Itests
cppcheck:
	$(CPPCHECK) $(CPPCHECK_FLAGS) $(QUALITY_SRC)

tidy: build/config.mk
	$(CLANG_TIDY) --quiet $(QUALITY_SRC) -- $(WARN) -Iinclude -Ilib -Itests $(PKG_CFLAGS)

# ThreadSanitizer: the library and the thread tests rebuilt in build/tsan
# (with SPHSTAB_TEST_QUICK: test_zone_threads its 2D lattices and bcc,
# test_threads one fresh shared scene per 2D/3D case).  test_map_cell
# evaluates cells of one const scene from 3 threads, test_map_plan one plan's
# map on 1 to 3 threads and every core, with a progress callback;
# test_zone_reuse maps whose tasks share planned geometries on 2 threads;
# test_map_stream maps whose rows are handed over while the rest compute.
TSAN_B := build/tsan
TSAN_PROGS := $(TSAN_B)/tests/test_threads $(TSAN_B)/tests/test_zone_threads \
              $(TSAN_B)/tests/test_map_cell $(TSAN_B)/tests/test_map_plan \
              $(TSAN_B)/tests/test_zone_reuse $(TSAN_B)/tests/test_map_stream
tsan: build/config.mk
	@$(MAKE) --no-print-directory B=$(TSAN_B) SANITIZE= CFLAGS='-O1 -g -fsanitize=thread' \
	    LDFLAGS=-fsanitize=thread $(TSAN_PROGS)
	@TSAN_OPTIONS='halt_on_error=1 exitcode=66' B=$(TSAN_B) SPHSTAB_TEST_QUICK=1 sh tests/run.sh \
	    $(TSAN_PROGS)

# libFuzzer: the library rebuilt with clang and coverage instrumentation
# (fuzzer-no-link) plus ASan and UBSan in build/fuzz, each target linked with
# -fsanitize=fuzzer and run FUZZ_SECONDS, one after the other (make fuzz), or
# alone (make fuzz-scene, fuzz-map, fuzz-sim).  The corpora grow in
# build/fuzz/corpus* across runs; a crash is written to build/fuzz/crash-*
# (map-crash-*, sim-crash-*) and replayed with build/fuzz/fuzz_scene
# build/fuzz/crash-*.  Each crash found becomes a test in
# tests/test_regress.c.  The scene and sim targets run with -len_control=0:
# their decoders read 100 to 400 bytes before they reach the 2D/3D calls,
# and libFuzzer's default length control, which lengthens inputs by a few
# bytes per thousand runs, kept a 60-second run of fuzz_scene from an empty
# corpus at 4-byte inputs (1284 runs).
FUZZ_B := build/fuzz
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_RUN := -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
FUZZ_LINK := $(CLANG) $(WARN) -Iinclude -O1 -g -fsanitize=fuzzer $(FUZZ_SAN)
.PHONY: fuzz-scene fuzz-map fuzz-sim
FUZZ_LIB = @$(MAKE) --no-print-directory B=$(FUZZ_B) SANITIZE= CC=$(CLANG) \
	    CFLAGS='-O1 -g -fsanitize=fuzzer-no-link $(FUZZ_SAN)' LDFLAGS='$(FUZZ_SAN)' $(FUZZ_B)/libsphstab.a
fuzz: build/config.mk
	@$(MAKE) --no-print-directory fuzz-scene
	@$(MAKE) --no-print-directory fuzz-map
	@$(MAKE) --no-print-directory fuzz-sim
fuzz-scene: build/config.mk
	$(FUZZ_LIB)
	$(FUZZ_LINK) tests/fuzz_scene.c -o $(FUZZ_B)/fuzz_scene $(FUZZ_B)/libsphstab.a $(LIBS)
	@mkdir -p $(FUZZ_B)/corpus
	$(FUZZ_B)/fuzz_scene $(FUZZ_RUN) -len_control=0 -max_len=1024 \
	    -artifact_prefix=$(FUZZ_B)/ $(FUZZ_B)/corpus
fuzz-map: build/config.mk
	$(FUZZ_LIB)
	$(FUZZ_LINK) -pthread tests/fuzz_map_options.c \
	    $(MAP_PARTS) -o $(FUZZ_B)/fuzz_map_options $(FUZZ_B)/libsphstab.a $(LIBS)
	@mkdir -p $(FUZZ_B)/corpus-map
	@printf -- '--kernel\nquartic\n--format\ncsv\n--cols\n4\n--rows\n3' > $(FUZZ_B)/corpus-map/seed1
	@printf -- '--map\ntheta\n--hdx\n1:2\n--cols\n3\n--rows\n2\n--show\ngrowth' > $(FUZZ_B)/corpus-map/seed2
	@printf -- '--report\n--hdx\n1.2\n--stress\n-0.02\n--sound-speed\n1\n--at-theta\n0.5,1' > $(FUZZ_B)/corpus-map/seed3
	$(FUZZ_B)/fuzz_map_options $(FUZZ_RUN) -close_fd_mask=3 \
	    -artifact_prefix=$(FUZZ_B)/map- $(FUZZ_B)/corpus-map
fuzz-sim: build/config.mk
	$(FUZZ_LIB)
	$(FUZZ_LINK) tests/fuzz_sim.c -o $(FUZZ_B)/fuzz_sim $(FUZZ_B)/libsphstab.a $(LIBS)
	@mkdir -p $(FUZZ_B)/corpus-sim
	$(FUZZ_B)/fuzz_sim $(FUZZ_RUN) -len_control=0 -max_len=1024 \
	    -artifact_prefix=$(FUZZ_B)/sim- $(FUZZ_B)/corpus-sim

quality: cppcheck tidy tsan fuzz valgrind
