/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "emParticle.H"
#include "IOstreams.H"
#include "IOField.H"
#include "Cloud.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// U_, Ustep_ and the six scalars are laid out without padding
const std::size_t Foam::emParticle::sizeofFields
(
    2*sizeof(vector) + 6*sizeof(scalar)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::emParticle::emParticle
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    U_(Zero),
    Ustep_(Zero),
    R_(0),
    rho_(0),
    Q_(0),
    gamma_(0),
    c_(0),
    beta_(0),
    id_(-1),
    r_(Zero),
    state_(trackState::stale),
    clearance_{0, 0, 0}
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> U_ >> Ustep_ >> R_ >> rho_ >> Q_ >> gamma_ >> c_ >> beta_
                >> id_;
        }
        else
        {
            is.read(reinterpret_cast<char*>(&U_), sizeofFields);
            is  >> id_;
        }
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace Foam
{
    // Read one written per-particle field, or fail naming it
    template<class Type>
    static tmp<IOField<Type>> readCloudField
    (
        Cloud<emParticle>& c,
        const word& name,
        const bool valid
    )
    {
        tmp<IOField<Type>> tf
        (
            new IOField<Type>(c.fieldIOobject(name, IOobject::MUST_READ), valid)
        );
        if (valid && tf().size() != c.size())
        {
            FatalErrorInFunction
                << "The per-particle field " << tf().objectPath() << " has "
                << tf().size() << " entries for " << c.size()
                << " particles (positions): the cloud of time "
                << c.db().time().timeName() << " is incomplete or was"
                << " edited; remove that time and restart from the one"
                << " before (at the start time: run emPlaceParticles again)"
                << exit(FatalError);
        }
        return tf;
    }
}


void Foam::emParticle::readFields
(
    Cloud<emParticle>& c,
    const scalar betaDefault
)
{
    const bool valid = c.size();

    // OpenFOAM's origProcId and origId: a cloud written by another tool
    // may have none; its particles keep the ones they were read with
    IOobject origIO(c.fieldIOobject("origProcId", IOobject::MUST_READ));
    if (!valid || origIO.typeHeaderOk<IOField<label>>(true))
    {
        particle::readFields(c);
    }

    const tmp<IOField<vector>> U(readCloudField<vector>(c, "U", valid));
    const tmp<IOField<scalar>> R(readCloudField<scalar>(c, "R", valid));
    const tmp<IOField<scalar>> rho(readCloudField<scalar>(c, "rho", valid));
    const tmp<IOField<scalar>> Q(readCloudField<scalar>(c, "Q", valid));
    const tmp<IOField<scalar>> gamma(readCloudField<scalar>(c, "gamma", valid));
    const tmp<IOField<scalar>> cs(readCloudField<scalar>(c, "c", valid));

    // beta: a cloud written before the field existed has none
    IOobject betaIO(c.fieldIOobject("beta", IOobject::MUST_READ));
    const bool withBeta =
        returnReduce
        (
            valid && betaIO.typeHeaderOk<IOField<scalar>>(true), orOp<bool>()
        );
    scalarField beta(c.size(), betaDefault);
    if (withBeta)
    {
        beta = readCloudField<scalar>(c, "beta", valid)();
    }
    const tmp<IOField<label>> id(readCloudField<label>(c, "id", valid));

    label i = 0;
    for (emParticle& p : c)
    {
        p.U_ = U()[i];
        p.Ustep_ = U()[i];
        p.R_ = R()[i];
        p.rho_ = rho()[i];
        p.Q_ = Q()[i];
        p.gamma_ = gamma()[i];
        p.c_ = cs()[i];
        p.beta_ = beta[i];
        p.id_ = id()[i];
        p.r_ = p.position();
        p.state_ = trackState::inSync;
        p.forgetClearance();
        ++i;
    }
}


namespace Foam
{
    // One per-particle field: filled, written and freed before the next,
    // so that a write holds one field's memory at a time (at 10^6
    // particles 24 MB, not the 76 MB of all eight), where the step's own
    // arrays are still held
    template<class Type, class Get>
    static void writeCloudField
    (
        const Cloud<emParticle>& c,
        const word& name,
        const Get& get
    )
    {
        IOField<Type> f(c.fieldIOobject(name, IOobject::NO_READ), c.size());
        label i = 0;
        for (const emParticle& p : c)
        {
            f[i++] = get(p);
        }
        f.write(c.size() > 0);
    }
}


void Foam::emParticle::writeFields(const Cloud<emParticle>& c)
{
    particle::writeFields(c);

    typedef const emParticle& P;
    writeCloudField<vector>(c, "U", [](P p) { return p.U_; });
    writeCloudField<scalar>(c, "R", [](P p) { return p.R_; });
    writeCloudField<scalar>(c, "rho", [](P p) { return p.rho_; });
    writeCloudField<scalar>(c, "Q", [](P p) { return p.Q_; });
    writeCloudField<scalar>(c, "gamma", [](P p) { return p.gamma_; });
    writeCloudField<scalar>(c, "c", [](P p) { return p.c_; });
    writeCloudField<scalar>(c, "beta", [](P p) { return p.beta_; });
    writeCloudField<label>(c, "id", [](P p) { return p.id_; });
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const emParticle& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.U_
            << token::SPACE << p.Ustep_
            << token::SPACE << p.R_
            << token::SPACE << p.rho_
            << token::SPACE << p.Q_
            << token::SPACE << p.gamma_
            << token::SPACE << p.c_
            << token::SPACE << p.beta_
            << token::SPACE << p.id_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write(reinterpret_cast<const char*>(&p.U_), emParticle::sizeofFields);
        os  << p.id_;
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
