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
    Foam::initialVelocities::linearStrain

Description
    A linear initial velocity field,

        u0(x) = U + G . (x - origin),   G_ij = du_i/dx_j,

    e.g. Monaghan's stretched drop (1994): G = diag(-A0, A0, 0), a
    divergence-free strain (tr G = 0 for an incompressible start).

Usage
    \verbatim
    initialVelocity
    {
        type        linearStrain;
        gradient    (-100 0 0  0 100 0  0 0 0);    // G [1/s], row by row
        origin      (0 0 0);                        // optional [m]
        U           (0 0 0);                        // optional, u0(origin)
    }
    \endverbatim

    \table
        Property | Description          | Required | Default
        type     | linearStrain               | yes      |
        gradient | G = grad u [1/s]     | yes      |
        origin   | its centre [m]       | no       | (0 0 0)
        U        | u0 at origin [m/s]   | no       | (0 0 0)
    \endtable

    References:
    \verbatim
        Monaghan, J.J. (1994). Simulating free surface flows with SPH.
            J. Comput. Phys., 110, 399-406.
    \endverbatim

See also
    Foam::initialVelocity

SourceFiles
    linearStrain.C

\*---------------------------------------------------------------------------*/

#ifndef initialVelocities_linearStrain_H
#define initialVelocities_linearStrain_H

#include "initialVelocity.H"

namespace Foam
{
namespace initialVelocities
{

class linearStrain
:
    public initialVelocity
{
    const tensor G_;
    const point origin_;
    const vector U_;

protected:

    //- Construct from the field's parameters (for a derived field, e.g.
    //  rigidRotation, which gives G)
    linearStrain
    (
        const word& shape,
        const tensor& G,
        const point& origin,
        const vector& U
    );

public:

    TypeName("linearStrain");

    linearStrain(const word& shape, const dictionary& dict);

    virtual ~linearStrain() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialVelocity::keys(), {"gradient", "origin", "U"});
    }

    virtual tmp<vectorField> value(const vectorField& x) const;
};

} // End namespace initialVelocities
} // End namespace Foam

#endif

// ************************************************************************* //
