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

#include "sphBoundaryList.H"

Foam::sphBoundaryList::sphBoundaryList
(
    const dictionary& bcDict,
    const dictionary& geometryDict,
    const sphMaterialList& materials
)
:
    PtrList<sphBoundary>()
{
    const wordList names(bcDict.toc());
    setSize(names.size());
    forAll(names, i)
    {
        if (!bcDict.isDict(names[i]))
        {
            FatalIOErrorInFunction(bcDict)
                << "Entry " << names[i] << " of boundaryConditions is not a"
                << " dictionary { type ...; ... }" << exit(FatalIOError);
        }
        set
        (
            i,
            sphBoundary::New
            (
                names[i], bcDict.subDict(names[i]), geometryDict, materials
            )
        );
    }
    addWalls(geometryDict, materials);
    if (empty())
    {
        Info<< "Boundary conditions: none" << nl;
    }
}

void Foam::sphBoundaryList::addWalls
(
    const dictionary& geometryDict,
    const sphMaterialList& materials
)
{
    // The materials a condition of type wall already holds
    labelHashSet held;
    forAll(*this, i)
    {
        const sphBoundary& bc = operator[](i);
        if (bc.type() != "wall") continue;
        if (bc.material() >= 0) held.insert(bc.material());
        else
        {
            const dictionary& shape = geometryDict.subDict(bc.shape());
            held.insert(materials.index(shape.get<word>("material"), shape));
        }
    }
    for (label m = 0; m < materials.size(); ++m)
    {
        if (held.found(m) || materials.kind()[m] != sphParticles::WALL) continue;
        dictionary d;
        d.add("type", word("wall"));
        d.add("material", materials[m].name());
        append
        (
            sphBoundary::New(materials[m].name(), d, geometryDict, materials)
        );
    }
}

void Foam::sphBoundaryList::select
(
    const sphParticles& particles,
    const label nLayers
)
{
    if (empty()) return;
    Info<< "Boundary conditions:" << nl;
    forAll(*this, i)
    {
        sphBoundary& bc = operator[](i);
        bc.select(particles, nLayers);
        Info<< "    " << bc.name() << " (" << bc.type() << ", "
            << bc.target().c_str() << ", " << bc.ids().size()
            << " particles): ";
        bc.describe(Info);
        Info<< nl;
    }
}

Foam::scalar Foam::sphBoundaryList::maxDeltaT
(
    const sphParticles& particles,
    const scalar h,
    const scalar t,
    const scalar dt0,
    word& limiter
) const
{
    scalar dt = dt0;
    forAll(*this, i)
    {
        const scalar dtB = operator[](i).maxDeltaT(particles, h, t);
        if (dtB < dt) { dt = dtB; limiter = operator[](i).name(); }
    }
    return dt;
}

void Foam::sphBoundaryList::beginStep
(
    sphParticles& particles,
    const scalar t
) const
{
    forAll(*this, i) { operator[](i).beginStep(particles, t); }
}

void Foam::sphBoundaryList::prescribeIntermediate
(
    sphParticles& particles,
    const scalar t
) const
{
    forAll(*this, i) { operator[](i).prescribeIntermediate(particles, t); }
}

void Foam::sphBoundaryList::constrainVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const scalar t,
    vectorField& U
) const
{
    forAll(*this, i) { operator[](i).constrainVelocity(particles, nbrs, t, U); }
}

void Foam::sphBoundaryList::constrainPositions
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const scalar t,
    vectorField& x,
    vectorField& U
) const
{
    forAll(*this, i)
    {
        operator[](i).constrainPositions(particles, nbrs, t, x, U);
    }
}

void Foam::sphBoundaryList::constrainSolidVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& map,
    const scalar dt,
    const vectorField& xs,
    vectorField& Us
) const
{
    forAll(*this, i)
    {
        operator[](i).constrainSolidVelocity
        (
            particles, nbrs, map, dt, xs, Us
        );
    }
}


// ************************************************************************* //
