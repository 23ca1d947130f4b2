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

#include "hydrostatic.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace initialPressures
{
    defineTypeNameAndDebug(hydrostatic, 0);
    addToRunTimeSelectionTable(initialPressure, hydrostatic, dictionary);
}
}

Foam::initialPressures::hydrostatic::hydrostatic
(
    const word& shape,
    const dictionary& dict
)
:
    initialPressure(shape),
    g_(dict.get<vector>("g")),
    level_(dict.get<point>("level")),
    p_(dict.getOrDefault<scalar>("p", 0))
{}

Foam::tmp<Foam::scalarField> Foam::initialPressures::hydrostatic::value
(
    const vectorField& x,
    const scalar rho0
) const
{
    tmp<scalarField> tp(new scalarField(x.size()));
    scalarField& p = tp.ref();
    forAll(x, i) { p[i] = p_ + rho0*(g_ & (x[i] - level_)); }
    return tp;
}

// ************************************************************************* //
