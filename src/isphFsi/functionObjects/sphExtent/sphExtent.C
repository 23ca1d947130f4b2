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

#include "sphExtent.H"
#include "dictionaryKeys.H"
#include "sphScene.H"
#include "addToRunTimeSelectionTable.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphExtent, 0);
    addToRunTimeSelectionTable(functionObject, sphExtent, dictionary);
}
}


Foam::functionObjects::sphExtent::sphExtent
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    material_(),
    dict_()
{
    read(dict);
}


bool Foam::functionObjects::sphExtent::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    checkKeys
    (
        dict, functionObjectKeys({"material"}),
        "function object " + name() + " (a sphExtent)"
    );
    material_ = dict.get<word>("material");
    dict_ = dict;
    // The solver builds its scene before the function objects (at the
    // first runTime.run()): a misspelt material is refused before a step
    if (mesh_.foundObject<sphScene>("sphScene"))
    {
        materialIndex(mesh_.lookupObject<sphScene>("sphScene"));
    }
    return true;
}


Foam::label Foam::functionObjects::sphExtent::materialIndex
(
    const sphScene& sph
) const
{
    return sph.materials().index(material_, dict_);
}


bool Foam::functionObjects::sphExtent::execute()
{
    if (!mesh_.foundObject<sphScene>("sphScene")) return true;
    const sphScene& sph = mesh_.lookupObject<sphScene>("sphScene");
    const sphParticles& P = sph.particles();

    const label mi = materialIndex(sph);

    if (!file_.valid())
    {
        file_.reset(createFile(name()).ptr());
        writeHeader
        (
            file_(),
            "Extent of the particles of material " + material_
          + ": the smallest and largest of each coordinate"
        );
        writeCommented(file_(), "Time");
        for
        (
            const char* c
          : {"n", "xMin", "xMax", "yMin", "yMax", "zMin", "zMax"}
        )
        {
            writeTabbed(file_(), c);
        }
        file_() << endl;
    }

    label n = 0;
    vector lo(vector::uniform(GREAT));
    vector hi(vector::uniform(-GREAT));
    forAll(P.x(), i)
    {
        if (P.material()[i] != mi) continue;
        lo = min(lo, P.x()[i]);
        hi = max(hi, P.x()[i]);
        ++n;
    }

    OFstream& os = file_();
    writeCurrentTime(os);
    os  << tab << n;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        os  << tab << (n ? lo[d] : 0) << tab << (n ? hi[d] : 0);
    }
    os  << endl;
    return true;
}


bool Foam::functionObjects::sphExtent::write()
{
    return true;
}


// ************************************************************************* //
