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
#include "particleCollisions.H"
#include "neighbourList.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEffects
{
    defineTypeNameAndDebug(particleCollisions, 0);
    addToRunTimeSelectionTable(sphEffect, particleCollisions, dictionary);
}
}

Foam::sphEffects::particleCollisions::particleCollisions
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    sphEffect(name, dict, materials),
    distance_(dict.getOrDefault<scalar>("distance", 0.5)),
    wallDistance_(dict.getOrDefault<scalar>("wallDistance", 0.75)),
    e_(dict.getOrDefault<scalar>("restitution", 0.5)),
    constrain_(dict.getOrDefault<bool>("constrainPositions", true)),
    nCollisions_(0),
    nWallCorrections_(0)
{
    if (distance_ <= 0 || distance_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "particleCollisions distance (a fraction of the particle"
            << " spacing) must be in (0, 1), not " << distance_
            << exit(FatalIOError);
    }
    if (wallDistance_ <= 0.5 || wallDistance_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "particleCollisions wallDistance (a fraction of the particle"
            << " spacing) must be in (0.5, 1], not " << wallDistance_
            << exit(FatalIOError);
    }
    if (e_ < 0 || e_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "particleCollisions restitution must be in [0, 1], not " << e_
            << exit(FatalIOError);
    }
}

void Foam::sphEffects::particleCollisions::describe(Ostream& os) const
{
    os  << "particleCollisions: fluid particles closer than " << distance_
        << " dx that approach collide (Kruisbrink et al. 2018), restitution "
        << e_ << "; walls and solids are partners at " << wallDistance_
        << " dx (moving solids with their mass, walls and clamps rigid)";
    if (constrain_)
    {
        os  << ", and water is kept " << wallDistance_
            << " dx from wall and clamped particles";
    }
}

void Foam::sphEffects::particleCollisions::correctVelocity
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    vectorField& U
) const
{
    const label n = particles.size();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const labelList& kind = particles.kind();
    const scalar d2 = sqr(distance_*particles.dx());
    const scalar dw2 = sqr(wallDistance_*particles.dx());
    auto collides = [&](const label i)
    {
        return kind[i] == sphParticles::FLUID && particles.moves(i);
    };

    close_.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        bool c = false;
        if (collides(i))
        {
            for (label k = nbrs.begin(i); k < nbrs.end(i) && !c; ++k)
            {
                const label j = nbrs.nbr(k);
                c = magSqr(x[i] - x[j]) < (collides(j) ? d2 : dw2);
            }
        }
        close_[i] = c;
    }

    // Each pair once: a pair of colliding particles in the row of the
    // first, a wall or solid partner in the fluid particle's row
    for (label i = 0; i < n; ++i)
    {
        if (!close_[i]) continue;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            const bool both = collides(j);
            if (both && j < i) continue;
            const vector r(x[i] - x[j]);
            const scalar r2 = magSqr(r);
            if (r2 >= (both ? d2 : dw2) || r2 < VSMALL) continue;
            const vector nij(r/Foam::sqrt(r2));
            const scalar vn = (U[i] - U[j]) & nij;
            if (vn >= 0) continue;
            if (particles.moves(j))
            {
                // Two fluid particles, or water and a moving solid: the
                // pair's momentum kept
                const scalar mt = m[i] + m[j];
                U[i] -= ((1 + e_)*m[j]/mt*vn)*nij;
                U[j] += ((1 + e_)*m[i]/mt*vn)*nij;
            }
            else
            {
                U[i] -= ((1 + e_)*vn)*nij;
            }
            ++nCollisions_;
        }
    }
}

void Foam::sphEffects::particleCollisions::constrainPositions
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    vectorField& x
) const
{
    if (!constrain_) return;
    const label n = particles.size();
    const labelList& kind = particles.kind();
    const scalar dw = wallDistance_*particles.dx();
    const scalar dw2 = sqr(dw);
    label nMoved = 0;
    // The partners do not move, so each water particle is independent; a few
    // sweeps over its walls settle it where two walls are close (between
    // two wall particles, in a corner)
    #pragma omp parallel for schedule(static) reduction(+:nMoved)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] != sphParticles::FLUID || !particles.moves(i)) continue;
        for (label sweep = 0; sweep < 3; ++sweep)
        {
            bool moved = false;
            for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
            {
                const label j = nbrs.nbr(k);
                if (particles.moves(j)) continue;   // walls, clamped solid
                const vector r(x[i] - x[j]);
                const scalar r2 = magSqr(r);
                if (r2 >= dw2 || r2 < VSMALL) continue;
                x[i] = x[j] + (dw/Foam::sqrt(r2))*r;
                moved = true;
            }
            if (!moved) break;
            if (sweep == 0) ++nMoved;
        }
    }
    nWallCorrections_ += nMoved;
}

void Foam::sphEffects::particleCollisions::report(Ostream& os) const
{
    os  << "    particleCollisions: " << nCollisions_ << " collisions";
    if (constrain_)
    {
        os  << ", " << nWallCorrections_
            << " positions moved back to wallDistance";
    }
    os  << nl;
}
