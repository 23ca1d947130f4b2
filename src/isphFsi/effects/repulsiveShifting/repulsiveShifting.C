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
#include "repulsiveShifting.H"
#include "neighbourList.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEffects
{
    defineTypeNameAndDebug(repulsiveShifting, 0);
    addToRunTimeSelectionTable(sphEffect, repulsiveShifting, dictionary);
}
}

Foam::sphEffects::repulsiveShifting::repulsiveShifting
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    shiftingEffect(name, dict, materials, 0.1)
{}

void Foam::sphEffects::repulsiveShifting::describe(Ostream& os) const
{
    os  << "repulsiveShifting: inverse-square shifting of fluid particles "
        << "(Xu et al. 2009), C = " << coefficient_ << ", tangential at the free "
        << "surface; walls and solids push when closer than dx";
}

void Foam::sphEffects::repulsiveShifting::shiftPositions
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& freeSurface,
    const scalar dt,
    vectorField& shift
) const
{
    const label n = particles.size();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    const vectorField& U = particles.U();
    const vectorField& x = particles.x();
    const scalar dx = particles.dx();
    const scalar cap = maxShift_*dx;
    // "Closer than dx": a lattice's pairs at dx, to round-off, are not
    const scalar rClose = (1 - 1e-9)*dx;

    scalar u2 = 0;
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] == sphParticles::FLUID) u2 = max(u2, magSqr(U[i]));
    }
    const scalar alpha = std::sqrt(u2)*dt;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] != sphParticles::FLUID || !particles.moves(i)) continue;
        // A surface particle is pushed by its close neighbours only (the
        // missing half of its support would push it out)
        const scalar rMax = freeSurface[i] ? rClose : GREAT;
        vector gradC(Zero);
        vector R(Zero);
        // Pairs closer than dx/2 are pushed apart in full, at the surface
        // too (such a pair is never a surface's shape)
        vector Rpair(Zero);
        scalar rSum = 0;
        label nb = 0;
        bool nearSurface = freeSurface[i];
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            gradC += (m[j]/rho[j])*nbrs.gradW(k);
            nearSurface = nearSurface || freeSurface[j];
            const vector rij(x[i] - x[j]);
            const scalar r2 = magSqr(rij);
            if (r2 < VSMALL) continue;
            const scalar r = std::sqrt(r2);
            rSum += r;
            ++nb;
            // Walls and solids push only when closer than dx (at rest the
            // first layer sits dx from theirs): their far push along a
            // floor drives the dam-break front (measured while this was
            // built, at L/40: a time-origin delay of 5.2 ms against 3.0)
            if (r >= min(rMax, kind[j] == sphParticles::FLUID ? GREAT : rClose))
            {
                continue;
            }
            if (2*r < dx) Rpair += rij/(r2*r);
            else R += rij/(r2*r);
        }
        if (nb == 0) { shift[i] = Zero; continue; }
        if (nearSurface) R = tangential(R, gradC);
        const scalar rBar = rSum/nb;
        shift[i] = limited((coefficient_*alpha*rBar*rBar)*(R + Rpair), cap);
    }
}

// ************************************************************************* //
