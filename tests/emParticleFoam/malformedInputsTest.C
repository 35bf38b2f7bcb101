/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Every input is checked before anything is written: a table of malformed
    inputs, one row each (which file, what text replaces what, which words
    the message must contain), for every file, dictionary, key and model
    name the project reads. Each row edits a copy of a valid case and runs
    the real emParticleFoam on it; the run must exit non-zero with a fatal
    error (not a floating-point exception) whose message holds the row's
    words (the file, the key, what is valid), and must leave every file of
    the case as it was (names, times and contents).

    The two valid cases the rows edit (each run to its end as a control,
    which must write its output):
      - box: tests/emParticleFoam/case (2 x 1 x 1, cyclic in x1, walls),
        every submodel with its keys, a staggered dictionary, one step;
      - reinsert: the same box with plain left/right patches re-inserting
        into each other, walls (the y faces, one patch facing two ways),
        bottom and top;
      - placed: the box case whose particles are the initial cloud of time
        0 written by emPlaceParticles (output cloud, ascii: 50 particles of
        radius 0.02), initialParticles giving only their properties; its
        rows edit the cloud's files as a user or another tool might.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

using namespace emptest;

namespace
{

// * * * * * * * * * * * * * * * The valid cases  * * * * * * * * * * * * * //

const std::string cloudBody = R"~(
motion          dynamic;
coupling        oneWay;
integration     { phi 0.5; tolerance 1e-10; maxIterations 20; subSteps 2; }
forces
{
    lorentz         {}
    magnetization   {}
    drag            { law Chow; }
}
pairInteractions
{
    contact         { model overlap; Kp 0.01; pp 2; }
    friction        { Kf 0.01; muS 0.3; muD 0.2; }
    nearField       { basis mass; a1 1e-3; beta1 2; a2 1e-9; beta2 4; cutoff 5e-3; }
    skin            0.2;
    refreshInterval 0;
}
electricField       { type uniform; value constant (0 0 1); }
magneticField
{
    type linearGradient; value (0 0 1); origin (0 0 0);
    gradient (0 0 0  0 0 0  0 0 1);
}
initialParticles
{
    radius 1e-3; density 5000; chargeDensity 1; gamma 1e-6; species 1;
    particles
    (
        { position (0.5 0.5 0.5); U (0 0 0); }
        { position (1.5 0.5 0.5); U (0.1 0 0); radius 2e-3; }
    );
}
PATCHES
trajectories        { interval 1; }
)~";

const std::string boxPatches =
    "patchInteraction    { walls { type rebound; e 0.9; } }";

const std::string reinsertPatches = R"~(patchInteraction
{
    left    { type reinsert; neighbourPatch right; }
    right   { type reinsert; neighbourPatch left; }
    "(walls|bottom|top)" { type rebound; e 0.9; }
})~";

const std::string staggeredBody = R"~(
staggered
{
    tolerance 1e-3; Kd 10; p 2; wf 1; wp 1; maxDeltaT 0.05; minDeltaT 1e-9;
    maxGrowth 2; minShrink 0.2; maxRestartRatio 0.9;
}
)~";

const std::string reinsertMesh = R"~(
scale 1;
vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 1) (2 0 1) (2 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1));
boundary
(
    left    { type patch; faces ((0 4 7 3)); }
    right   { type patch; faces ((1 2 6 5)); }
    walls   { type wall; faces ((0 1 5 4) (3 7 6 2)); }
    bottom  { type wall; faces ((0 3 2 1)); }
    top     { type wall; faces ((4 5 6 7)); }
);
)~";

const std::string reinsertU = R"~(
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0.2 0 0);
boundaryField
{
    left                { type fixedValue; value uniform (0.2 0 0); }
    right               { type zeroGradient; }
    "(walls|bottom|top)" { type slip; }
}
)~";

const std::string reinsertP = R"~(
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    left                { type zeroGradient; }
    right               { type fixedValue; value uniform 0; }
    "(walls|bottom|top)" { type zeroGradient; }
}
)~";

//- The placed case: the particles' properties, and 50 particles placed
const std::string placedDefaults = R"~(initialParticles
{
    density 5000; chargeDensity 1; gamma 1e-6; species 1;
}
)~";

const std::string placeDict = R"~(
nParticles 50; seed 3; radius { type constant; value 0.02; }
velocity (0.01 0 0); periodic (true false false); output cloud;
)~";

//- A field file for the volField type (box case)
const std::string B0File = R"~(FoamFile
{ version 2.0; format ascii; class volVectorField; object B0; }
dimensions      [1 0 -2 0 0 -1 0];
internalField   uniform (0 0 1);
boundaryField
{
    "(left|right)"  { type cyclic; }
    walls           { type zeroGradient; }
}
)~";


// * * * * * * * * * * * * * * * * Helpers  * * * * * * * * * * * * * * * * //

//- Replace the one occurrence of from by to in the file; false if from
//  does not occur exactly once. An empty from writes the file whole.
bool replaceInFile
(
    const Foam::fileName& path,
    const std::string& from,
    const std::string& to
)
{
    std::string text = from.empty() ? "" : fileText(path);
    if (!from.empty())
    {
        const std::size_t at = text.find(from);
        if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
        {
            return false;
        }
        text.replace(at, from.size(), to);
    }
    else
    {
        text = to;
    }
    std::ofstream os(path.c_str());
    os  << text;
    return bool(os);
}


