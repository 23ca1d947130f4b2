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

#include "expressionPressure.H"
#include "pointExpression.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace initialPressures
{
    defineTypeNameAndDebug(expressionPressure, 0);
    addToRunTimeSelectionTable(initialPressure, expressionPressure, dictionary);
}
}

Foam::initialPressures::expressionPressure::expressionPressure
(
    const word& shape,
    const dictionary& dict
)
:
    initialPressure(shape),
    expr_(dict.get<string>("expression")),
    dict_(dict)
{
    // Parse it once at a point, so that a wrong expression is refused
    // before the particles are made
    value(vectorField(1, Zero), 1);
}

Foam::tmp<Foam::scalarField> Foam::initialPressures::expressionPressure::value
(
    const vectorField& x,
    const scalar 
) const
{
    return pointExpression<scalar>
    (
        expr_, x, dict_, "The initial pressure of shape " + shape_
    );
}

// ************************************************************************* //
