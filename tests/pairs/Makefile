#------------------------------------------------------------------------------
# emParticleFoam: pair-force and neighbour-search tests (GoogleTest)
# Copyright (C) 2026 emParticleFoam authors
# License: GPL-3.0-or-later (see README.md)
#
# Builds every *Test.C here into one binary, $(BINDIR)/emParticlePairTests.
#   make          build (a rerun with nothing changed does nothing)
#   make check    build and run
#   make clean    remove build/ and the binary
#------------------------------------------------------------------------------

BINDIR   ?= ../../platforms/linux64GccDPInt32Opt/bin
BUILDDIR := build
TARGET   := $(BINDIR)/emParticlePairTests

CXX      := g++
CXXFLAGS := -std=c++11 -O2 -Wall -Wextra
CPPFLAGS := -isystem /usr/include/eigen3 -I../../src/emParticles/kernels
LDLIBS   := -lgtest_main -lgtest -pthread

SOURCES  := $(wildcard *Test.C)
OBJECTS  := $(SOURCES:%.C=$(BUILDDIR)/%.o)

.PHONY: all check clean

all: $(TARGET)

$(TARGET): $(OBJECTS) | $(BINDIR)
	$(CXX) $(CXXFLAGS) -o $@ $(OBJECTS) $(LDLIBS)

# -MMD -MP: each object's header dependencies, read back below
$(BUILDDIR)/%.o: %.C | $(BUILDDIR)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILDDIR) $(BINDIR):
	mkdir -p $@

check: $(TARGET)
	$(TARGET)

clean:
	rm -rf $(BUILDDIR) $(TARGET)

-include $(OBJECTS:.o=.d)

#------------------------------------------------------------------------------
