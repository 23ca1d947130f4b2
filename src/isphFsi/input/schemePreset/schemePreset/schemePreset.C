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

#include "schemePreset.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(schemePreset, 0);
    defineRunTimeSelectionTable(schemePreset, dictionary);
}

Foam::autoPtr<Foam::schemePreset> Foam::schemePreset::New
(
    const dictionary& sphDict
)
{
    const word name(sphDict.getOrDefault<word>("scheme", "standard"));
    return selectFrom<schemePreset>(sphDict, name, "scheme", sphDict);
}

Foam::dictionary& Foam::schemePreset::subDictOrAdd
(
    dictionary& d,
    const word& key
)
{
    if (!d.isDict(key)) d.add(key, dictionary());
    return d.subDict(key);
}

Foam::dictionary& Foam::schemePreset::effectOrAdd
(
    dictionary& effects,
    const word& effectType
)
{
    const word name(findEntryOfType(effects, effectType));
    if (!name.empty()) return effects.subDict(name);
    return subDictOrAdd(effects, effectType);
}


// ************************************************************************* //
