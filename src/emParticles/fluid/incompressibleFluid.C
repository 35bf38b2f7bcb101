/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "incompressibleFluid.H"
#include "checkedRead.H"
#include "IOdictionary.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "adjustPhi.H"
#include "findRefCell.H"
#include "fvOptions.H"
#include "syncTools.H"
#include "processorPolyPatch.H"
#include "cyclicPolyPatch.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- constant/transportProperties, registered on the mesh (read once,
    //  owned by the registry) as OpenFOAM's solvers keep it: the forces
    //  function object looks its nu up there
    static const IOdictionary& transportProperties(const fvMesh& mesh)
    {
        const word name("transportProperties");
        if (!mesh.foundObject<IOdictionary>(name))
        {
            regIOobject::store
            (
                new IOdictionary
                (
                    IOobject
                    (
                        name,
                        mesh.time().constant(),
                        mesh,
                        IOobject::MUST_READ,
                        IOobject::NO_WRITE
                    )
                )
            );
        }
        return mesh.lookupObject<IOdictionary>(name);
    }

    //- The transportProperties, every key checked
    static const dictionary& checkedTransport(const dictionary& dict)
    {
        checkKeys(dict, {"nu", "rho", "flow"});
        return dict;
    }

    static IOobject fieldIO
    (
        const fvMesh& mesh,
        const word& name,
        const bool optional = false
    )
    {
        return IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            optional ? IOobject::READ_IF_PRESENT : IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        );
    }
}


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::incompressibleFluid::flowType>
Foam::incompressibleFluid::flowTypeNames
({
    { flowType::solved, "solved" },
    { flowType::prescribed, "prescribed" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::incompressibleFluid::incompressibleFluid(fvMesh& mesh)
:
    mesh_(mesh),
    flow_
    (
        flowTypeNames.getOrDefault
        (
            "flow",
            checkedTransport(transportProperties(mesh)),
            flowType::solved
        )
    ),
    piso_(mesh),
    nu_("nu", dimViscosity, readPositive(transportProperties(mesh), "nu")),
    rho_(readPositive(transportProperties(mesh), "rho")),
    p_
    (
        fieldIO(mesh, "p", true),
        mesh,
        dimensionedScalar(sqr(dimVelocity), Zero)
    ),
    U_(fieldIO(mesh, "U"), mesh),
    phi_
    (
        IOobject
        (
            "phi",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        fvc::flux(U_)
    ),
    particleForce_
    (
        IOobject
        (
            "particleForce",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    pRefCell_(0),
    pRefValue_(0),
    pStart_(IOobject("pStart", mesh.time().timeName(), mesh), p_),
    forceStart_(),
    Uprev_(U_.primitiveField()),
    forceSolved_(),
    solvedThisStep_(false),
    solvedInexactly_(false),
    rAU_(),
    offDiagonal_(GREAT),
    projection_(GREAT),
    iterateChange2_(0)
{
    if (flow_ == flowType::solved)
    {
        if (!fieldIO(mesh, "p").typeHeaderOk<volScalarField>(true))
        {
            FatalErrorInFunction
                << "Missing pressure field " << p_.objectPath() << nl
                << "    (flow 'solved' needs it; set 'flow prescribed;' in "
                << "constant/transportProperties to move particles in a "
                << "given U)" << exit(FatalError);
        }
        setRefCell(p_, piso_.dict(), pRefCell_, pRefValue_);
        mesh_.setFluxRequired(p_.name());

        // fvOptions read now: a bad entry stops the run before any output
        (void)fv::options::New(mesh_);
    }
    Info<< "Fluid: " << flowTypeNames[flow_] << " flow, nu " << nu_.value()
        << " m^2/s, rho " << rho_ << " kg/m^3" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::incompressibleFluid::CourantNumber() const
{
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi_))().primitiveField()
    );
    const scalar Co =
        0.5*gMax(sumPhi/mesh_.V().field())*mesh_.time().deltaTValue();
    return Co;
}


Foam::dictionary Foam::incompressibleFluid::pressureSolver
(
    const bool final,
    const scalar relTol
) const
{
    dictionary controls(mesh_.solver(p_.select(final)));
    if (relTol > 0)
    {
        controls.set
        (
            "relTol",
            max(controls.getOrDefault<scalar>("relTol", 0), relTol)
        );
    }
    return controls;
}


void Foam::incompressibleFluid::solve(const scalar relTol)
{
    if (flow_ == flowType::prescribed)
    {
        U_.correctBoundaryConditions();
        return;
    }

    // OpenFOAM's finite-volume sources and constraints (constant/ or
    // system/fvOptions, e.g. meanVelocityForce), as pimpleFoam applies them
    fv::options& fvOptions = fv::options::New(mesh_);

    fvVectorMatrix UEqn
    (
        fvm::ddt(U_)
      + fvm::div(phi_, U_)
      - fvm::laplacian(nu_, U_)
     ==
        particleForce_
      + fvOptions(U_)
    );
    fvOptions.constrain(UEqn);

    boundOperator(UEqn);
    if (piso_.momentumPredictor())
    {
        Foam::solve(UEqn == -fvc::grad(p_));
        fvOptions.correct(U_);
    }

    while (piso_.correct())
    {
        const volScalarField rAU(1.0/UEqn.A());
        volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U_, p_));
        surfaceScalarField phiHbyA
        (
            "phiHbyA",
            fvc::flux(HbyA) + fvc::interpolate(rAU)*fvc::ddtCorr(U_, phi_)
        );
        adjustPhi(phiHbyA, U_, p_);
        constrainPressure(p_, U_, phiHbyA, rAU);

        while (piso_.correctNonOrthogonal())
        {
            fvScalarMatrix pEqn
            (
                fvm::laplacian(rAU, p_) == fvc::div(phiHbyA)
            );
            pEqn.setReference(pRefCell_, pRefValue_);
            pEqn.solve(pressureSolver(piso_.finalInnerIter(), relTol));

            if (piso_.finalNonOrthogonalIter())
            {
                phi_ = phiHbyA - pEqn.flux();
            }
        }

        U_ = HbyA - rAU*fvc::grad(p_);
        U_.correctBoundaryConditions();
        fvOptions.correct(U_);
    }
}


Foam::scalarField Foam::incompressibleFluid::neighbourColumnTerms
(
    const fvVectorMatrix& UEqn,
    const scalarField& d
) const
{
    // Each coupled face's |N_(c' c)|/d_c' seen from the other side: the
    // other side's coefficient of this cell over its own diagonal, swapped
    // across processor and cyclic faces; -1 where no swap reaches (a
    // patch coupled otherwise, e.g. cyclicAMI)
    const label nInternal = mesh_.nInternalFaces();
    scalarField terms(mesh_.nFaces() - nInternal, -1);
    forAll(mesh_.boundary(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (!isA<processorPolyPatch>(pp) && !isA<cyclicPolyPatch>(pp))
        {
            continue;
        }
        const labelUList& cells = mesh_.boundary()[patchi].faceCells();
        const vectorField& bc = UEqn.boundaryCoeffs()[patchi];
        forAll(cells, i)
        {
            terms[pp.start() - nInternal + i] =
                cmptMax(cmptMag(bc[i]))/d[cells[i]];
        }
    }
    syncTools::swapBoundaryFaceList(mesh_, terms);
    return terms;
}


void Foam::incompressibleFluid::boundOperator(const fvVectorMatrix& UEqn)
{
    // T = D^-1 N, D the diagonal A V and N the off-diagonal coefficients
    // of the momentum matrix (those of the cells of coupled patches
    // included): ||T||_2 <= sqrt(||T||_1 ||T||_inf), the largest column
    // and row sums of |T| (doc/numerics.md Sec. 13)
    const tmp<volScalarField> tA(UEqn.A());
    volScalarField D(tA());
    D.primitiveFieldRef() *= mesh_.V().field();
    D.correctBoundaryConditions();
    const scalarField& d = D.primitiveField();
    scalarField rowSum(d.size(), Zero);
    scalarField columnSum(d.size(), Zero);
    const labelUList& own = UEqn.lduAddr().lowerAddr();
    const labelUList& nei = UEqn.lduAddr().upperAddr();
    const scalarField& upper = UEqn.upper();
    const scalarField& lower = UEqn.lower();
    forAll(own, facei)
    {
        const label o = own[facei], n = nei[facei];
        rowSum[o] += mag(upper[facei]);
        rowSum[n] += mag(lower[facei]);
        columnSum[n] += mag(upper[facei])/d[o];
        columnSum[o] += mag(lower[facei])/d[n];
    }
    const scalarField fromNeighbour(neighbourColumnTerms(UEqn, d));
    forAll(mesh_.boundary(), patchi)
    {
        const labelUList& cells = mesh_.boundary()[patchi].faceCells();
        const vectorField& ic = UEqn.internalCoeffs()[patchi];
        const vectorField& bc = UEqn.boundaryCoeffs()[patchi];
        const bool coupled = mesh_.boundary()[patchi].coupled();
        const scalarField dNeighbour
        (
            coupled
          ? D.boundaryField()[patchi].patchNeighbourField()()
          : scalarField(cells.size(), GREAT)
        );
        const scalarField& phi = phi_.boundaryField()[patchi];
        const label start =
            mesh_.boundaryMesh()[patchi].start() - mesh_.nInternalFaces();
        forAll(cells, i)
        {
            const label c = cells[i];
            // H() takes the part of a boundary's diagonal coefficient that
            // differs between components as an off-diagonal one
            const scalar anisotropic =
                cmptMax(cmptMag(ic[i] - vector::one*cmptAv(ic[i])));
            rowSum[c] += anisotropic;
            columnSum[c] += anisotropic/d[c];
            if (!coupled)
            {
                continue;
            }
            rowSum[c] += cmptMax(cmptMag(bc[i]));
            const scalar swapped = fromNeighbour[start + i];
            // The other side's coefficient of this cell as it is (the
            // same sums as an interior face's, serial or parallel), or,
            // where no swap reaches, bounded by this side's plus the
            // face flux (a convection scheme's upper - lower = phi)
            columnSum[c] +=
                swapped < 0
              ? (cmptMax(cmptMag(bc[i])) + mag(phi[i]))/dNeighbour[i]
              : swapped;
        }
    }
    offDiagonal_ = Foam::sqrt(gMax(rowSum/d)*gMax(columnSum));
    rAU_ = 1/tA().primitiveField();
    projection_ = Foam::sqrt(gMax(rAU_)/gMin(rAU_));
}


Foam::scalar Foam::incompressibleFluid::changeBound() const
{
    if (!solvedThisStep_ || flow_ == flowType::prescribed)
    {
        return GREAT;
    }
    // The change of HbyA the particle force makes, ||rAU dF||_2, and of
    // the start of the correctors (the momentum predictor, else U^K)
    const vectorField& F = particleForce_.primitiveField();
    scalar eF = 0;
    forAll(F, celli)
    {
        eF += sqr(rAU_[celli])*magSqr(F[celli] - forceSolved_[celli]);
    }
    eF = Foam::sqrt(returnReduce(eF, sumOp<scalar>()));
    const scalar rho = offDiagonal_, kappa = projection_;
    scalar e = iterateChange2_;
    if (piso_.momentumPredictor())
    {
        if (!(rho < 1))
        {
            return GREAT;
        }
        e = eF/(1 - rho);
    }
    // Each corrector: HbyA = rAU (b - N U), then the projection
    for (label corr = 0; corr < piso_.nCorrPISO(); ++corr)
    {
        e = kappa*(eF + rho*e);
    }
    return e;
}


void Foam::incompressibleFluid::beginStep()
{
    pStart_ == p_;
    forceStart_ = particleForce_.primitiveField();
    Uprev_ = U_.oldTime().primitiveField();
    solvedThisStep_ = false;
}


void Foam::incompressibleFluid::restoreStepStart()
{
    U_ == U_.oldTime();
    phi_ == phi_.oldTime();
    p_ == pStart_;
    particleForce_.primitiveFieldRef() = forceStart_;
    particleForce_.correctBoundaryConditions();
    Uprev_ = U_.primitiveField();
    solvedThisStep_ = false;
}


bool Foam::incompressibleFluid::solveIterate(const scalar relTol)
{
    // solve() is collective: skip it only when the force is unchanged on
    // every rank (a rank without particles sees no change of its own) and
    // the last solve was to the case's tolerances (the same on all ranks)
    const bool unchanged =
        solvedThisStep_ && !solvedInexactly_
     && particleForce_.primitiveField() == forceSolved_;
    if (returnReduce(unchanged, andOp<bool>()))
    {
        return false;
    }
    solve(relTol);
    solvedInexactly_ = relTol > 0;
    forceSolved_ = particleForce_.primitiveField();
    solvedThisStep_ = true;
    return true;
}


std::pair<Foam::scalar, Foam::scalar>
Foam::incompressibleFluid::iterateChange()
{
    // One pass and one reduction (the sums of |U - U_prev|, |U| and
    // |U - U_prev|^2 over the cells, in cell order as gSum(mag(...))
    // forms them, without its temporary fields); then U_prev = U in place
    const vectorField& U = U_.primitiveField();
    Vector<scalar> sums(0, 0, 0);
    forAll(U, celli)
    {
        const vector dU(U[celli] - Uprev_[celli]);
        sums.x() += mag(dU);
        sums.y() += mag(U[celli]);
        sums.z() += magSqr(dU);
        Uprev_[celli] = U[celli];
    }
    reduce(sums, sumOp<Vector<scalar>>());
    iterateChange2_ = Foam::sqrt(sums.z());
    return {sums.x(), sums.y()};
}


Foam::vector Foam::incompressibleFluid::volumeIntegralU() const
{
    // The sum gSum(V*U) forms, in cell order, without its temporary field
    // (these are taken at every step for the time series)
    const scalarField& V = mesh_.V().field();
    const vectorField& U = U_.primitiveField();
    vector sum(Zero);
    forAll(U, celli)
    {
        sum += V[celli]*U[celli];
    }
    return returnReduce(sum, sumOp<vector>());
}


Foam::vector Foam::incompressibleFluid::momentum() const
{
    return rho_*volumeIntegralU();
}


Foam::vector Foam::incompressibleFluid::meanU() const
{
    return volumeIntegralU()/gSum(mesh_.V().field());
}


// ************************************************************************* //
