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

#include "wall.H"
#include "neighbourList.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphBoundaries
{
    defineTypeNameAndDebug(wall, 0);
    addToRunTimeSelectionTable(sphBoundary, wall, dictionary);
}
}

Foam::sphBoundaries::wall::wall
(
    const word& name,
    const dictionary& dict,
    const dictionary& geometryDict,
    const sphMaterialList& materials
)
:
    sphBoundary(name, dict, geometryDict, materials),
    faceDistance_(dict.getOrDefault<scalar>("faceDistance", 0.25)),
    on_(dict.getOrDefault<bool>("noPenetration", true)),
    normal_(),
    nMoved_(0)
{
    if (!(faceDistance_ >= 0) || faceDistance_ > 0.5)
    {
        FatalIOErrorInFunction(dict)
            << "Boundary condition " << name << " (wall): faceDistance (the"
            << " closest approach of a water particle's centre to the wall's"
            << " face, a fraction of the particle spacing) must be in"
            << " [0, 0.5], not " << faceDistance_ << exit(FatalIOError);
    }
}

void Foam::sphBoundaries::wall::checkSelection
(
    const sphParticles& particles
) const
{
    requireWalls(particles, "holds water off wall particles");
}

void Foam::sphBoundaries::wall::describe(Ostream& os) const
{
    if (!on_)
    {
        os  << "noPenetration false: the wall acts through the pressure"
            << " equation only";
        return;
    }
    os  << "no penetration: water centres kept " << faceDistance_
        << " dx from the face (free slip), moving solids by kinematic"
        << " contact";
}

void Foam::sphBoundaries::wall::findNormals
(
    const sphParticles& particles,
    const neighbourList& nbrs
) const
{
    if (normal_.size() == particles.size()) return;
    const label n = particles.size();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const scalar reach2 = sqr(1.5*particles.dx());

    vectorField gradC(ids_.size(), Zero);
    scalar gMax = 0;
    forAll(ids_, q)
    {
        const label i = ids_[q];
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (!particles.moves(j))
            {
                gradC[q] += (m[j]/rho[j])*nbrs.gradW(k);
            }
        }
        gMax = max(gMax, mag(gradC[q]));
    }

    normal_.setSize(n);
    normal_ = Zero;
    forAll(ids_, q)
    {
        const label i = ids_[q];
        const scalar g = mag(gradC[q]);
        if (g < 0.5*gMax || g < VSMALL) continue;
        const vector out(-gradC[q]/g);
        // Along the lattice: from the best aligned wall neighbour to i
        scalar best = 0;
        vector nb(out);
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            const vector d(x[i] - x[j]);
            if (particles.moves(j) || magSqr(d) > reach2) continue;
            const scalar c = (d/mag(d)) & out;
            if (c > best) { best = c; nb = d/mag(d); }
        }
        normal_[i] = nb;
    }
}

template<class Visit>
inline void Foam::sphBoundaries::wall::forFaces
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& xw,
    const label a,
    const vector& xa,
    const Visit& visit
) const
{
    const labelList& kind = particles.kind();
    const scalar dx = particles.dx();
    const scalar behind = -0.5*dx;
    const scalar side2 = sqr(0.75*dx);
    for (label k = nbrs.begin(a); k < nbrs.end(a); ++k)
    {
        const label w = nbrs.nbr(k);
        const vector& nw = normal_[w];
        if (kind[w] != sphParticles::WALL || magSqr(nw) == 0) continue;
        const vector r(xa - xw[w]);
        const scalar s = r & nw;
        if (s < behind || magSqr(r - s*nw) > side2) continue;
        visit(w, s, nw);
    }
}

template<class Visit>
void Foam::sphBoundaries::wall::forFacePairs
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& x,
    const bool solids,
    const Visit& visit
) const
{
    findNormals(particles, nbrs);
    const label n = particles.size();
    const labelList& kind = particles.kind();

    #pragma omp parallel for schedule(static)
    for (label a = 0; a < n; ++a)
    {
        if
        (
            kind[a] != sphParticles::FLUID
         && !(solids && kind[a] == sphParticles::SOLID && particles.moves(a))
        )
        {
            continue;
        }
        forFaces
        (
            particles, nbrs, x, a, x[a],
            [&](const label w, const scalar s, const vector& nw)
            {
                visit(a, w, s, nw);
            }
        );
    }
}

void Foam::sphBoundaries::wall::constrainVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const scalar,
    vectorField& U
) const
{
    if (!on_) return;
    // Water at faceDistance, solids at their particle volume's edge
    const scalar touch = (0.5 + faceDistance_)*particles.dx()*(1 + 1e-9);
    const scalar touchSolid = particles.dx()*(1 + 1e-9);
    const labelList& kind = particles.kind();
    forFacePairs
    (
        particles, nbrs, particles.x(), true,
        [&](const label a, const label w, const scalar s, const vector& nw)
        {
            if (s > (kind[a] == sphParticles::FLUID ? touch : touchSolid))
            {
                return;
            }
            const scalar vn = (U[a] - U[w]) & nw;
            if (vn < 0) U[a] -= vn*nw;
        }
    );
}

void Foam::sphBoundaries::wall::constrainPositions
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const scalar,
    vectorField& x,
    vectorField& U
) const
{
    if (!on_) return;
    const scalar sMin = (0.5 + faceDistance_)*particles.dx();
    label nMoved = 0;
    forFacePairs
    (
        particles, nbrs, x, false,
        [&](const label a, const label w, const scalar s, const vector& nw)
        {
            if (s >= sMin) return;
            x[a] += (sMin - s)*nw;
            const scalar vn = (U[a] - U[w]) & nw;
            if (vn < 0) U[a] -= vn*nw;
            #pragma omp atomic
            ++nMoved;
        }
    );
    nMoved_ += nMoved;
}

void Foam::sphBoundaries::wall::constrainSolidVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& map,
    const scalar dt,
    const vectorField& xs,
    vectorField& Us
) const
{
    if (!on_) return;
    findNormals(particles, nbrs);
    const scalar sMin = particles.dx();
    const vectorField& U = particles.U();

    #pragma omp parallel for schedule(static)
    for (label q = 0; q < map.size(); ++q)
    {
        const label a = map[q];
        if (!particles.moves(a)) continue;
        forFaces
        (
            particles, nbrs, particles.x(), a, xs[q],
            [&](const label w, const scalar s, const vector& nw)
            {
                // The approach that would take it past the face in this
                // sub-step; nothing pushes out
                const scalar vn = (Us[q] - U[w]) & nw;
                const scalar vMin = min((sMin - s)/dt, scalar(0));
                if (vn < vMin) Us[q] += (vMin - vn)*nw;
            }
        );
    }
}


// ************************************************************************* //
