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
#include "particleShifting.H"
#include "neighbourList.H"
#include "sphKernel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEffects
{
    defineTypeNameAndDebug(particleShifting, 0);
    addToRunTimeSelectionTable(sphEffect, particleShifting, dictionary);
}
}

Foam::sphEffects::particleShifting::particleShifting
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    shiftingEffect(name, dict, materials, 2)
{}

void Foam::sphEffects::particleShifting::describe(Ostream& os) const
{
    os  << "particleShifting: Fickian shifting of fluid particles (Lind et al."
        << " 2012), D = " << coefficient_ << " h |u| dt, tangential at the free surface";
}

void Foam::sphEffects::particleShifting::shiftPositions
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
    const scalar h = nbrs.kernel().h();
    const scalar cap = maxShift_*particles.dx();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] != sphParticles::FLUID || !particles.moves(i)) continue;
        vector gradC(Zero);
        bool nearSurface = freeSurface[i];
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            gradC += (m[j]/rho[j])*nbrs.gradW(k);
            nearSurface = nearSurface || freeSurface[j];
        }
        const vector dr(-(coefficient_*h*mag(U[i])*dt)*gradC);
        shift[i] = limited(nearSurface ? tangential(dr, gradC) : dr, cap);
    }
}
