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
#include "sphMaterialList.H"

Foam::sphMaterialList::sphMaterialList
(
    const dictionary& dict,
    const solidPressureModel& solidPressure
)
:
    dict_(dict)
{
    const wordList names(dict.toc());
    if (names.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No materials given in " << dict.name() << exit(FatalIOError);
    }
    setSize(names.size());
    rho0_.setSize(names.size());
    mu_.setSize(names.size());
    lambda_.setSize(names.size());
    bulk_.setSize(names.size());
    explicitPressure_.setSize(names.size());
    kind_.setSize(names.size());
    forAll(names, i)
    {
        if (!dict.isDict(names[i]))
        {
            FatalIOErrorInFunction(dict)
                << "Material entry " << names[i] << " must be a dictionary"
                << exit(FatalIOError);
        }
        set(i, sphMaterial::New(names[i], dict.subDict(names[i])));
        const sphMaterial& m = operator[](i);
        solidPressure.check(m);
        const bool solid = m.kind() == sphParticles::SOLID;
        rho0_[i] = m.rho0();
        mu_[i] = m.mu();
        lambda_[i] = solid ? solidPressure.relaxation() : 1;
        bulk_[i] = m.bulkModulus();
        explicitPressure_[i] = solid && solidPressure.explicitPressure();
        kind_[i] = m.kind();
    }
}

Foam::sphMaterialList::sphMaterialList(const dictionary& dict)
:
    sphMaterialList(dict, solidPressureModel::New(dictionary())())
{}

Foam::label Foam::sphMaterialList::index
(
    const word& name,
    const dictionary& where
) const
{
    forAll(*this, i)
    {
        if (operator[](i).name() == name) return i;
    }
    FatalIOErrorInFunction(where)
        << "Unknown material " << name << nl
        << "Valid materials (from " << dict_.name() << "): "
        << dict_.toc() << exit(FatalIOError);
    return -1;
}

bool Foam::sphMaterialList::hasKind(const sphParticles::kindType k) const
{
    for (const label ki : kind_) { if (ki == k) return true; }
    return false;
}
