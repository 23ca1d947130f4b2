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
#include "solidSubcycle.H"
#include "sphKernel.H"

Foam::solidSubcycle::solidSubcycle
(
    const sphKernel& kernel,
    const sphEffectList& effects,
    const sphBoundaryList& boundaries,
    const label nDim,
    const scalar dx
)
:
    effects_(effects),
    boundaries_(boundaries),
    solids_(nDim, dx),
    nbrs_(kernel),
    nCloud_(-1),
    nSubSteps_(0)
{}

void Foam::solidSubcycle::advance
(
    sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& aWater,
    const scalar t0,
    const scalar dt,
    const scalar dtSolid
)
{
    // The solids' indices when the cloud changes (the first step;
    // particles are never added or removed in a run), then their fields
    if (nCloud_ != particles.size())
    {
        nCloud_ = particles.size();
        DynamicList<label> map;
        forAll(particles.kind(), i) { if (advances(particles, i)) map.append(i); }
        map_.transfer(map);
    }
    const label ns = map_.size();
    solids_.gather(particles, map_);

    nSubSteps_ = max(label(std::ceil(dt/dtSolid - 1e-9)), label(1));
    const scalar dts = dt/nSubSteps_;
    vectorField& x = solids_.x();
    vectorField& U = solids_.U();
    acc_.setSize(ns);
    const sphEffectList::stepKind solid = sphEffectList::stepKind::solid;
    for (label k = 0; k < nSubSteps_; ++k)
    {
        advection_.begin(solids_);
        nbrs_.build(x, solids_.nDim());
        effects_.updateState(solids_, nbrs_, dts, solid);
        acc_ = Zero;
        effects_.addBodyAcceleration(solids_, t0 + k*dts, acc_);
        effects_.addAcceleration(solids_, nbrs_, U, acc_, solid);
        #pragma omp parallel for schedule(static)
        for (label s = 0; s < ns; ++s)
        {
            if (!solids_.moves(s)) continue;
            U[s] += dts*(acc_[s] + aWater[map_[s]]);
        }
        // The boundary conditions' contact (walls: no approach)
        boundaries_.constrainSolidVelocity(particles, nbrs, map_, dts, x, U);
        // Advection velocity (eq. 35, XSPH of the solids) and position
        // (eq. 36), as in the fluid step
        advection_.advect
        (
            effects_, solids_, nbrs_, dts,
            [&](const label s) { return solids_.moves(s); }
        );
    }

    // Copy the state back
    solids_.scatter(particles, map_);
}
