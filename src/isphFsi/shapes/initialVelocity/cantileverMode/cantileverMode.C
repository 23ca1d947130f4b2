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

#include "cantileverMode.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace initialVelocities
{
    defineTypeNameAndDebug(cantileverMode, 0);
    addToRunTimeSelectionTable(initialVelocity, cantileverMode, dictionary);
}
}

Foam::initialVelocities::cantileverMode::cantileverMode
(
    const word& shape,
    const dictionary& dict
)
:
    initialVelocity(shape),
    root_(dict.get<point>("root")),
    axis_(normalised(dict.get<vector>("axis"))),
    dir_(normalised(dict.get<vector>("direction"))),
    length_(dict.get<scalar>("length")),
    kL_(dict.getOrDefault<scalar>("kL", 1.87510407)),
    tipU_(dict.get<scalar>("tipVelocity"))
{}

Foam::tmp<Foam::vectorField> Foam::initialVelocities::cantileverMode::value
(
    const vectorField& x
) const
{
    tmp<vectorField> tU(new vectorField(x.size()));
    vectorField& U = tU.ref();
    const scalar M = std::sin(kL_) + std::sinh(kL_);
    const scalar N = std::cos(kL_) + std::cosh(kL_);
    const scalar Q =
        2*(std::cos(kL_)*std::sinh(kL_) - std::sin(kL_)*std::cosh(kL_));
    forAll(x, i)
    {
        const scalar s = (x[i] - root_) & axis_;
        if (s <= 0) { U[i] = Zero; continue; }
        const scalar k = kL_/length_, ks = k*s;
        const scalar v =
            tipU_
           *(M*(std::cos(ks) - std::cosh(ks)) - N*(std::sin(ks) - std::sinh(ks)))
           /Q;
        U[i] = v*dir_;
    }
    return tU;
}

// ************************************************************************* //
