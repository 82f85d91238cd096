# map.mk: stability_map, a thin program over the library's map cells: examples/stability_map.c
# (main) and its parts in examples/map/ (options, checks, computation with POSIX threads, output,
# the one-scene report).  MAP_PARTS is also linked into the option fuzzer (mk/quality.mk).
MAP_PARTS := $(wildcard examples/map/*.c)
MAP_OBJ := $(MAP_PARTS:examples/map/%.c=$(B)/examples/map/%.o)

$(B)/examples/map/%.o: examples/map/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -pthread -c $< -o $@

$(B)/examples/stability_map: examples/stability_map.c $(MAP_OBJ) $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -pthread $< $(MAP_OBJ) -o $@ $(LDFLAGS) $(STATIC) $(LIBS) -pthread

-include $(wildcard $(B)/examples/map/*.d)

# tests/test_map_remedies.sh recomputes the cells of the schemes' maps with this checker (built
# by the generic rule of tests/%).
test: $(B)/tests/map_remedies_check
