# Builds fv_cantilever against an installed flexvlm (module flexvlm, its
# libflexvlm-fortran.a, libflexvlm-client and libflexvlm), out of tree:
#   make -f /path/to/examples/sdk/fortran/Makefile PREFIX=/opt/flexvlm
# The build goes into the current folder. With pkg-config (PKG_CONFIG_PATH
# = PREFIX/LIBDIR/pkgconfig) the flags come from flexvlm-fortran.pc; without
# it from PREFIX, LIBDIR and FMODDIR. CLIENT_LIBDIR: where libflexvlm-client
# is when not beside libflexvlm-fortran.
SRCDIR  ?= $(dir $(lastword $(MAKEFILE_LIST)))
PREFIX  ?= /usr/local
LIBDIR  ?= $(PREFIX)/lib
FMODDIR ?= $(shell PKG_CONFIG_PATH=$(LIBDIR)/pkgconfig pkg-config --variable=fmoddir flexvlm-fortran 2>/dev/null || echo $(PREFIX)/include/flexvlm/fortran)
CLIENT_LIBDIR ?= $(LIBDIR)
FC      ?= gfortran
ifeq ($(FC),f77)
FC      = gfortran
endif
FFLAGS  ?= -O2 -g
FFLAGS  += -std=f2008 -pedantic -Wall -Wextra -Wimplicit-interface
FLEXVLM_FFLAGS = -I$(FMODDIR)
FLEXVLM_LIBS   = -L$(LIBDIR) -L$(CLIENT_LIBDIR) -Wl,-rpath,$(LIBDIR) -Wl,-rpath,$(CLIENT_LIBDIR) \
                 -lflexvlm-fortran -lflexvlm-client -lflexvlm

fv_cantilever: $(SRCDIR)cantilever.f90
	$(FC) $(FFLAGS) $(FLEXVLM_FFLAGS) -o $@ $< $(LDFLAGS) $(FLEXVLM_LIBS)

clean:
	rm -f fv_cantilever

.PHONY: clean
