# Include paths and libraries of libemParticles, for its own Make/options and
# for every application and test that uses it (one list, kept here).
EMP_SRC = $(EMP_PROJECT_DIR)/src/emParticles

EMP_INC = \
    -isystem /usr/include/eigen3 \
    -I$(EMP_SRC)/include \
    -I$(EMP_SRC)/kernels \
    -I$(EMP_SRC)/emParticle \
    -I$(EMP_SRC)/emParticleCloud \
    -I$(EMP_SRC)/patchInteraction \
    -I$(EMP_SRC)/fluid \
    -I$(EMP_SRC)/submodels/externalField \
    -I$(EMP_SRC)/submodels/externalField/uniform \
    -I$(EMP_SRC)/submodels/externalField/linearGradient \
    -I$(EMP_SRC)/submodels/externalField/dipole \
    -I$(EMP_SRC)/submodels/externalField/volField \
    -I$(EMP_SRC)/submodels/particleForce \
    -I$(EMP_SRC)/submodels/particleForce/lorentz \
    -I$(EMP_SRC)/submodels/particleForce/magnetization \
    -I$(EMP_SRC)/submodels/particleForce/drag \
    -I$(LIB_SRC)/finiteVolume/lnInclude \
    -I$(LIB_SRC)/meshTools/lnInclude \
    -I$(LIB_SRC)/lagrangian/basic/lnInclude

EMP_FOAM_LIBS = \
    -lfiniteVolume \
    -lmeshTools \
    -llagrangian

EMP_LIBS = \
    -L$(FOAM_USER_LIBBIN) \
    -lemParticles \
    $(EMP_FOAM_LIBS)
