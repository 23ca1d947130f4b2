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
    Foam::isphProjection

Description
    One time step of the seed paper's three-step projection (section IV),
    for fluid, solid and wall particles together:

      1. body force:         u*  = u^n + g dt                        (25)
      2. neighbour terms:    u** = u* + T dt, T from viscosity (26) and
                             solid stress (27); x* = x^n + u** dt    (28-29)
      3. correction at x*:   intermediate density (30), pressure Poisson
                             equation (31-32), pressure gradient
                             u^{n+1} = u** - dt sum_b m_b (p_a/rho_a^2 +
                             p_b/rho_b^2) grad_a W_ab                (33-34)
                             advection velocity with XSPH            (35)
                             x^{n+1} = x^n + dt/2 (u~ + u^n)         (36)
                             plus particle shifting where the scene asks

    The pressure gradient (pressure { gradient ...; }) is eq. 33's
    symmetric form (default: momentum-conserving, and its repulsion at
    positive pressure keeps particles apart in violent flow) or the
    difference form with the Bonet & Lok (1999) kernel-gradient correction
    ('corrected'), exact for a linear pressure next to the free surface.
    Measured: with the symmetric form the top layer of a tank at rest gets
    about 0.57 of the hydrostatic gradient and an alternating pattern grows
    down the rows (hydrostatic tank dx = 0.01 m: max |U| 0.18 sqrt(gH) by
    0.5 s; corrected: 0.009); with the corrected form the dry dam break
    (L/40) shoots particles out (max |U| 15 m/s, symmetric 2.6 m/s).
    With the symmetric form the pressure equation carries half the
    divergence of the form's level part (pressurePoisson, levelTerm full,
    levelWeight 0.5, the defaults; see there why half): without it the
    pressure level feeds back into the next step's velocity divergence
    and flips from step to step at fine spacings (4 m x 3 m dam break at
    dx = 0.005 m: 12-22 %; 1.2 % with it).
    'difference' (experimental) is the difference form sum_b m_b (p_b -
    p_a)/(rho_a rho_b) grad_a W_ab without the correction: it equals the
    symmetric form at a free-surface particle (p_a = 0) and, unlike it,
    gives no force under a uniform pressure, so the pressure level cannot
    feed back into the velocity divergence either.  Measured on the same
    dam break (levelTerm none): the flip 22 % with the symmetric form,
    0.9 % with this one; but the dam break at L/40 shoots particles out
    with it (6.6 m/s at 0.13 s, a floating-point
    trap at 0.19 s), unless particleCollisions are on (then max |U| 3.3
    m/s, front speed 1.144), and at dx = 0.005 with collisions the
    column's pressure at 0.3 s is 27-33 kPa at the floor, twice the 14 kPa
    of the quasi-hydrostatic dx = 0.01 solution.

    Walls and clamped particles do not move, unless a boundary condition
    (boundaryConditions, Foam::sphBoundaryList) prescribes their motion:
    its hooks set the state at t^n before the step, at t^{n+1} before the
    neighbours of x* (so the pressure equation sees the wall's velocity),
    and constrain the velocity after the correction and the positions at
    the end.  Solids are advanced
    by solidSubcycle in sub-steps of their wave-speed bound: with their
    own equation of state (pressureModel equationOfState) after the fluid
    step, with the water's force of the step (staggered); with the one
    pressure equation (pressureModel projection) before it, to u* and x*
    under their deviatoric stress, after which the solve's pressure
    corrects water and solid alike (timeControl { solidSubcycling false; }
    puts them in the step, at the solid's bound).  The neighbour list is built
    at x^n and again at x*.  The time step is the smallest of the advection
    bound CFL h / max|u|, each effect's own bound, maxDeltaT and, with
    timeControl { maxSolidSubSteps N; }, N sub-steps of the solid's bound;
    the limiting criterion is reported.

    Why the sub-step cap: the coupling is staggered (the water's force is
    held over the sub-steps), and many sub-steps per fluid step can drive
    a light, stiff structure unstably.  Measured on seed case C at 8
    particles across the bar: 14 sub-steps per step blow up at t = 0.171 s;
    6 (and 4) run to 1 s.  Off (0) by default: the stiff baffle runs
    stably with 20-123 sub-steps (tests/cases/stabilityStiffBaffle).

SourceFiles
    isphProjection.C

\*---------------------------------------------------------------------------*/

#ifndef isphProjection_H
#define isphProjection_H

#include "sphParticles.H"
#include "sphMaterialList.H"
#include "sphEffectList.H"
#include "sphBoundaryList.H"
#include "neighbourList.H"
#include "pressurePoisson.H"
#include "pressureGradient.H"
#include "solidSubcycle.H"
#include "sphAdvection.H"
#include "PtrList.H"
#include "Enum.H"

namespace Foam
{

class sphKernel;

//- Accumulated wall-clock time per part of the step
struct sphProfile
{
    scalar neighbours = 0;
    scalar assembly = 0;
    scalar solve = 0;
    scalar rest = 0;
    //- The solids' sub-steps (solidSubcycle), a part of rest
    scalar solid = 0;
    label nSteps = 0;
    label nIterations = 0;
};

class isphProjection
{
    const sphKernel& kernel_;
    const sphMaterialList& materials_;
    const sphEffectList& effects_;
    //- The boundary conditions (hooks at t^n, at x*, after the
    //  correction and at the end of the step)
    const sphBoundaryList& boundaries_;

    neighbourList nbrs_;

    scalar CFL_;
    scalar maxDeltaT_;
    //- At most this many solid sub-steps per fluid step (0: no cap)
    label maxSolidSubSteps_;
    //- The pressure gradient of the correction (eqs. 33-34)
    autoPtr<pressureGradient> gradient_;
    pressurePoisson ppe_;

    //- Sub-steps of the solids (option timeControl { solidSubcycling
    //  true; }, default on when the scene has a solid), and the solid's
    //  time-step bound
    autoPtr<solidSubcycle> subcycle_;
    //- The solids' pressure an unknown of the one pressure equation
    //  (pressureModel projection): sub-cycled before it, corrected by it;
    //  else (equationOfState) sub-cycled after it under its force
    bool onePPE_;
    mutable scalar dtSolid_;
    //- The water's acceleration of each sub-cycled solid particle
    vectorField aWater_;

    //- x^n, u^n and the advection to x^{n+1} (eqs. 35-36), shared with
    //  the solids' sub-steps
    sphAdvection advection_;

    // Work fields
    vectorField acc_;
    //- The pressure's acceleration
    vectorField aPressure_;
    //- The velocity the one pressure equation sees (its solids without
    //  the last pressure force)
    vectorField Uppe_;

    sphProfile profile_;


    // Private Member Functions

        //- Refuse unknown keys of pressure and timeControl, and values out
        //  of range
        void checkInput(const dictionary& sphDict) const;

        //- Does particle i move in this step (not a sub-cycled solid)?
        bool inStep(const sphParticles& particles, const label i) const;

        //- Prediction (eqs. 25-29): the effects' state, body and
        //  neighbour accelerations, the intermediate velocity and position
        void predict
        (
            sphParticles& particles,
            const scalar t0,
            const scalar dt
        );

        //- Correction (eqs. 33-34): the pressure gradient of the solved
        //  pressure, then the effects' velocity corrections
        void correct(sphParticles& particles, const scalar dt);

        //- Advection (eqs. 35-36): the smoothed advection velocity, the
        //  final position, shifting and position constraints
        void advect(sphParticles& particles, const scalar dt);

public:

    isphProjection
    (
        const dictionary& sphDict,
        const sphKernel& kernel,
        const sphMaterialList& materials,
        sphEffectList& effects,
        const sphBoundaryList& boundaries,
        const label nDim
    );

    isphProjection(const isphProjection&) = delete;
    void operator=(const isphProjection&) = delete;

    //- Largest stable time step from time t and the criterion that
    //  limits it
    scalar maxDeltaT
    (
        const sphParticles& particles,
        const scalar t,
        word& limiter
    ) const;

    //- Advance the particles by dt, to time t
    const ppeSolverPerformance& evolve
    (
        sphParticles& particles,
        const scalar t,
        const scalar dt
    );

    const neighbourList& neighbours() const { return nbrs_; }
    const pressurePoisson& ppe() const { return ppe_; }

    //- Solid sub-steps of the last step (0: no sub-cycling)
    label nSolidSubSteps() const
    {
        return subcycle_.valid() ? subcycle_->nSubSteps() : 0;
    }

    //- At a restart: the dry walls of the written surface state
    void restoreDry(const labelList& surfaceState)
    {
        ppe_.restoreDry(surfaceState);
    }
    const sphProfile& profile() const { return profile_; }
};

} // End namespace Foam

#endif
