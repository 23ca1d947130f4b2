/*---------------------------------------------------------------------------*\
    isphFsiFoam: incompressible SPH for free-surface flow and fluid-
    hypoelastic structure interaction, built on OpenFOAM
    Copyright (C) 2026 isphFsiFoam developers
-------------------------------------------------------------------------------
License
    This file is part of isphFsiFoam.

    isphFsiFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  It is distributed WITHOUT ANY WARRANTY; see
    the GNU General Public License in the file COPYING.
Class
    Foam::solidPressureModels::projection

Description
    The solids' pressure solved for with the water's in one pressure
    Poisson equation (seed paper step 3, eqs. 31-32): the solid's rows
    are unknowns, relaxed by lambda (eq. 32, on the solids' rows only; the
    seed paper uses lambda = 1.1 on its slender solids), with the bulk
    modulus K as an implicit equation of state dp/dt = -K div u, each row
    the step's own equation (Foam::solidPressureRows),

        m_a div(a(p))_a + m_a p_a/(K dt^2)     (lambda on its diagonal)
            = m_a (rho*_a - rho0_a)/(rho0_a dt^2) + m_a p_a^n/(K dt^2)

    (a(p) eq. 33's symmetric gradient, div eq. 30's; K infinite for nu =
    0.5: held at rho0), no condition on the solid's free surface.  The
    solids are sub-cycled before the equation (Foam::solidSubcycle) and
    corrected by it with the water.  Not the default: it holds a light
    plate under water that the staggered coupling of equationOfState
    loses, but a plate under water deflects 2.4-2.7 times as much as beam theory gives and
    the dry plate's period is 4.8 % longer (H/4, at the solid's time
    step; more with sub-cycling): doc/theory/fsiCoupling.md.  Needs the
    symmetric pressure gradient (refused otherwise) and a solver for
    unsymmetric matrices (hypre BiCGSTAB or GMRES, BiCGSTAB).

Usage
    In the solidStress dictionary:
    \verbatim
    pressureModel   projection;
    ppeRelaxation   1.1;
    \endverbatim

    \table
        Property      | Description                      | Required | Default
        pressureModel | projection                       | yes      |
        ppeRelaxation | lambda of eq. 32 on solids' rows | no       | 1
    \endtable
    ppeRelaxation > 0.  The default 1 leaves the rows as they are.

See also
    Foam::solidPressureModel
    Foam::solidPressureModels::equationOfState
    Foam::pressurePoisson

SourceFiles
    projection.C

\*---------------------------------------------------------------------------*/

#ifndef solidPressureModels_projection_H
#define solidPressureModels_projection_H

#include "solidPressureModel.H"

namespace Foam
{
namespace solidPressureModels
{

/*---------------------------------------------------------------------------*\
                        Class projection Declaration
\*---------------------------------------------------------------------------*/

class projection
:
    public solidPressureModel
{
    // Private Data

        //- lambda of eq. 32 on the solids' rows
        scalar lambda_;


public:

    //- Runtime type information
    TypeName("projection");


    // Constructors

        //- Construct from the solidStress dictionary
        explicit projection(const dictionary& dict);


    //- Destructor
    virtual ~projection() = default;


    // Member Functions

        virtual bool explicitPressure() const { return false; }

        virtual scalar relaxation() const { return lambda_; }

        virtual void describe(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidPressureModels
} // End namespace Foam

#endif

// ************************************************************************* //
