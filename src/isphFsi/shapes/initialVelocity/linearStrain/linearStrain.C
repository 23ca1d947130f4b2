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

#include "linearStrain.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace initialVelocities
{
    defineTypeNameAndDebug(linearStrain, 0);
    addToRunTimeSelectionTable(initialVelocity, linearStrain, dictionary);
}
}

Foam::initialVelocities::linearStrain::linearStrain
(
    const word& shape,
    const tensor& G,
    const point& origin,
    const vector& U
)
:
    initialVelocity(shape),
    G_(G),
    origin_(origin),
    U_(U)
{}


Foam::initialVelocities::linearStrain::linearStrain
(
    const word& shape,
    const dictionary& dict
)
:
    linearStrain
    (
        shape,
        dict.get<tensor>("gradient"),
        dict.getOrDefault<point>("origin", Zero),
        dict.getOrDefault<vector>("U", Zero)
    )
{}


Foam::tmp<Foam::vectorField> Foam::initialVelocities::linearStrain::value
(
    const vectorField& x
) const
{
    tmp<vectorField> tU(new vectorField(x.size()));
    vectorField& U = tU.ref();
    forAll(x, i) { U[i] = U_ + (G_ & (x[i] - origin_)); }
    return tU;
}

// ************************************************************************* //
