#------------------------------------------------------------------------------
# emParticleFoam: GoogleTest tests of the standalone finite-difference scheme
# (applications/utilities/emFDScheme). Plain GNU make, no OpenFOAM needed.
# Copyright (C) 2026 emParticleFoam authors
# License: GPL-3.0-or-later (see README.md)
#
# Builds every *Test.C here and the scheme's library sources (every .C of
# emFDScheme but the program's main) into one binary,
# $(BINDIR)/emFDSchemeTests.
#   make          build (a rerun with nothing changed does nothing)
#   make check    build and run
#   make clean    remove build/ and the binary
#------------------------------------------------------------------------------

BINDIR    ?= ../../platforms/linux64GccDPInt32Opt/bin
BUILDDIR  := build
SCHEMEDIR := ../../applications/utilities/emFDScheme
KERNELDIR := ../../src/emParticles/kernels
TARGET    := $(BINDIR)/emFDSchemeTests

CXX      := g++
CXXFLAGS := -std=c++11 -O2 -Wall -Wextra
CPPFLAGS := -isystem /usr/include/eigen3 -I$(SCHEMEDIR) -I$(KERNELDIR) \
            -DFD_SCHEME_DIR='"$(abspath $(SCHEMEDIR))"'
LDLIBS   := -lgtest_main -lgtest -pthread

TESTS       := $(wildcard *Test.C)
LIBSOURCES  := $(filter-out $(SCHEMEDIR)/emFDScheme.C, \
                 $(wildcard $(SCHEMEDIR)/*.C))
OBJECTS     := $(TESTS:%.C=$(BUILDDIR)/%.o) \
               $(patsubst $(SCHEMEDIR)/%.C,$(BUILDDIR)/lib/%.o,$(LIBSOURCES))

.PHONY: all check clean

all: $(TARGET)

$(TARGET): $(OBJECTS) | $(BINDIR)
	$(CXX) $(CXXFLAGS) -o $@ $(OBJECTS) $(LDLIBS)

# -MMD -MP: each object also lists the headers it includes
$(BUILDDIR)/%.o: %.C | $(BUILDDIR)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILDDIR)/lib/%.o: $(SCHEMEDIR)/%.C | $(BUILDDIR)/lib
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILDDIR) $(BUILDDIR)/lib $(BINDIR):
	mkdir -p $@

check: $(TARGET)
	$(TARGET)

clean:
	rm -rf $(BUILDDIR) $(TARGET)

-include $(OBJECTS:.o=.d)
