# emParticleFoam: GoogleTest tests of the header-only kernels in
# src/emParticles/kernels. Plain GNU make, no OpenFOAM needed.
#
#     make          build $(BINDIR)/emParticleKernelTests
#     make check    build and run it
#     make clean    remove the objects and the binary

BINDIR ?= ../../platforms/linux64GccDPInt32Opt/bin
BUILDDIR := build
KERNELDIR := ../../src/emParticles/kernels

CXX := g++
CXXFLAGS := -std=c++11 -O2 -Wall -Wextra -pthread
CPPFLAGS := -isystem /usr/include/eigen3 -I$(KERNELDIR)
LDLIBS := -lgtest -lgtest_main -pthread

SOURCES := $(wildcard *Test.C)
OBJECTS := $(SOURCES:%.C=$(BUILDDIR)/%.o)
TESTS := $(BINDIR)/emParticleKernelTests

.PHONY: all check clean

all: $(TESTS)

$(TESTS): $(OBJECTS) | $(BINDIR)
	$(CXX) $(CXXFLAGS) -o $@ $(OBJECTS) $(LDLIBS)

# -MMD -MP: each object also lists the kernel headers it includes
$(BUILDDIR)/%.o: %.C | $(BUILDDIR)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILDDIR) $(BINDIR):
	mkdir -p $@

check: $(TESTS)
	$(TESTS)

clean:
	rm -rf $(BUILDDIR) $(TESTS)

-include $(OBJECTS:.o=.d)