//- Every file under dir: its modification time and contents
typedef std::map<std::string, std::pair<double, std::string>> snapshot;

void addFiles(const Foam::fileName& dir, const std::string& rel, snapshot& s)
{
    for (const Foam::fileName& f : Foam::readDir(dir, Foam::fileName::FILE, false))
    {
        s[rel + f] = {Foam::highResLastModified(dir/f), fileText(dir/f)};
    }
    for
    (
        const Foam::fileName& d
      : Foam::readDir(dir, Foam::fileName::DIRECTORY, false)
    )
    {
        s[rel + d + "/"] = {0, ""};
        addFiles(dir/d, rel + d + "/", s);
    }
}

snapshot takeSnapshot(const Foam::fileName& dir)
{
    snapshot s;
    addFiles(dir, "", s);
    return s;
}

//- What differs between two snapshots, one line per file
std::string changes(const snapshot& before, const snapshot& after)
{
    std::string out;
    for (const auto& f : after)
    {
        const auto b = before.find(f.first);
        if (b == before.end())
        {
            out += "  written: " + f.first + "\n";
        }
        else if (b->second != f.second)
        {
            out += "  changed: " + f.first + "\n";
        }
    }
    for (const auto& f : before)
    {
        if (!after.count(f.first))
        {
            out += "  removed: " + f.first + "\n";
        }
    }
    return out;
}


//- The valid case of the given name, made and meshed once
Foam::fileName baseCase(const std::string& base)
{
    static std::map<std::string, Foam::fileName> made;
    if (made.count(base))
    {
        return made[base];
    }
    std::map<std::string, std::pair<std::string, std::string>> files;
    std::string cloud = cloudBody;
    const bool reinsert = base == "reinsert";
    cloud.replace
    (
        cloud.find("PATCHES"), 7, reinsert ? reinsertPatches : boxPatches
    );
    files["constant/emCloudProperties"] = {"dictionary", cloud};
    if (reinsert)
    {
        files["system/blockMeshDict"] = {"dictionary", reinsertMesh};
        files["0/U"] = {"volVectorField", reinsertU};
        files["0/p"] = {"volScalarField", reinsertP};
    }
    const bool placed = base == "placed";
    if (placed)
    {
        const std::size_t from = cloud.find("initialParticles");
        const std::size_t to = cloud.find("PATCHES") == std::string::npos
          ? cloud.find("patchInteraction") : cloud.find("PATCHES");
        cloud.replace(from, to - from, placedDefaults);
        files["constant/emCloudProperties"] = {"dictionary", cloud};
        files["system/emPlaceParticlesDict"] = {"dictionary", placeDict};
    }
    testCase tc("valid_" + base, files);
    const Foam::fileName dir = tc.dir();
    if (placed && runInCase(dir, "emPlaceParticles > log.place 2>&1") != 0)
    {
        throw std::runtime_error("emPlaceParticles failed in " + dir);
    }
    Foam::rm(dir/"log.place");
    {
        std::ofstream os((dir/"system/fvSolution").c_str(), std::ios::app);
        os  << staggeredBody;
    }
    if
    (
        !replaceInFile(dir/"system/controlDict", "endTime         1;",
            "endTime         0.05;\nlogInterval     1;")
    )
    {
        throw std::runtime_error("cannot edit the controlDict of " + dir);
    }
    // The log of blockMesh is the case's own: not a file the solver writes
    Foam::rm(dir/"log.test");
    made[base] = dir;
    return dir;
}


//- Copy the valid case to a new folder
Foam::fileName copyCase(const std::string& base, const std::string& name)
{
    const Foam::fileName dir = scratchRoot()/name;
    if (Foam::isDir(dir))
    {
        Foam::rmDir(dir);
    }
    if (!Foam::cp(baseCase(base), dir))
    {
        throw std::runtime_error("cannot copy the case to " + dir);
    }
    return dir;
}


//- Run the solver in dir, its output to log (outside the case); the status
int runSolver(const Foam::fileName& dir, const Foam::fileName& log)
{
    const std::string cmd =
        "cd '" + dir + "' && emParticleFoam > '" + log + "' 2>&1";
    return std::system(cmd.c_str());
}


// * * * * * * * * * * * * * * * * The table * * * * * * * * * * * * * * * * //

//- One text replacement in a file of the case (from "": write it whole)
struct edit
{
    std::string file;
    std::string from;
    std::string to;
};

//- One malformed input: its name, the valid case it edits, the edits and
//  the words its message must contain
struct malformedInput
{
    std::string name;
    std::string base;
    std::vector<edit> edits;
    std::vector<std::string> words;
};

std::ostream& operator<<(std::ostream& os, const malformedInput& in)
{
    return os << in.name;
}

const std::string cloud = "constant/emCloudProperties";
const std::string transport = "constant/transportProperties";
const std::string fvSolution = "system/fvSolution";
const std::string controlDict = "system/controlDict";

//- The folder of the placed cloud (and its files, by appending the name)
const std::string PC = "0/lagrangian/emCloud/";

//- n copies of text
std::string repeat(const std::string& text, const int n)
{
    std::string out;
    for (int i = 0; i < n; ++i)
    {
        out += text;
    }
    return out;
}

