#------------------------------------------------------------------------------
# emParticleFoam benchmarks: the pipe mesh and DPMFoam's case, shared by
# benchmarks/scale/run (-mesh pipe) and benchmarks/injection/run.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
# Sourced by a benchmark's run script; needs its foamHeader.
#
#   pipeBlockMesh              the pipe's blockMeshDict on stdout
#   writeDpmCase dir coupled injection interaction
#                              a DPMFoam case in dir (Debian's
#                              /usr/bin/DPMFoam) on $mesh's polyMesh: end
#                              time $endTime, step $dt, written at the end
#                              (writeInterval $dpmWriteInterval steps),
#                              profiling on (cloud::solve's time), uniform
#                              flow 0.01 m/s along x, particle density
#                              $rhoP, sphereDrag only, no gravity, Euler;
#                              'coupled' true or false; 'injection' the
#                              entries of subModels.injectionModels and
#                              'interaction' those of localInteractionCoeffs
#   dpmCloud dir               seconds of cloud::solve over all steps, and
#                              its number of calls (the last profiling
#                              written)
#------------------------------------------------------------------------------

# pipeBlockMesh: length 2 along x, radius 0.5 about y = z = 0.5 (the rve
# box's bounding box), the usual five-block O-grid: a square core of
# 20 x 20 cells and four blocks of 20 x 16 between it and the wall, 80
# cells along x: 134,400 cells. Patches xMin, xMax (the ends) and wall.
# Vertices 0-7 at x = 0 (core 0-3, on the wall 4-7 at 45 degrees), 8-15
# at x = 2
pipeBlockMesh() {
    cat <<EOT
$(foamHeader blockMeshDict)
scale 1;
vertices
(
    (0 0.3 0.3) (0 0.7 0.3) (0 0.7 0.7) (0 0.3 0.7)
    (0 0.1464466094 0.1464466094) (0 0.8535533906 0.1464466094)
    (0 0.8535533906 0.8535533906) (0 0.1464466094 0.8535533906)
    (2 0.3 0.3) (2 0.7 0.3) (2 0.7 0.7) (2 0.3 0.7)
    (2 0.1464466094 0.1464466094) (2 0.8535533906 0.1464466094)
    (2 0.8535533906 0.8535533906) (2 0.1464466094 0.8535533906)
);
blocks
(
    hex (0 1 2 3 8 9 10 11) (20 20 80) simpleGrading (1 1 1)
    hex (4 5 1 0 12 13 9 8) (20 16 80) simpleGrading (1 1 1)
    hex (5 6 2 1 13 14 10 9) (20 16 80) simpleGrading (1 1 1)
    hex (6 7 3 2 14 15 11 10) (20 16 80) simpleGrading (1 1 1)
    hex (7 4 0 3 15 12 8 11) (20 16 80) simpleGrading (1 1 1)
);
edges
(
    arc 4 5 (0 0.5 0) arc 5 6 (0 1 0.5) arc 6 7 (0 0.5 1) arc 7 4 (0 0 0.5)
    arc 12 13 (2 0.5 0) arc 13 14 (2 1 0.5) arc 14 15 (2 0.5 1) arc 15 12 (2 0 0.5)
);
boundary
(
    xMin { type patch; faces ((0 3 2 1) (4 0 1 5) (5 1 2 6) (6 2 3 7) (7 3 0 4)); }
    xMax { type patch; faces ((8 9 10 11) (12 13 9 8) (13 14 10 9) (14 15 11 10) (15 12 8 11)); }
    wall { type wall; faces ((4 5 13 12) (5 6 14 13) (6 7 15 14) (7 4 12 15)); }
);
EOT
}

# writeDpmCase dir coupled injection interaction (see above)
writeDpmCase() {
    local d=$1 coupled=$2
    rm -rf "$d"; mkdir -p "$d/0" "$d/constant" "$d/system"
    cp -r "$mesh/constant/polyMesh" "$d/constant/"
    cat > "$d/system/controlDict" <<EOT
$(foamHeader controlDict)
application DPMFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $endTime; deltaT $dt; writeControl timeStep;
writeInterval $dpmWriteInterval;
purgeWrite 0; writeFormat binary; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 6; runTimeModifiable false;
profiling { active true; cpuInfo false; memInfo false; sysInfo false; }
EOT
    cat > "$d/system/fvSchemes" <<EOT
$(foamHeader fvSchemes)
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(alphaPhi.air,U.air) Gauss linear;
    div(((alpha.air*nuEff.air)*dev2(T(grad(U.air))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOT
    cat > "$d/system/fvSolution" <<EOT
$(foamHeader fvSolution)
solvers
{
    "(p|kinematicCloud:theta)" { solver GAMG; smoother DICGaussSeidel; tolerance 1e-7; relTol 0.01; }
    "(p|kinematicCloud:theta)Final" { solver GAMG; smoother DICGaussSeidel; tolerance 1e-7; relTol 0; }
    "U.air.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-9; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; momentumPredictor no; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
relaxationFactors {}
EOT
    cat > "$d/constant/transportProperties" <<EOT
$(foamHeader transportProperties)
continuousPhase air; rho.air 2200; transportModel Newtonian; nu 5.909090909090909e-05;
EOT
    echo "$(foamHeader turbulenceProperties.air) simulationType laminar;" > "$d/constant/turbulenceProperties.air"
    cat > "$d/constant/g" <<EOT
FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }
dimensions [0 1 -2 0 0 0 0]; value (0 0 0);
EOT
    cat > "$d/0/U.air" <<EOT
FoamFile { version 2.0; format ascii; class volVectorField; object U.air; }
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0.01 0 0);
boundaryField { ".*" { type fixedValue; value uniform (0.01 0 0); } }
EOT
    cat > "$d/0/p" <<EOT
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { ".*" { type zeroGradient; } }
EOT
    cat > "$d/constant/kinematicCloudProperties" <<EOT
$(foamHeader kinematicCloudProperties)
solution
{
    active true; coupled $coupled; transient yes; cellValueSourceCorrection off;
    maxCo 1;
    interpolationSchemes { rho.air cell; U.air cell; mu.air cell; }
    integrationSchemes { U Euler; }
    sourceTerms { schemes { U semiImplicit 1; } }
}
constantProperties
{
    parcelTypeId 1; rhoMin 1e-15; minParcelMass 1e-15; rho0 $rhoP;
    youngsModulus 1e8; poissonsRatio 0.35; constantVolume false; alphaMax 0.99;
}
subModels
{
    particleForces { sphereDrag; }
    injectionModels
    {
$3
    }
    dispersionModel none;
    patchInteractionModel localInteraction;
    localInteractionCoeffs { patches ( $4 ); }
    heatTransferModel none;
    surfaceFilmModel none;
    collisionModel none;
    stochasticCollisionModel none;
    radiation off;
}
cloudFunctions {}
EOT
}

# dpmCloud dir: seconds of cloud::solve over all steps, and its count
dpmCloud() {
    local prof
    prof=$( (ls -d "$1"/processor0/*/uniform/profiling "$1"/*/uniform/profiling 2>/dev/null || true) | tail -1)
    [ -n "$prof" ] || { echo "- -"; return; }
    awk '/description/ && /cloud::solve/ {f = 1}
         f && /calls/ {c = $2}
         f && /totalTime/ {gsub(";", "", $2); t = $2; f = 0}
         END {print t, c}' "$prof"
}
