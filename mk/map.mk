# map.mk: the stability map example uses POSIX threads for large maps.
$(B)/examples/stability_map: examples/stability_map.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -pthread $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS) -pthread
