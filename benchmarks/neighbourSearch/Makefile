#------------------------------------------------------------------------------
# emParticleFoam: neighbour-search benchmark
# Copyright (C) 2026 emParticleFoam authors
# License: GPL-3.0-or-later (see README.md)
#
# Portable -O3 (no -march=native), one thread. ./run builds and runs it.
#------------------------------------------------------------------------------

BUILDDIR := build
TARGET   := $(BUILDDIR)/neighbourSearchBenchmark

CXX      := g++
CXXFLAGS := -std=c++11 -O3 -Wall -Wextra
CPPFLAGS := -isystem /usr/include/eigen3 -I../../src/emParticles/kernels -I../include

.PHONY: all clean

all: $(TARGET)

# -MMD -MP: header dependencies, read back below
$(TARGET): neighbourSearchBenchmark.C | $(BUILDDIR)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -MMD -MP $< -o $@

$(BUILDDIR):
	mkdir -p $@

clean:
	rm -rf $(BUILDDIR)

-include $(TARGET).d

#------------------------------------------------------------------------------
