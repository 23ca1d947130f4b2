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
    The solids' pressure solved for with the water's in the pressure
    Poisson equation (seed paper eqs. 31-32): the solid's rows are
    unknowns, relaxed by lambda (eq. 32, on the solids' rows only; the
    seed paper uses lambda = 1.1 on its slender solids), with the bulk
    modulus K as an implicit equation of state dp/dt = -K div u,

        sum_b F_ab (lambda p_a - p_b) + p_a/(K dt^2)
            = (rho*_a - rho0_a)/(rho0_a dt^2) + p_a^n/(K dt^2)

    (rows scaled by m_a; K infinite for nu = 0.5: held at rho0), and its
    free surface held at p = 0.  On a thin plate p = 0 on both faces
    drags the whole pressure to about 0, so the volumetric stress of
    bending is lost (the oscillating plate's period comes out more than
    twice too long; doc/developer/classNotes/hypoelasticSolid.md).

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