// The file names the messages give
const std::string CP = "emCloudProperties";
const std::string TP = "transportProperties";
const std::string FS = "fvSolution.staggered";
const std::string CD = "controlDict";

//- A row that edits one file of the box case
malformedInput box
(
    const std::string& name,
    const std::string& file,
    const std::string& from,
    const std::string& to,
    const std::vector<std::string>& words
)
{
    return {name, "box", {{file, from, to}}, words};
}

//- A row that edits one file of the placed case
malformedInput placed
(
    const std::string& name,
    const std::string& file,
    const std::string& from,
    const std::string& to,
    const std::vector<std::string>& words
)
{
    return {name, "placed", {{file, from, to}}, words};
}

//- A row that edits the patch interactions of the reinsert case
malformedInput reinsert
(
    const std::string& name,
    const std::string& from,
    const std::string& to,
    const std::vector<std::string>& words
)
{
    return {name, "reinsert", {{cloud, from, to}}, words};
}

const std::string walls = "walls { type rebound; e 0.9; }";
const std::string overlap = "model overlap; Kp 0.01; pp 2;";
const std::string linearB =
    "type linearGradient; value (0 0 1); origin (0 0 0);";
const std::string gradientB = "gradient (0 0 0  0 0 0  0 0 1);";
const std::string particle0 = "{ position (0.5 0.5 0.5); U (0 0 0); }";
const std::string left = "left    { type reinsert; neighbourPatch right; }";
const std::string right = "right   { type reinsert; neighbourPatch left; }";

