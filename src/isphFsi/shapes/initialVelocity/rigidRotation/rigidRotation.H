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
    Foam::initialVelocities::rigidRotation

Description
    A rigid rotation (and translation),

        u0(x) = U + omega ^ (x - origin) = U + G . (x - origin),

    omega the angular velocity vector (in 2D along z): the linearStrain
    field whose gradient is the skew tensor G = *omega (G_xy = -omega_z,
    G_xz = omega_y, G_yz = -omega_x), from which it derives.

Usage
    \verbatim
    initialVelocity
    {
        type        rigidRotation;
        omega       (0 0 1);        // [rad/s]
        origin      (0.5 0.5 0);    // optional [m]
        U           (0 0 0);        // optional, u0(origin)
    }
    \endverbatim

    \table
        Property | Description          | Required | Default
        type     | rigidRotation               | yes      |
        omega    | angular velocity [rad/s] | yes  |
        origin   | centre of rotation [m]   | no   | (0 0 0)
        U        | u0 at origin [m/s]       | no   | (0 0 0)
    \endtable

See also
    Foam::initialVelocity
    Foam::initialVelocities::linearStrain

SourceFiles
    rigidRotation.C

\*---------------------------------------------------------------------------*/

#ifndef initialVelocities_rigidRotation_H
#define initialVelocities_rigidRotation_H

#include "linearStrain.H"

namespace Foam
{
namespace initialVelocities
{

class rigidRotation
:
    public linearStrain
{
public:

    TypeName("rigidRotation");

    rigidRotation(const word& shape, const dictionary& dict);

    virtual ~rigidRotation() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialVelocity::keys(), {"omega", "origin", "U"});
    }

};

} // End namespace initialVelocities
} // End namespace Foam

#endif

// ************************************************************************* //
