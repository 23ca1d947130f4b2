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

#include "clampMirror.H"
#include "DynamicList.H"

const Foam::Enum<Foam::clampMirror::clampType>
Foam::clampMirror::clampNames
({
    { clampType::zero, "zero" },
    { clampType::mirror, "mirror" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::clampMirror::clampMirror(const dictionary& dict)
:
    clamp_(clampNames.getOrDefault("clamp", dict, clampType::mirror))
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::clampMirror::findFaces
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    vectorField& normal,
    scalarField& face
) const
{
    const vectorField& x0 = particles.x0();
    const scalar dx = particles.dx();
    forAll(face, i)
    {
        if (!clamped(particles, i)) continue;
        vector dir(Zero);
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (freeOf(particles, i, j)) dir += nbrs.W(k)*(x0[j] - x0[i]);
        }
        if (magSqr(dir) == 0) continue;
        direction d = 0;
        for (direction e = 1; e < particles.nDim(); ++e)
        {
            if (mag(dir[e]) > mag(dir[d])) d = e;
        }
        vector nrm(Zero);
        nrm[d] = dir[d] > 0 ? 1 : -1;
        scalar s = GREAT;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (freeOf(particles, i, j)) s = min(s, x0[j] & nrm);
        }
        normal[i] = nrm;
        face[i] = s - 0.5*dx;
    }
}


void Foam::clampMirror::spreadFaces
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    vectorField& normal,
    scalarField& face
)
{
    const labelList& mat = particles.material();
    for (label sweep = 0; sweep < 2; ++sweep)
    {
        const scalarField had(face);
        forAll(face, i)
        {
            if (!clamped(particles, i) || had[i] < GREAT) continue;
            for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
            {
                const label j = nbrs.nbr(k);
                if
                (
                    had[j] < GREAT && mat[j] == mat[i]
                 && clamped(particles, j)
                )
                {
                    normal[i] = normal[j];
                    face[i] = had[j];
                    break;
                }
            }
        }
    }
}


void Foam::clampMirror::matchImages
(
    const sphParticles& particles,
    const vectorField& normal,
    const scalarField& face
) const
{
    const label n = particles.size();
    const vectorField& x0 = particles.x0();
    const labelList& kind = particles.kind();
    const labelList& mat = particles.material();
    const scalar dx = particles.dx();
    DynamicList<label> freeList;
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] == sphParticles::SOLID && particles.moves(i))
        {
            freeList.append(i);
        }
    }
    label nMirrored = 0, nClamped = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!clamped(particles, i)) continue;
        ++nClamped;
        if (face[i] == GREAT) continue;
        const vector image
        (
            x0[i] + 2*(face[i] - (x0[i] & normal[i]))*normal[i]
        );
        for (const label j : freeList)
        {
            if (mat[j] == mat[i] && magSqr(x0[j] - image) < sqr(0.25*dx))
            {
                mirror_[i] = j;
                ++nMirrored;
                break;
            }
        }
    }
    Info<< "solidStress: " << nMirrored << " of " << nClamped
        << " clamped particles have a mirror ghost" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::clampMirror::find
(
    const sphParticles& particles,
    const neighbourList& nbrs
) const
{
    // Zero data (the clamped particles' own velocity) make the field
    // kinked at the face: the bending strain at a plate's root is then
    // underestimated over a layer of width h and the root rotates (an
    // O(h) error in the period)
    const label n = particles.size();
    mirror_.setSize(n);
    mirror_ = -1;
    if (clamp_ == clampType::zero) return;

    vectorField normal(n, Zero);
    // (the face position; GREAT: none yet)
    scalarField face(n, GREAT);
    findFaces(particles, nbrs, normal, face);
    spreadFaces(particles, nbrs, normal, face);
    matchImages(particles, normal, face);
}


void Foam::clampMirror::noneUnlessFound(const label n) const
{
    if (mirror_.size() != n)
    {
        mirror_.setSize(n);
        mirror_ = -1;
    }
}


const Foam::vectorField& Foam::clampMirror::ghosted
(
    const vectorField& f
) const
{
    if (mirror_.size() != f.size()) return f;
    ghost_ = f;
    forAll(mirror_, i)
    {
        if (mirror_[i] >= 0) ghost_[i] = -f[mirror_[i]];
    }
    return ghost_;
}


Foam::vectorField& Foam::clampMirror::ghostAcceleration(const label n) const
{
    ghostA_.setSize(n);
    ghostA_ = Zero;
    return ghostA_;
}


void Foam::clampMirror::passToImages
(
    const scalarField& m,
    vectorField& a
) const
{
    forAll(mirror_, i)
    {
        const label j = mirror_[i];
        if (j >= 0) a[j] -= (m[i]/m[j])*ghostA_[i];
    }
}


// ************************************************************************* //