const std::vector<malformedInput> malformedInputs
{
    // constant/emCloudProperties, the top level
    box("topLevelMisspelt", cloud, "trajectories        {",
        "trajectory          {", {CP, "'trajectory'", "trajectories"}),
    box("topLevelUnknown", cloud, "coupling        oneWay;",
        "coupling oneWay; gravity (0 0 -9.81);", {CP, "'gravity'", "motion"}),
    box("initialOverlapsUnknown", cloud, "coupling        oneWay;",
        "coupling oneWay; initialOverlaps maybe;",
        {CP, "'initialOverlaps'", "allow"}),
    box("motionMissing", cloud, "motion          dynamic;", "",
        {CP, "motion"}),
    box("motionUnknown", cloud, "motion          dynamic;",
        "motion swimming;", {CP, "motion", "swimming", "tracer", "ballistic"}),
    box("couplingUnknown", cloud, "coupling        oneWay;",
        "coupling threeWay;", {CP, "coupling", "threeWay", "twoWay"}),
    {"twoWayPrescribedFlow", "box",
        {{cloud, "coupling        oneWay;", "coupling twoWay;"},
         {transport, "rho     1000;", "rho 1000; flow prescribed;"}},
        {CP, "twoWay", "prescribed"}},

    // integration
    box("integrationMisspelt", cloud, "subSteps 2;", "subStep 2;",
        {CP + ".integration", "'subStep'", "subSteps"}),
    box("integrationMissing", cloud,
        "integration     { phi 0.5; tolerance 1e-10; maxIterations 20; subSteps 2; }",
        "", {CP, "integration"}),
    box("phiAboveOne", cloud, "phi 0.5;", "phi 1.5;",
        {CP + ".integration", "'phi'", "[0, 1]"}),
    box("integrationSchemeUnknown", cloud, "phi 0.5;",
        "scheme implicit; phi 0.5;",
        {CP + ".integration", "'scheme'", "'implicit'", "phi exponential"}),
    box("phiGivenToExponential", cloud, "phi 0.5;",
        "scheme exponential; phi 0.5;",
        {CP + ".integration", "'phi'", "scheme tolerance"}),
    box("integrationToleranceTooLarge", cloud, "tolerance 1e-10;",
        "tolerance 0.5;", {CP + ".integration", "'tolerance'"}),
    box("maxIterationsZero", cloud, "maxIterations 20;", "maxIterations 0;",
        {CP + ".integration", "'maxIterations'"}),
    box("subStepsZero", cloud, "subSteps 2;", "subSteps 0;",
        {CP + ".integration", "'subSteps'"}),
    // a count with a fractional part is refused, not truncated
    box("subStepsFraction", cloud, "subSteps 2;", "subSteps 2.5;",
        {CP + ".integration", "'subSteps'", "2.5", "whole numbers"}),
    box("maxIterationsFraction", cloud, "maxIterations 20;",
        "maxIterations 20.5;",
        {CP + ".integration", "'maxIterations'", "whole numbers"}),

    // forces and each force's dictionary
    box("forceUnknown", cloud, "lorentz         {}", "buoyancy {}",
        {CP + ".forces", "buoyancy", "lorentz", "drag"}),
    box("forceNotDictionary", cloud, "lorentz         {}", "lorentz on;",
        {CP + ".forces", "'lorentz'", "not a dictionary"}),
    box("lorentzKey", cloud, "lorentz         {}", "lorentz { E 1; }",
        {CP + ".forces.lorentz", "'E'"}),
    box("magnetizationKey", cloud, "magnetization   {}",
        "magnetization { gamma 1; }",
        {CP + ".forces.magnetization", "'gamma'"}),
    box("dragChowKey", cloud, "law Chow;", "law Chow; Cd 0.3;",
        {CP + ".forces.drag", "'Cd'", "law"}),
    box("dragStokesKey", cloud, "law Chow;", "law Stokes; Re 1;",
        {CP + ".forces.drag", "'Re'"}),
    box("dragConstantKey", cloud, "law Chow;", "law constant; Cd 0.3; cd 1;",
        {CP + ".forces.drag", "'cd'", "Cd"}),
    box("dragConstantNoCd", cloud, "law Chow;", "law constant;",
        {CP + ".forces.drag", "Cd"}),
    box("dragNegativeCd", cloud, "law Chow;", "law constant; Cd -1;",
        {CP + ".forces.drag", "'Cd'"}),
    box("dragLawUnknown", cloud, "law Chow;", "law Newton;",
        {CP + ".forces.drag", "'law'", "Newton"}),

    // pairInteractions and its laws
    box("pairInteractionsKey", cloud, "skin            0.2;",
        "skins 0.2;", {CP + ".pairInteractions", "'skins'", "skin"}),
    box("skinTooLarge", cloud, "skin            0.2;", "skin 20;",
        {CP + ".pairInteractions", "'skin'", "[0, 10]"}),
    box("refreshIntervalNegative", cloud, "refreshInterval 0;",
        "refreshInterval -1;", {CP + ".pairInteractions", "'refreshInterval'"}),
    box("refreshIntervalFraction", cloud, "refreshInterval 0;",
        "refreshInterval 0.5;",
        {CP + ".pairInteractions", "'refreshInterval'", "whole numbers"}),
    box("contactMissing", cloud,
        "contact         { model overlap; Kp 0.01; pp 2; }", "",
        {CP + ".pairInteractions", "contact"}),
    box("contactModelUnknown", cloud, overlap, "model Coulomb;",
        {CP + ".pairInteractions.contact", "Coulomb", "Hertz",
         "springDashpot"}),
    box("overlapKey", cloud, overlap, "model overlap; Kp 0.01; pp 2; Estar 1;",
        {CP + ".pairInteractions.contact", "'Estar'", "Kp"}),
    box("overlapKpZero", cloud, overlap, "model overlap; Kp 0; pp 2;",
        {CP + ".pairInteractions.contact", "'Kp'", "> 0"}),
    box("overlapPpMissing", cloud, overlap, "model overlap; Kp 0.01;",
        {CP + ".pairInteractions.contact", "pp"}),
    box("HertzKey", cloud, overlap, "model Hertz; Estar 1e7; pp 2;",
        {CP + ".pairInteractions.contact", "'pp'", "Estar"}),
    box("HertzEstarZero", cloud, overlap, "model Hertz; Estar 0;",
        {CP + ".pairInteractions.contact", "'Estar'"}),
    box("springDashpotKey", cloud, overlap,
        "model springDashpot; kn 1e4; e 0.9; Kp 1;",
        {CP + ".pairInteractions.contact", "'Kp'", "kn"}),
    box("springDashpotRestitutionZero", cloud, overlap,
        "model springDashpot; kn 1e4; e 0;",
        {CP + ".pairInteractions.contact", "'e'"}),
    box("springDashpotKnMissing", cloud, overlap,
        "model springDashpot; e 0.9;",
        {CP + ".pairInteractions.contact", "kn"}),
    box("contactNoneKey", cloud, overlap, "model none; Kp 0.01;",
        {CP + ".pairInteractions.contact", "'Kp'", "model"}),
    box("frictionKey", cloud, "muD 0.2;", "muD 0.2; muK 0.1;",
        {CP + ".pairInteractions.friction", "'muK'", "muS"}),
    box("frictionMuDAboveMuS", cloud, "muD 0.2;", "muD 0.5;",
        {CP + ".pairInteractions.friction", "'muD'"}),
    box("frictionKfZero", cloud, "Kf 0.01;", "Kf 0;",
        {CP + ".pairInteractions.friction", "'Kf'"}),
    box("frictionModelUnknown", cloud, "Kf 0.01;", "model Coulomb; Kf 0.01;",
        {CP + ".pairInteractions.friction", "Coulomb", "tangentialSpring"}),
    box("tangentialSpringKey", cloud, "Kf 0.01; muS 0.3; muD 0.2;",
        "model tangentialSpring; kt 1e3; Kf 0.01; muS 0.3; muD 0.2;",
        {CP + ".pairInteractions.friction", "'Kf'", "kt"}),
    box("tangentialSpringKtZero", cloud, "Kf 0.01; muS 0.3; muD 0.2;",
        "model tangentialSpring; kt 0; muS 0.3; muD 0.2;",
        {CP + ".pairInteractions.friction", "'kt'", "> 0"}),
    box("tangentialSpringEtatNegative", cloud, "Kf 0.01; muS 0.3; muD 0.2;",
        "model tangentialSpring; kt 1e3; etat -1; muS 0.3; muD 0.2;",
        {CP + ".pairInteractions.friction", "'etat'"}),
    box("tangentialSpringMuDAboveMuS", cloud, "Kf 0.01; muS 0.3; muD 0.2;",
        "model tangentialSpring; kt 1e3; muS 0.3; muD 0.5;",
        {CP + ".pairInteractions.friction", "'muD'", "valid range is [0, 0."}),
    box("nearFieldKey", cloud, "cutoff 5e-3;", "cutoff 5e-3; range 1;",
        {CP + ".pairInteractions.nearField", "'range'", "cutoff"}),
    box("nearFieldBasisUnknown", cloud, "basis mass;", "basis colour;",
        {CP + ".pairInteractions.nearField", "colour", "mass"}),
    box("nearFieldBetaTooLarge", cloud, "beta1 2;", "beta1 200;",
        {CP + ".pairInteractions.nearField", "'beta1'", "[0, 100]"}),
    box("nearFieldCutoffZero", cloud, "cutoff 5e-3;", "cutoff 0;",
        {CP + ".pairInteractions.nearField", "'cutoff'"}),

    // electricField, magneticField: each type's keys
    box("fieldTypeUnknown", cloud, "type uniform;", "type rotating;",
        {CP + ".electricField", "rotating", "uniform", "dipole"}),
    box("uniformKey", cloud, "value constant (0 0 1);",
        "value constant (0 0 1); scale 2;", {CP + ".electricField", "'scale'"}),
    box("uniformValueMissing", cloud, "value constant (0 0 1);",
        "values constant (0 0 1);", {CP + ".electricField", "value"}),
    box("linearGradientKey", cloud, gradientB, gradientB + " grad 1;",
        {CP + ".magneticField", "'grad'", "gradient"}),
    box("linearGradientOriginMissing", cloud, linearB,
        "type linearGradient; value (0 0 1);", {CP + ".magneticField", "origin"}),
    box("dipoleKey", cloud, linearB + "\n    " + gradientB,
        "type dipole; moment (0 0 1); origin (1 0.5 5); strength 1;",
        {CP + ".magneticField", "'strength'", "moment"}),
    box("dipoleInsideMesh", cloud, linearB + "\n    " + gradientB,
        "type dipole; moment (0 0 1); origin (1 0.5 0.5);",
        {CP + ".magneticField", "'origin'", "inside the mesh"}),
    {"volFieldKey", "box",
        {{cloud, linearB + "\n    " + gradientB,
          "type volField; field B0; unit T;"},
         {"constant/B0", "", B0File}},
        {CP + ".magneticField", "'unit'", "field"}},
    box("volFieldFileMissing", cloud, linearB + "\n    " + gradientB,
        "type volField; field B1;", {"B1"}),
    {"volFieldInterpolationUnknown", "box",
        {{cloud, linearB + "\n    " + gradientB,
          "type volField; field B0; interpolation spline;"},
         {"constant/B0", "", B0File}},
        {CP + ".magneticField", "'interpolation'", "spline", "cellPoint"}},

    // fluidVelocity: the interpolation drag sees
    box("fluidVelocityInterpolationUnknown", cloud,
        "trajectories        { interval 1; }",
        "fluidVelocity { interpolation cubic; }\n"
        "trajectories        { interval 1; }",
        {CP + ".fluidVelocity", "'interpolation'", "cubic", "cellPoint"}),
    box("fluidVelocityKey", cloud, "trajectories        { interval 1; }",
        "fluidVelocity { interpolation cell; order 2; }\n"
        "trajectories        { interval 1; }",
        {CP + ".fluidVelocity", "'order'", "interpolation"}),

    // tracking: lazy or every move tracked
    box("trackingUnknown", cloud, "trajectories        { interval 1; }",
        "tracking sometimes;\n"
        "trajectories        { interval 1; }",
        {CP, "'tracking'", "sometimes", "lazy", "always"}),

    // initialParticles and each particle
    box("particleDefaultKey", cloud, "species 1;", "species 1; colour 2;",
        {CP + ".initialParticles", "'colour'", "radius"}),
    box("particleKey", cloud, particle0,
        "{ position (0.5 0.5 0.5); U (0 0 0); velocity (1 0 0); }",
        {CP + ".initialParticles/particles[0]", "'velocity'", "position"}),
    box("radiusHuge", cloud, "radius 1e-3;", "radius 1e200;",
        {CP + ".initialParticles/particles[0]", "'radius'", "bounding box"}),
    box("radiusLargerThanMesh", cloud, "radius 2e-3;", "radius 0.6;",
        {CP + ".initialParticles/particles[1]", "'radius'", "(0, 0.5"}),
    box("radiusNegative", cloud, "radius 1e-3;", "radius -1e-3;",
        {CP + ".initialParticles/particles[0]", "'radius'", "> 0"}),
    box("densityZero", cloud, "density 5000;", "density 0;",
        {CP + ".initialParticles/particles[0]", "'density'", "> 0"}),
    box("twoCharges", cloud, "chargeDensity 1;", "chargeDensity 1; charge 1;",
        {CP + ".initialParticles/particles[0]", "'charge'", "'chargeDensity'"}),
    box("noCharge", cloud, "chargeDensity 1;", "",
        {CP + ".initialParticles/particles[0]", "No charge", "specificCharge"}),
    box("speciesZero", cloud, "species 1;", "species 0;",
        {CP + ".initialParticles/particles[0]", "'species'", "1 and -1"}),
    box("gammaMissing", cloud, "gamma 1e-6;", "",
        {CP + ".initialParticles/particles[0]", "gamma"}),
    box("velocityMissing", cloud, particle0, "{ position (0.5 0.5 0.5); }",
        {CP + ".initialParticles/particles[0]", "U"}),
    box("positionOutsideMesh", cloud, particle0,
        "{ position (0.5 1.5 0.5); U (0 0 0); }",
        {CP + ".initialParticles", "position", "outside the mesh"}),
    box("particlesOverlap", cloud, particle0,
        "{ position (1.5015 0.5 0.5); U (0 0 0); }",
        {CP, "particles 0 and 1"}),
    box("particlesMissing", cloud, "particles\n", "particle\n",
        {CP + ".initialParticles", "'particle'"}),

    // the initial cloud of time 0 (emPlaceParticles, output cloud)
    placed("placedRadiusNegative", PC + "R", "50{0.02}",
        "50(-0.02" + repeat(" 0.02", 49) + ")",
        {PC + "R", "Particle 0 (id 0)", "R = -0.02", "(0, 0.5]"}),
    placed("placedRadiusLargerThanMesh", PC + "R", "50{0.02}",
        "50(0.02 0.6" + repeat(" 0.02", 48) + ")",
        {PC + "R", "Particle 1 (id 1)", "(0, 0.5]"}),
    placed("placedOverlap", PC + "R", "50{0.02}", "50{0.4}",
        {"overlapping pairs", "0/lagrangian/emCloud"}),
    placed("placedFieldShort", PC + "R", "50{0.02}", "49{0.02}",
        {PC + "R", "49 entries for 50 particles"}),
    placed("placedFieldLong", PC + "U", "50{(0.01 0 0)}", "51{(0.01 0 0)}",
        {PC + "U", "51 entries for 50 particles"}),
    placed("placedDensityZero", PC + "rho", "50{5000}", "50{0}",
        {PC + "rho", "rho = 0", "> 0"}),
    placed("placedSpeciesZero", PC + "c", "50{1}", "50{0}",
        {PC + "c", "1 or -1"}),
    placed("placedIdTwice", PC + "id", "\n(\n0\n1\n", "\n(\n0\n0\n",
        {PC + "id", "id 0", "unique"}),
    placed("placedCountNotMarker", "0/uniform/lagrangian/emCloud/cloudState",
        "nParticles      50;", "nParticles 51;",
        {"incomplete cloud", "50 particles", "51", "emPlaceParticles"}),
    placed("placedAndParticleList", cloud, "species 1;",
        "species 1; particles ( { position (1 0.5 0.5); U (0 0 0); } );",
        {CP + ".initialParticles", "'particles'", "initial cloud"}),

    // patchInteraction and each patch's dictionary
    box("patchMissing", cloud, walls, "", {CP + ".patchInteraction", "walls",
        "rebound"}),
    box("patchNamesNoPatch", cloud, walls, walls + " outlet { type escape; }",
        {CP + ".patchInteraction", "'outlet'", "no patch"}),
    box("patchNamesCyclicPatch", cloud, walls, walls + " left { type escape; }",
        {CP + ".patchInteraction", "'left'", "no patch", "OpenFOAM"}),
    box("patchNotDictionary", cloud, walls, "walls rebound;",
        {CP + ".patchInteraction", "'walls'", "not a dictionary"}),
    box("patchTypeUnknown", cloud, "type rebound; e 0.9;", "type bounce;",
        {CP + ".patchInteraction.walls", "bounce", "rebound", "reinsert"}),
    box("reboundKey", cloud, "e 0.9;", "e 0.9; mu 0.1;",
        {CP + ".patchInteraction.walls", "'mu'", "type"}),
    box("reboundRestitutionAboveOne", cloud, "e 0.9;", "e 1.5;",
        {CP + ".patchInteraction.walls", "'e'", "[0, 1]"}),
    // A contact wall: its keys, its law, its friction (wallInteraction.H)
    box("contactLawMissing", cloud, walls, "walls { type contact; }",
        {CP + ".patchInteraction.walls", "law"}),
    box("contactKey", cloud, walls,
        "walls { type contact; law { model Hertz; Estar 1e7; } e 0.9; }",
        {CP + ".patchInteraction.walls", "'e'", "law", "friction"}),
    box("contactLawUnknown", cloud, walls,
        "walls { type contact; law { model soft; } }",
        {CP + ".patchInteraction.walls.law", "soft", "Hertz",
         "springDashpot"}),
    box("contactLawKey", cloud, walls,
        "walls { type contact; law { model Hertz; Estar 1e7; Kp 1; } }",
        {CP + ".patchInteraction.walls.law", "'Kp'", "Estar"}),
    box("contactLawRestitution", cloud, walls,
        "walls { type contact; law { model springDashpot; kn 1e4; e 1.5; } }",
        {CP + ".patchInteraction.walls.law", "'e'"}),
    box("contactFrictionModel", cloud, walls,
        "walls { type contact; law { model Hertz; Estar 1e7; } friction {"
        " model tangentialSpring; kt 1; muS 0.3; muD 0.2; } }",
        {CP + ".patchInteraction.walls.friction", "tangentialSpring",
         "stickSlip"}),
    box("contactFrictionMuD", cloud, walls,
        "walls { type contact; law { model Hertz; Estar 1e7; } friction {"
        " Kf 0.01; muS 0.3; muD 0.5; } }",
        {CP + ".patchInteraction.walls.friction", "'muD'"}),
    {"contactBallistic", "box", {{cloud, "motion          dynamic;",
        "motion ballistic;"}, {cloud, walls, "walls { type contact;"
        " law { model Hertz; Estar 1e7; } }"}},
        {CP, "contact", "ballistic", "dynamic"}},
    {"contactWriteForces", "box", {{cloud, "coupling        oneWay;",
        "coupling oneWay; writeForces yes;"}, {cloud, walls,
        "walls { type contact; law { model Hertz; Estar 1e7; } }"}},
        {CP, "writeForces", "contact"}},
    box("stickAtUnknown", cloud, walls, "walls { type stick; at middle; }",
        {CP + ".patchInteraction.walls", "'at'", "middle", "surface"}),
    box("escapeKey", cloud, "type rebound;", "type escape;",
        {CP + ".patchInteraction.walls", "'e'"}),
    box("stickKey", cloud, "type rebound;", "type stick;",
        {CP + ".patchInteraction.walls", "'e'"}),
    reinsert("reinsertOneWay", right, "right { type escape; }",
        {CP + ".patchInteraction", "neighbourPatch", "both ways"}),
    reinsert("reinsertNeighbourNotPlanar", "neighbourPatch right;",
        "neighbourPatch walls;", {CP + ".patchInteraction.left",
        "neighbourPatch", "'walls'", "not planar"}),
    reinsert("reinsertNeighbourNotOpposite", "neighbourPatch right;",
        "neighbourPatch bottom;", {CP + ".patchInteraction.left",
        "neighbourPatch", "'bottom'", "parallel and opposite"}),
    reinsert("reinsertNeighbourUnknown", "neighbourPatch right;",
        "neighbourPatch outlet;", {CP + ".patchInteraction.left",
        "neighbourPatch", "'outlet'"}),
    reinsert("reinsertNeighbourItself", "neighbourPatch right;",
        "neighbourPatch left;", {CP + ".patchInteraction.left",
        "neighbourPatch", "another patch"}),
    reinsert("reinsertNeighbourMissing", left, "left { type reinsert; }",
        {CP + ".patchInteraction.left", "neighbourPatch"}),
    reinsert("reinsertKey", left,
        "left { type reinsert; neighbourPatch right; e 1; }",
        {CP + ".patchInteraction.left", "'e'", "neighbourPatch"}),
    reinsert("reinsertRegexNamesNoPatch", "\"(walls|bottom|top)\"",
        "\"(walls|bottom|top|inlet.*)\" { type escape; } \"(walls|bottom|top)\"",
        {CP + ".patchInteraction", "no patch"}),

    // trajectories, parityRatio
    box("trajectoriesKey", cloud, "interval 1;", "interval 1; format csv;",
        {CP + ".trajectories", "'format'", "interval"}),
    box("trajectoriesIntervalZero", cloud, "interval 1;", "interval 0;",
        {CP + ".trajectories", "'interval'"}),
    box("trajectoriesIntervalFraction", cloud, "interval 1;",
        "interval 2.5;",
        {CP + ".trajectories", "'interval'", "2.5", "whole numbers"}),
    box("depositionIntervalFraction", cloud, "interval 1;",
        "interval 1; }\ndeposition { interval 2.5;",
        {CP + ".deposition", "'interval'", "2.5", "whole numbers"}),
    box("parityRatioKey", cloud, "coupling        oneWay;",
        "coupling oneWay; parityRatio { velocity 1; }",
        {CP + ".parityRatio", "'velocity'"}),

    // constant/transportProperties
    box("transportKey", transport, "rho     1000;", "rho 1000; mu 1e-3;",
        {TP, "'mu'", "nu"}),
    box("transportNuZero", transport, "nu      1e-2;", "nu 0;", {TP, "'nu'"}),
    box("transportRhoMissing", transport, "rho     1000;", "", {TP, "rho"}),
    box("transportFlowUnknown", transport, "rho     1000;",
        "rho 1000; flow frozen;", {TP, "flow", "frozen", "prescribed"}),

    // system/fvSolution: staggered
    box("staggeredKey", fvSolution, "Kd 10;", "Kd 10; K 5;",
        {FS, "'K'", "Kd"}),
    box("staggeredMisspelt", fvSolution, "maxGrowth 2;", "maxgrowth 2;",
        {FS, "'maxgrowth'", "maxGrowth"}),
    box("staggeredToleranceOne", fvSolution, "tolerance 1e-3;",
        "tolerance 1;", {FS, "'tolerance'"}),
    box("staggeredKdOne", fvSolution, "Kd 10;", "Kd 1;",
        {FS, "'Kd'", "[2, 1000]"}),
    box("staggeredKdFraction", fvSolution, "Kd 10;", "Kd 10.5;",
        {FS, "'Kd'", "whole numbers"}),
    box("staggeredPZero", fvSolution, "p 2;", "p 0;", {FS, "'p'"}),
    box("staggeredWfNegative", fvSolution, "wf 1;", "wf -1;", {FS, "'wf'"}),
    box("staggeredWeightsZero", fvSolution, "wf 1; wp 1;", "wf 0; wp 0;",
        {FS, "wf", "wp"}),
    box("staggeredMaxDeltaTZero", fvSolution, "maxDeltaT 0.05;",
        "maxDeltaT 0;", {FS, "'maxDeltaT'"}),
    box("staggeredMinAboveMax", fvSolution, "minDeltaT 1e-9;",
        "minDeltaT 1;", {FS, "'minDeltaT'"}),
    box("staggeredMaxGrowthBelowOne", fvSolution, "maxGrowth 2;",
        "maxGrowth 0.5;", {FS, "'maxGrowth'"}),
    box("staggeredMinShrinkZero", fvSolution, "minShrink 0.2;",
        "minShrink 0;", {FS, "'minShrink'"}),
    box("staggeredRestartRatioOne", fvSolution, "maxRestartRatio 0.9;",
        "maxRestartRatio 1;", {FS, "'maxRestartRatio'"}),
    box("staggeredInexactFactorZero", fvSolution, "maxRestartRatio 0.9;",
        "maxRestartRatio 0.9; inexactInnerSolves yes; inexactFactor 0;",
        {FS, "'inexactFactor'"}),
    box("staggeredInexactNotSwitch", fvSolution, "maxRestartRatio 0.9;",
        "maxRestartRatio 0.9; inexactInnerSolves maybe;",
        {FS, "'inexactInnerSolves'"}),
    box("staggeredDtLadderNegative", fvSolution, "maxRestartRatio 0.9;",
        "maxRestartRatio 0.9; dtLadder -1;", {FS, "'dtLadder'", "[0, 1024]"}),
    box("staggeredDtLadderFraction", fvSolution, "maxRestartRatio 0.9;",
        "maxRestartRatio 0.9; dtLadder 8.5;", {FS, "dtLadder", "whole"}),

    // system/controlDict
    box("deltaTZero", controlDict, "deltaT          0.05;", "deltaT 0;",
        {CD, "'deltaT'", "> 0"}),
    box("deltaTNegative", controlDict, "deltaT          0.05;", "deltaT -1;",
        {CD, "'deltaT'", "> 0"}),
    box("logIntervalZero", controlDict, "logInterval     1;",
        "logInterval 0;", {CD, "'logInterval'"}),
    box("logIntervalFraction", controlDict, "logInterval     1;",
        "logInterval 1.5;", {CD, "'logInterval'", "whole numbers"}),
};


