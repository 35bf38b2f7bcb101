# Include paths and libraries of libemParticles, for its own Make/options and
# for every application and test that uses it (one list, kept here). Every
# header of the library is found through its lnInclude folder, which wmake
# links anew when it builds the library: a new model needs no edit here.
EMP_SRC = $(EMP_PROJECT_DIR)/src/emParticles

EMP_INC = \
    -isystem /usr/include/eigen3 \
    -I$(EMP_SRC)/lnInclude \
    -I$(LIB_SRC)/finiteVolume/lnInclude \
    -I$(LIB_SRC)/meshTools/lnInclude \
    -I$(LIB_SRC)/lagrangian/basic/lnInclude \
    -I$(LIB_SRC)/lagrangian/distributionModels/distributionModel

EMP_FOAM_LIBS = \
    -lfiniteVolume \
    -lfvOptions \
    -lmeshTools \
    -llagrangian \
    -ldistributionModels

EMP_LIBS = \
    -L$(FOAM_USER_LIBBIN) \
    -lemParticles \
    $(EMP_FOAM_LIBS)
