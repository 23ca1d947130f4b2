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

#include "sphEffectList.H"

Foam::sphEffectList::sphEffectList
(
    const dictionary& effectsDict,
    const sphMaterialList& materials,
    const bool hasSolid
)
:
    PtrList<sphEffect>(),
    subcycled_(false),
    shift_()
{
    const wordList names(effectsDict.toc());
    setSize(names.size());
    bool solidStress = false;
    forAll(names, i)
    {
        set(i, sphEffect::New(names[i], effectsDict.subDict(names[i]), materials));
        solidStress = solidStress || operator[](i).type() == "solidStress";
    }
    // A solid brings its stress, whether or not the effects name it
    if (hasSolid && !solidStress)
    {
        append(sphEffect::New("solidStress", dictionary(), materials).ptr());
    }

    Info<< nl << "Active effects (built because the scene names them or"
        << " has a solid):" << nl;
    if (empty())
    {
        Info<< "    none" << nl;
    }
    forAll(*this, i)
    {
        Info<< "    ";
        operator[](i).describe(Info);
        Info<< nl;
    }
    Info<< "    pressure: projection onto incompressible flow (eqs. 30-34),"
        << " always on" << nl;

    const wordList known(sphEffect::dictionaryConstructorTablePtr_->sortedToc());
    DynamicList<word> off;
    for (const word& k : known)
    {
        bool on = false;
        forAll(*this, i) { on = on || operator[](i).type() == k; }
        if (!on) off.append(k);
    }
    if (off.size())
    {
        Info<< "Not built (not named in effects, no material needs them): "
            << off << nl;
    }
}


Foam::scalar Foam::sphEffectList::maxDeltaT
(
    const sphParticles& particles,
    const scalar h,
    const scalar dt0,
    word& limiter,
    scalar& dtSolid
) const
{
    scalar dt = dt0;
    dtSolid = GREAT;
    forAll(*this, e)
    {
        const scalar dtE = operator[](e).maxDeltaT(particles, h);
        if (!runsIn(e, stepKind::fluid))
        {
            dtSolid = min(dtSolid, dtE);
            continue;
        }
        if (dtE < dt) { dt = dtE; limiter = operator[](e).name(); }
    }
    return dt;
}


void Foam::sphEffectList::updateState
(
    sphParticles& particles,
    const neighbourList& nbrs,
    const scalar dt,
    const stepKind k
) const
{
    forAll(*this, e)
    {
        if (runsIn(e, k)) operator[](e).updateState(particles, nbrs, dt);
    }
}


void Foam::sphEffectList::addBodyAcceleration
(
    const sphParticles& particles,
    const scalar t,
    vectorField& a
) const
{
    forAll(*this, e) { operator[](e).addBodyAcceleration(particles, t, a); }
}


void Foam::sphEffectList::addAcceleration
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& U,
    vectorField& a,
    const stepKind k
) const
{
    forAll(*this, e)
    {
        if (runsIn(e, k)) operator[](e).addAcceleration(particles, nbrs, U, a);
    }
}


void Foam::sphEffectList::correctVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    vectorField& U
) const
{
    forAll(*this, e) { operator[](e).correctVelocity(particles, nbrs, U); }
}


void Foam::sphEffectList::smoothVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& U,
    vectorField& Uadvect
) const
{
    forAll(*this, e)
    {
        operator[](e).smoothVelocity(particles, nbrs, U, Uadvect);
    }
}


void Foam::sphEffectList::shiftPositions
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& freeSurface,
    const scalar dt,
    vectorField& x
) const
{
    forAll(*this, e)
    {
        if (!operator[](e).shifts()) continue;
        shift_.setSize(x.size());
        shift_ = Zero;
        operator[](e).shiftPositions(particles, nbrs, freeSurface, dt, shift_);
        x += shift_;
    }
}


void Foam::sphEffectList::constrainPositions
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    vectorField& x
) const
{
    forAll(*this, e) { operator[](e).constrainPositions(particles, nbrs, x); }
}


void Foam::sphEffectList::report(Ostream& os) const
{
    forAll(*this, e) { operator[](e).report(os); }
}


// ************************************************************************* //
