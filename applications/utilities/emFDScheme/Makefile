#------------------------------------------------------------------------------
# emParticleFoam: emFDScheme, the paper's own finite-difference scheme,
# standalone (no OpenFOAM). Plain GNU make.
# Copyright (C) 2026 emParticleFoam authors
# License: GPL-3.0-or-later (see README.md)
#
#   make          build $(BINDIR)/emFDScheme (a rerun with nothing changed
#                 does nothing)
#   make clean    remove build/ and the binary
#
# The library sources (every .C but the program's) are also compiled by
# tests/fdScheme/Makefile into the test binary.
#------------------------------------------------------------------------------

BINDIR   ?= ../../../platforms/linux64GccDPInt32Opt/bin
BUILDDIR := build
KERNELDIR := ../../../src/emParticles/kernels
TARGET   := $(BINDIR)/emFDScheme

CXX      := g++
CXXFLAGS := -std=c++11 -O2 -Wall -Wextra
CPPFLAGS := -isystem /usr/include/eigen3 -I$(KERNELDIR)

SOURCES  := $(wildcard *.C)
OBJECTS  := $(SOURCES:%.C=$(BUILDDIR)/%.o)

.PHONY: all clean

all: $(TARGET)

$(TARGET): $(OBJECTS) | $(BINDIR)
	$(CXX) $(CXXFLAGS) -o $@ $(OBJECTS)

# -MMD -MP: each object also lists the headers it includes
$(BUILDDIR)/%.o: %.C | $(BUILDDIR)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILDDIR) $(BINDIR):
	mkdir -p $@

clean:
	rm -rf $(BUILDDIR) $(TARGET)

-include $(OBJECTS:.o=.d)
