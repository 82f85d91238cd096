# map.mk: the program sphstab-map (sphstab-map/: options, rendering and the report over the
# library's map plan), built as $(B)/sphstab-map with POSIX threads.  MAP_PARTS (every source but
# main.c) is also linked into the option fuzzer (mk/quality.mk).
MAP_SRC := $(wildcard sphstab-map/*.c)
MAP_PARTS := $(filter-out sphstab-map/main.c,$(MAP_SRC))
MAP_OBJ := $(MAP_SRC:sphstab-map/%.c=$(B)/cli/%.o)

$(B)/cli/%.o: sphstab-map/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -pthread -c $< -o $@

$(B)/sphstab-map: $(MAP_OBJ) $(STATIC)
	$(CC) $(ALL_CFLAGS) -pthread $(MAP_OBJ) -o $@ $(LDFLAGS) $(STATIC) $(LIBS) -pthread

all: $(B)/sphstab-map

-include $(wildcard $(B)/cli/*.d)

# tests/test_map_remedies.sh recomputes the cells of the schemes' maps with this checker (built
# by the generic rule of tests/%).
test: $(B)/tests/map_remedies_check
