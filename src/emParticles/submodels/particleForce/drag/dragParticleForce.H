/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::dragParticleForce

Description
    Drag of the fluid on a sphere of radius R, Eq. (6.5):

        F_drag = 1/2 rho_f C_D |<v_f> - v| (<v_f> - v) pi R^2
               = beta (<v_f> - v),   beta = pi/4 mu R (C_D Re)

    with Re = 2 R rho_f |<v_f> - v|/mu and <v_f> the mean fluid velocity
    over the cells whose centres lie inside the particle, or the velocity of
    the cell containing the centre when none does (footnote 8). beta is
    taken at the current iterate and (<v_f> - v) solved implicitly, so drag
    never limits the time step; beta -> 6 pi mu R as Re -> 0 (no division
    by zero at zero slip).

    Drag coefficient laws ('law'):
      - constant:   C_D = Cd
      - Chow:       the table of Sec. 6 Remark 2 (24/Re, 24/Re^0.646, 0.5,
                    0.000366 Re^0.4275, 0.18 by Re band)
      - Stokes:     C_D = 24/Re

    rho_f and mu = rho_f nu come from constant/transportProperties.

    Reference: T. I. Zohdi, Comp. Part. Mech. 1 (2014) 27-45, Sec. 6;
    P. Chow, Computational Fluid Dynamics, Prentice Hall (1980).

Usage
    \verbatim
    forces
    {
        drag    { law constant; Cd 0.3; }   // or { law Chow; }, { law Stokes; }
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef dragParticleForce_H
#define dragParticleForce_H

#include "particleForce.H"
#include "dragLaw.H"

namespace Foam
{

class dragParticleForce
:
    public particleForce
{
    const emp::DragLaw law_;

    const scalar rhoF_;

    const scalar mu_;

public:

    TypeName("drag");

    //- The drag law of a drag dictionary ('law', and 'Cd' for constant)
    static emp::DragLaw readLaw(const dictionary& dict);

    dragParticleForce
    (
        externalFieldTable& fields,
        const incompressibleFluid& fluid,
        const dictionary& dict
    );

    const emp::DragLaw& law() const
    {
        return law_;
    }

    //- Drag reacts on the fluid, Eq. (6.6)
    virtual bool coupled() const
    {
        return true;
    }

    //- Stokes drag: beta = 6 pi mu R whatever the slip (dragLaw.H: C_D
    //  Re = 24 exactly); Chow's and a constant C_D's depend on the slip
    virtual bool velocityIndependentLinearization() const
    {
        return law_.type() == emp::DragLawType::Stokes;
    }

    virtual void add
    (
        const particleForceInput& in,
        emp::LinearizedForce& F
    ) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