// * * * * * * * * * * * * * * * * The tests * * * * * * * * * * * * * * * * //

class malformedInputTest
:
    public testing::TestWithParam<malformedInput>
{};

} // End anonymous namespace


// The valid cases run (so each row's error is its edit's), and a run that
// is not refused writes files (so the snapshot would see them)
TEST(malformedInputs, validCasesRun)
{
    for (const std::string base : {"box", "reinsert", "placed"})
    {
        const Foam::fileName dir = copyCase(base, "run_" + base);
        const snapshot before = takeSnapshot(dir);
        const Foam::fileName log = dir + ".log";
        EXPECT_EQ(runSolver(dir, log), 0) << base << ":\n" << fileText(log);
        const std::string written = changes(before, takeSnapshot(dir));
        EXPECT_NE(written.find("postProcessing/emCloud/0/trajectories.dat"),
            std::string::npos) << base << ":\n" << written;
        EXPECT_NE(written.find("timeSeries.dat"), std::string::npos)
            << base << ":\n" << written;
    }
}


// The table holds at least 60 rows, each name once
TEST(malformedInputs, tableSize)
{
    EXPECT_GE(malformedInputs.size(), 60u);
    std::set<std::string> names;
    for (const malformedInput& in : malformedInputs)
    {
        EXPECT_TRUE(names.insert(in.name).second) << in.name;
    }
}


