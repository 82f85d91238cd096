# quality.mk: test programs with special link flags, and the quality targets
# (sanitizers, valgrind, static analysis, formatting, threads, fuzzing).

# Leak accounting: the library's malloc, calloc and free are wrapped and
# counted (tests/test_leaks.c); like test_nomem, it needs its own link line.
$(B)/tests/test_leaks: tests/test_leaks.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc,--wrap=free $(STATIC) $(LIBS)
