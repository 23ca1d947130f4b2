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
\*---------------------------------------------------------------------------*/

#include "uniformVelocity.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace initialVelocities
{
    defineTypeNameAndDebug(uniformVelocity, 0);
    addToRunTimeSelectionTable(initialVelocity, uniformVelocity, dictionary);
}
}

Foam::initialVelocities::uniformVelocity::uniformVelocity
(
    const word& shape,
    const dictionary& dict
)
:
    initialVelocity(shape),
    U_(dict.get<vector>("U"))
{}

Foam::tmp<Foam::vectorField> Foam::initialVelocities::uniformVelocity::value
(
    const vectorField& x
) const
{
    return tmp<vectorField>::New(x.size(), U_);
}

// ************************************************************************* //
