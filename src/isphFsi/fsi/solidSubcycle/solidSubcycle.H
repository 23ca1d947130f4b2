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
    Advances the solids over one fluid step in sub-steps of the solid's
    explicit bound, so that the pressure Poisson equation is solved at the
    water's time step, not at the solid's wave speed (issue 3).  In N =
    ceil(dt / dt_s) sub-steps of dt / N, on the solids alone (their own
    neighbour list):
        effects' state update (Jaumann-rate stress, explicit pressure)
        u  += dt_s (body + neighbour accelerations + a_w)
        x   = x^k + dt_s/2 (u^{k+1} + u^k)
    the same update as the full step gives a solid (eqs. 25-29, 36; the
    advection velocity and position are the step's own, sphAdvection).
    Only moving solid particles change; clamped ones keep their place but
    update their stress.  Two couplings call it (isphProjection):
        staggered (pressureModel equationOfState): the solids, with their
            own explicit pressure, are the water's moving boundary at x^n
            with u^n; the step hands over the water's force on each of
            them, a_w (the pressure gradient over its water neighbours,
            with the boundary pressure of the PPE), held over the sub-steps
            after the fluid step (explicit coupling);
        one pressure equation (pressureModel projection): the sub-steps run
            before the pressure equation, with the deviatoric stress and,
            as a_w, the last step's whole pressure force held; the solids'
            u* and x* then enter the one PPE of water and solid, and the
            correction adds the increment of the pressure force (implicit
            in the pressure: the water's added mass is in the solve;
            Fernandez, Gerbeau & Grandmont 2007).

    References:
    \verbatim
        Fernandez, M. A., Gerbeau, J.-F., Grandmont, C. (2007). A
            projection semi-implicit scheme for the coupling of an elastic
            structure with an incompressible fluid. International Journal
            for Numerical Methods in Engineering 69, 794-821.
    \endverbatim

SourceFiles
    solidSubcycle.C

\*---------------------------------------------------------------------------*/

#ifndef solidSubcycle_H
#define solidSubcycle_H

#include "sphParticles.H"
#include "sphEffectList.H"
#include "neighbourList.H"
#include "sphAdvection.H"
#include "sphBoundaryList.H"
#include "PtrList.H"

namespace Foam
{

class sphKernel;

class solidSubcycle
{
    const sphEffectList& effects_;

    //- The boundary conditions (their contact with the solids in each
    //  sub-step)
    const sphBoundaryList& boundaries_;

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
        const sphEffectList& effects,
        const sphBoundaryList& boundaries,
        const label nDim,
        const scalar dx
    );

    solidSubcycle(const solidSubcycle&) = delete;
    void operator=(const solidSubcycle&) = delete;

    //- Is particle i one that this class advances?
    bool advances(const sphParticles& particles, const label i) const
    {
        return particles.kind()[i] == sphParticles::SOLID;
    }

    //- Advance the solids of particles from t0 over dt in sub-steps of
    //  at most dtSolid, with the water's acceleration aWater (whole-cloud
    //  field); nbrs: the cloud's neighbours of the step (the boundary
    //  conditions' contact)
    void advance
    (
        sphParticles& particles,
        const neighbourList& nbrs,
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
