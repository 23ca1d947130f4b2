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
#include "sphShape.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(sphShape, 0);
    defineRunTimeSelectionTable(sphShape, dictionary);
}

Foam::sphShape::sphShape(const word& name, const dictionary& dict)
:
    name_(name),
    dict_(dict),
    material_(dict.get<word>("material")),
    fixed_(dict.getOrDefault<bool>("fixed", false))
{
    if (dict.found("initialVelocity") && dict.found("U"))
    {
        FatalIOErrorInFunction(dict)
            << "Shape " << name << ": give its initial velocity as U or as"
            << " initialVelocity, not both" << exit(FatalIOError);
    }
    if (dict.found("initialVelocity"))
    {
        U0_ = initialVelocity::New(name, dict.subDict("initialVelocity"));
    }
    else
    {
        // U (default zero) is short for initialVelocity { type uniform; }
        dictionary uniform;
        uniform.add("type", "uniform");
        uniform.add("U", dict.getOrDefault<vector>("U", Zero));
        U0_ = initialVelocity::New(name, uniform);
    }
    if (dict.found("initialPressure"))
    {
        p0_ = initialPressure::New(name, dict.subDict("initialPressure"));
    }
}

Foam::autoPtr<Foam::sphShape> Foam::sphShape::New
(
    const word& name,
    const dictionary& dict,
    const scalar dx,
    const label nLayers
)
{
    const word shapeType(dict.get<word>("type"));

    return selectChecked<sphShape>
    (
        dict, shapeType, "shape", "shape " + name, name, dict, dx, nLayers
    );
}
