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
Class
    Foam::solidSubcycle

Description
    Advances the solids with their own equation of state (hypoelastic,
    pressureModel equationOfState) over one fluid step in sub-steps of the
    solid's explicit bound, so that the pressure Poisson equation is solved
    at the water's time step, not at the solid's wave speed (issue 3).
    In the fluid step such solids are the water's moving boundary at x^n
    with u^n; the step leaves them in place and hands over the water's
    force on each of them, a_w (the pressure gradient over its water
    neighbours, with the boundary pressure of the PPE).  Then, in N =
    ceil(dt / dt_s) sub-steps of dt / N, on the solids alone (their own
    neighbour list):
        effects' state update (Jaumann-rate stress, explicit pressure)
        u  += dt_s (body + neighbour accelerations + a_w)
        x   = x^k + dt_s/2 (u^{k+1} + u^k)
    the same update as the full step gives a solid (eqs. 25-29, 36; the
    advection velocity and position are the step's own, sphAdvection), with
    the water's load held over the fluid step (explicit, staggered
    coupling).  Only moving solid particles change; clamped ones keep
    their place but update their stress.

SourceFiles
    solidSubcycle.C

\*---------------------------------------------------------------------------*/

#ifndef solidSubcycle_H
#define solidSubcycle_H

#include "sphParticles.H"
#include "sphMaterialList.H"
#include "sphEffectList.H"
#include "neighbourList.H"
#include "sphAdvection.H"
#include "PtrList.H"

namespace Foam
{

class sphKernel;

class solidSubcycle
{
    const sphMaterialList& materials_;
    const sphEffectList& effects_;

    //- The solids alone, and the index of each in the whole cloud
    sphParticles solids_;
    labelList map_;
    neighbourList nbrs_;
    //- Size of the cloud map_ was built for
    label nCloud_;

    //- x^k, u^k and the advection of each sub-step, as in the fluid step
    sphAdvection advection_;

    // Work fields
    vectorField acc_;

    label nSubSteps_;

public:

    solidSubcycle
    (
        const sphKernel& kernel,
        const sphMaterialList& materials,
        const sphEffectList& effects,
        const label nDim,
        const scalar dx
    );

    solidSubcycle(const solidSubcycle&) = delete;
    void operator=(const solidSubcycle&) = delete;

    //- Is particle i one that this class advances?
    bool advances(const sphParticles& particles, const label i) const
    {
        return materials_.ownPressure(particles, i);
    }

    //- Advance the solids of particles from t0 over dt in sub-steps of
    //  at most dtSolid, with the water's acceleration aWater (whole-cloud
    //  field)
    void advance
    (
        sphParticles& particles,
        const vectorField& aWater,
        const scalar t0,
        const scalar dt,
        const scalar dtSolid
    );

    //- Sub-steps of the last advance
    label nSubSteps() const { return nSubSteps_; }
};

} // End namespace Foam

#endif
