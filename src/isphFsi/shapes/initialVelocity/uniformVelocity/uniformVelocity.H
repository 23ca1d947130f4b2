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
    Foam::initialVelocities::uniformVelocity

Description
    A uniform initial velocity, u0 = U.

Usage
    \verbatim
    initialVelocity { type uniform; U (1 0 0); }
    \endverbatim

    \table
        Property | Description          | Required | Default
        type     | uniform               | yes      |
        U        | the velocity [m/s]   | yes      |
    \endtable

See also
    Foam::initialVelocity

SourceFiles
    uniformVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef initialVelocities_uniformVelocity_H
#define initialVelocities_uniformVelocity_H

#include "initialVelocity.H"

namespace Foam
{
namespace initialVelocities
{

class uniformVelocity
:
    public initialVelocity
{
    //- The velocity
    const vector U_;

public:

    TypeName("uniform");

    uniformVelocity(const word& shape, const dictionary& dict);

    virtual ~uniformVelocity() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialVelocity::keys(), {"U"});
    }

    virtual tmp<vectorField> value(const vectorField& x) const;
};

} // End namespace initialVelocities
} // End namespace Foam

#endif

// ************************************************************************* //
