# Makefile for sphstab: plain make, no configure step.
#   make            library (static and shared) and examples
#   make map        the default stability map (README's first command)
#   make test       the test suite (README's second command); SANITIZE=1 for ASan+UBSan
#   make install    PREFIX=/usr/local DESTDIR= ; make uninstall
# The first make runs the dependency step mk/deps.sh (apt-get as root when
# GSL or LAPACKE is missing) and keeps its answer in build/config.mk.

PREFIX ?= /usr/local
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
CC ?= cc
CXX ?= c++
CFLAGS ?= -O2 -g
CXXFLAGS ?= -O2 -g
AR ?= ar

VERSION := $(shell sed -n 's/^\#define SPHSTAB_VERSION "\(.*\)"/\1/p' include/sphstab/status.h)
SOVERSION := 1
B := build

WARN := -std=c99 -pedantic -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes \
        -Wmissing-prototypes -Wdouble-promotion -Wformat=2 -Wundef
ifeq ($(SANITIZE),1)
  B := build/sanitize
  SAN_FLAGS := -fsanitize=address,undefined
  CFLAGS += -O1 -g $(SAN_FLAGS) -fno-omit-frame-pointer -fno-sanitize-recover=all
  LDFLAGS += $(SAN_FLAGS)
endif

NODEPS := clean distclean uninstall help
ifeq ($(filter $(NODEPS),$(MAKECMDGOALS)),)
ifneq ($(MAKECMDGOALS),)
DEPS_NEEDED := 1
else
DEPS_NEEDED := 1
endif
endif
ifdef DEPS_NEEDED
-include build/config.mk
build/config.mk: mk/deps.sh
	@mkdir -p build
	@sh mk/deps.sh > $@.tmp && mv $@.tmp $@ || { rm -f $@.tmp; exit 1; }
endif

ALL_CFLAGS := $(WARN) -Iinclude -Ilib $(PKG_CFLAGS) $(CFLAGS) -MMD -MP
LIBS := $(PKG_LIBS) -lm

LIB_SRC := $(wildcard lib/*.c)
LIB_OBJ := $(LIB_SRC:lib/%.c=$(B)/lib/%.o)
STATIC := $(B)/libsphstab.a
SHARED := $(B)/libsphstab.so.$(VERSION)

TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(B)/tests/%)
EXAMPLE_SRC := $(wildcard examples/*.c)
EXAMPLE_BIN := $(EXAMPLE_SRC:examples/%.c=$(B)/examples/%)

.PHONY: all lib examples test check map install uninstall clean help
all: lib examples
lib: $(STATIC) $(SHARED)
examples: $(EXAMPLE_BIN)

$(B)/lib/%.o: lib/%.c
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -fPIC -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(SHARED): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,libsphstab.so.$(SOVERSION) $(LDFLAGS) -o $@ $^ $(LIBS)
	ln -sf libsphstab.so.$(VERSION) $(B)/libsphstab.so.$(SOVERSION)
	ln -sf libsphstab.so.$(SOVERSION) $(B)/libsphstab.so

$(B)/tests/%: tests/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS) -lpthread

$(B)/examples/%: examples/%.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

# Allocation-failure injection: the library's malloc and calloc are wrapped.
$(B)/tests/test_nomem: tests/test_nomem.c $(STATIC)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Itests $< -o $@ $(LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc $(STATIC) $(LIBS)

# The public header must compile as C++.
$(B)/tests/cxx_header: tests/cxx_header.cc include/sphstab.h $(wildcard include/sphstab/*.h) $(STATIC)
	@mkdir -p $(@D)
	$(CXX) -std=c++11 -Wall -Wextra -pedantic -Iinclude $(CXXFLAGS) $< -o $@ $(LDFLAGS) $(STATIC) $(LIBS)

TEST_PROGS := $(TEST_BIN) $(B)/tests/cxx_header
TEST_SCRIPTS := $(wildcard tests/test_*.sh)

test: $(TEST_PROGS) $(EXAMPLE_BIN)
	@B=$(B) SAN_FLAGS='$(SAN_FLAGS)' sh tests/run.sh $(TEST_PROGS) $(TEST_SCRIPTS)
check: test

map: $(B)/examples/stability_map
	@$(B)/examples/stability_map

sphstab.pc: mk/sphstab.pc.in Makefile
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	    -e 's|@VERSION@|$(VERSION)|' mk/sphstab.pc.in > $@

install: lib sphstab.pc
	install -d $(DESTDIR)$(INCLUDEDIR)/sphstab $(DESTDIR)$(LIBDIR) $(DESTDIR)$(PKGCONFIGDIR)
	install -m 644 include/sphstab.h $(DESTDIR)$(INCLUDEDIR)/sphstab.h
	install -m 644 include/sphstab/*.h $(DESTDIR)$(INCLUDEDIR)/sphstab/
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/libsphstab.a
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/libsphstab.so.$(VERSION)
	ln -sf libsphstab.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libsphstab.so.$(SOVERSION)
	ln -sf libsphstab.so.$(SOVERSION) $(DESTDIR)$(LIBDIR)/libsphstab.so
	install -m 644 sphstab.pc $(DESTDIR)$(PKGCONFIGDIR)/sphstab.pc

uninstall:
	rm -f $(DESTDIR)$(INCLUDEDIR)/sphstab.h $(DESTDIR)$(INCLUDEDIR)/sphstab/*.h $(DESTDIR)$(LIBDIR)/libsphstab.a \
	      $(DESTDIR)$(LIBDIR)/libsphstab.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libsphstab.so.$(SOVERSION) \
	      $(DESTDIR)$(LIBDIR)/libsphstab.so $(DESTDIR)$(PKGCONFIGDIR)/sphstab.pc

clean:
	rm -rf build sphstab.pc

help:
	@sed -n '2,9p' Makefile

# Further targets (figures, bench, valgrind, fuzz, ...) live in mk/*.mk.
-include $(wildcard mk/*.mk)
-include $(wildcard $(B)/lib/*.d $(B)/tests/*.d $(B)/examples/*.d)