TEST_P(malformedInputTest, refusedBeforeAnythingIsWritten)
{
    const malformedInput& in = GetParam();
    const Foam::fileName dir = copyCase(in.base, "malformed_" + in.name);
    for (const edit& e : in.edits)
    {
        ASSERT_TRUE(replaceInFile(dir/e.file, e.from, e.to))
            << "'" << e.from << "' is not in " << e.file << " once";
    }
    const snapshot before = takeSnapshot(dir);
    const Foam::fileName log = dir + ".log";

    const int status = runSolver(dir, log);

    const std::string text = fileText(log);
    const std::size_t fatal = text.find("FOAM FATAL");
    // A fatal error exits with status 1; a signal (a floating-point
    // exception, a segmentation fault) makes the shell's status 128 + n
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1)
        << "exit status " << status << ":\n" << text;
    ASSERT_NE(fatal, std::string::npos) << "no fatal error:\n" << text;
    EXPECT_EQ(text.find("sigFpe::sigHandler"), std::string::npos) << text;
    const std::string message = text.substr(fatal);
    for (const std::string& word : in.words)
    {
        EXPECT_NE(message.find(word), std::string::npos)
            << "the message does not name '" << word << "':\n" << message;
    }
    EXPECT_EQ(changes(before, takeSnapshot(dir)), "")
        << "files written by a refused run";
}


INSTANTIATE_TEST_SUITE_P
(
    malformedInputs,
    malformedInputTest,
    testing::ValuesIn(malformedInputs),
    [](const testing::TestParamInfo<malformedInput>& info)
    {
        return info.param.name;
    }
);


// ************************************************************************* //
