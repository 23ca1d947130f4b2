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
#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(sphEffect, 0);
    defineRunTimeSelectionTable(sphEffect, dictionary);
}

Foam::sphEffect::sphEffect
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    name_(name),
    dict_(dict),
    materials_(materials)
{}

Foam::autoPtr<Foam::sphEffect> Foam::sphEffect::New
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
{
    const word effectType(entryType(name, dict));

    return selectChecked<sphEffect>
    (
        dict, effectType, "effect", "effect " + name, name, dict, materials
    );
}
