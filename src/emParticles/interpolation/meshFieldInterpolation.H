/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::meshFieldInterpolation

Description
    A cell-centred vector field (the fluid velocity, a volField E or B)
    at a point x inside cell c (doc/numerics.md Sec. 8), by one of:

      - cell:      F_c, the cell's value: first order in the distance
                   from the cell centre, discontinuous at faces;
      - linear:    F_c + (x - C_c) . grad(F)_c, the cell's linear
                   reconstruction with the Gauss gradient: exact for a
                   linear field where grad(F)_c is, discontinuous at faces;
      - cellPoint: OpenFOAM's interpolationCellPoint: the point values
                   (volPointInterpolation, inverse-distance weights) and
                   the cell value interpolated linearly in the tet of the
                   cell's decomposition that holds x: continuous across
                   faces, exact for a linear field where the point values
                   are (a uniform hex mesh inside, and at boundaries whose
                   values are the field's).

    update(F) prepares what the scheme needs (the gradient or the point
    values: one pass over the mesh, when F changes); evaluating then costs
    a few loads and no allocation. A particle (or a probe tracked to x)
    gives its tet and barycentric coordinates, so cellPoint does not
    search for the tet; without one the tet holding x is located.

Usage
    \verbatim
    interpolation   cellPoint;      // cell | cellPoint | linear
    \endverbatim

SourceFiles
    meshFieldInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef meshFieldInterpolation_H
#define meshFieldInterpolation_H

#include "volFields.H"
#include "particle.H"
#include "Enum.H"

namespace Foam
{

class meshFieldInterpolation
{
public:

    enum class scheme { cell, cellPoint, linear };

    static const Enum<scheme> schemeNames;


private:

    scheme scheme_;

    //- The field of the last update (not owned)
    const volVectorField* field_;

    //- Its cell and boundary values at the last update (linear and
    //  cellPoint: an update with the same values is skipped)
    vectorField cellValues_;
    vectorField boundaryValues_;

    //- grad(F) (linear) or the point values (cellPoint) of the field
    tensorField grad_;
    vectorField pointValues_;


    // Private Member Functions

        //- Are F's values those of the last update (on every processor)?
        bool sameValues(const volVectorField& F) const;


public:

    //- cellPoint's location of x: the tet's barycentric weights (cell
    //  centre first) and its three mesh points
    struct tetWeights
    {
        barycentric w;
        triFace tri;
    };

    //- Construct for the mesh (cellPoint: its point interpolation and
    //  tet decomposition are built now, in the set-up)
    meshFieldInterpolation(const scheme s, const fvMesh& mesh);

    //- Read 'interpolation' from dict (deflt when absent)
    static scheme read(const dictionary& dict, const scheme deflt);


    // Member Functions

        scheme type() const
        {
            return scheme_;
        }

        const word& name() const
        {
            return schemeNames[scheme_];
        }

        //- Prepare for the field F (again after F changed: the gradient
        //  or the point values are recomputed only when F's values
        //  differ from the last update's); collective in parallel
        void update(const volVectorField& F);

        //- Prepare for F, whose values are those 'other' was last updated
        //  with when sameValues says so (one pass of comparisons instead
        //  of the interpolation, e.g. U at t after the last step's U)
        void update(const volVectorField& F, const meshFieldInterpolation&);

        //- cellPoint's location of x in celli: the tet of 'at', a
        //  particle located at x (its barycentric coordinates), or, when
        //  nullptr, the tet of celli that holds x
        static tetWeights locate
        (
            const fvMesh& mesh,
            const vector& x,
            const label celli,
            const particle* at
        );

        //- F at x in cell celli; for cellPoint at the location tw of x
        vector value
        (
            const vector& x,
            const label celli,
            const tetWeights& tw
        ) const;

        //- F at x in cell celli; 'at', when given, is a particle located
        //  at x in celli (its tet and barycentric coordinates are used)
        vector value
        (
            const vector& x,
            const label celli,
            const particle* at = nullptr
        ) const
        {
            return
                scheme_ == scheme::cellPoint
              ? value(x, celli, locate(field_->mesh(), x, celli, at))
              : value(x, celli, tetWeights());
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //
