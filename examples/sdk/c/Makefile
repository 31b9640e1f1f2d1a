# The same client built with pkg-config instead of CMake:
#   make                                     # SDK under /usr or /usr/local
#   make PKG_CONFIG_PATH=/prefix/lib/pkgconfig
CC ?= cc
CFLAGS ?= -O2 -g
# (override: also when CFLAGS is given on the command line)
override CFLAGS += -std=c11 -Wall -Wextra
PKG_CONFIG ?= pkg-config
PC = PKG_CONFIG_PATH='$(PKG_CONFIG_PATH)' $(PKG_CONFIG)

FLEXVLM_CFLAGS := $(shell $(PC) --cflags flexvlm-client)
FLEXVLM_LIBS := $(shell $(PC) --libs flexvlm-client)

linear_beam_client: linear_beam_client.c
	@test -n "$(FLEXVLM_LIBS)" || { echo "pkg-config cannot find flexvlm-client (set PKG_CONFIG_PATH)" >&2; exit 1; }
	$(CC) $(CFLAGS) $(FLEXVLM_CFLAGS) -o $@ $< $(LDFLAGS) $(FLEXVLM_LIBS) -lm

clean:
	rm -f linear_beam_client

.PHONY: clean
