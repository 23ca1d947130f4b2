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

#include "seedPaper.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace schemePresets
{
    defineTypeNameAndDebug(seedPaper, 0);
    addToRunTimeSelectionTable(schemePreset, seedPaper, dictionary);
}
}

void Foam::schemePresets::seedPaper::apply
(
    dictionary& sphDict,
    DynamicList<string>& set
) const
{
    setDefault
    (
        subDictOrAdd(sphDict, "kernel"), "type", word("cubicSpline"),
        "kernel ", set
    );
    dictionary& pressure = subDictOrAdd(sphDict, "pressure");
    setDefault(pressure, "gradient", word("symmetric"), "pressure ", set);
    setDefault(pressure, "levelTerm", word("none"), "pressure ", set);

    dictionary& effects = subDictOrAdd(sphDict, "effects");
    dictionary& xsph = effectOrAdd(effects, "XSPH");
    setDefault(xsph, "coefficient", 0.5, "effects XSPH ", set);
    setDefault(xsph, "solidCoefficient", 0.5, "effects XSPH ", set);

    bool hasSolid = false;
    if (sphDict.isDict("materials"))
    {
        const dictionary& materials = sphDict.subDict("materials");
        for (const word& name : materials.toc())
        {
            hasSolid = hasSolid
             || (
                    materials.isDict(name)
                 && materials.subDict(name).getOrDefault<word>("type", "")
                 == "hypoelasticSolid"
                );
        }
    }
    if (!hasSolid) return;
    dictionary& solid = effectOrAdd(effects, "solidStress");
    const string where("effects solidStress ");
    setDefault(solid, "configuration", word("current"), where, set);
    setDefault(solid, "gradient", word("plain"), where, set);
    setDefault(solid, "hourglassControl", 0.0, where, set);
    setDefault(solid, "clamp", word("zero"), where, set);
    setDefault(solid, "pressureModel", word("projection"), where, set);
    // lambda belongs to the one pressure equation: not beside the case's
    // own equationOfState
    if (solid.get<word>("pressureModel") == "projection")
    {
        setDefault(solid, "ppeRelaxation", 1.1, where, set);
    }
}


// ************************************************************************* //
