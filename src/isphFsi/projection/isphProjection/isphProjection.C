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
#include "isphProjection.H"
#include "dictionaryKeys.H"
#include "sphKernel.H"
#include <chrono>

namespace
{
    typedef std::chrono::steady_clock clock;
    double since(const clock::time_point& t0)
    {
        return std::chrono::duration<double>(clock::now() - t0).count();
    }
}

Foam::isphProjection::isphProjection
(
    const dictionary& sphDict,
    const sphKernel& kernel,
    const sphMaterialList& materials,
    sphEffectList& effects,
    const sphBoundaryList& boundaries,
    const label nDim
)
:
    kernel_(kernel),
    materials_(materials),
    effects_(effects),
    boundaries_(boundaries),
    nbrs_(kernel),
    CFL_(sphDict.subDict("timeControl").getOrDefault<scalar>("CFL", 0.2)),
    maxDeltaT_
    (
        sphDict.subDict("timeControl").getOrDefault<scalar>("maxDeltaT", GREAT)
    ),
    maxSolidSubSteps_
    (
        sphDict.subDict("timeControl").getOrDefault<label>
        (
            "maxSolidSubSteps", 0
        )
    ),
    gradient_(pressureGradient::New(sphDict.subDict("pressure"))),
    ppe_
    (
        sphDict.subDict("pressure"), nDim,
        gradient_->newPPETerm(sphDict.subDict("pressure"))
    ),
    onePPE_(false),
    dtSolid_(GREAT)
{
    checkInput(sphDict);
    if
    (
        materials.hasKind(sphParticles::SOLID)
     && sphDict.subDict("timeControl").getOrDefault<bool>
        (
            "solidSubcycling", true
        )
    )
    {
        subcycle_.reset
        (
            new solidSubcycle
            (
                kernel, effects, boundaries, nDim,
                sphDict.get<scalar>("particleSpacing")
            )
        );
        onePPE_ = !materials.explicitPressure().found(true);
        if (onePPE_ && gradient_->type() != "symmetric")
        {
            FatalIOErrorInFunction(sphDict.subDict("pressure"))
                << "pressureModel projection (the one pressure equation of"
                << " water and solid) takes the symmetric pressure gradient"
                << " of eq. 33, not " << gradient_->type()
                << exit(FatalIOError);
        }
        effects.setSubcycled(true);
        Info<< "Solids advanced in sub-steps of their own time-step bound"
            << " within each fluid step (timeControl solidSubcycling), "
            << (
                   onePPE_
                 ? "before the one pressure equation of water and solid"
                 : "after the fluid step, under the water's force of it"
               );
        if (maxSolidSubSteps_ > 0)
        {
            Info<< ", at most " << maxSolidSubSteps_ << " per step"
                << " (timeControl maxSolidSubSteps)";
        }
        Info<< endl;
    }
    else if (maxSolidSubSteps_ > 0)
    {
        Info<< "timeControl maxSolidSubSteps " << maxSolidSubSteps_
            << " unused: no solid is sub-cycled" << endl;
    }
    Info<< "Pressure gradient: " << gradient_->type() << endl;
}


void Foam::isphProjection::checkInput(const dictionary& sphDict) const
{
    // The pressure dictionary is read by the equation, its solver and
    // terms, and the gradient
    checkKeys
    (
        sphDict.subDict("pressure"), joinKeys(ppe_.keys(), {"gradient"}),
        "the pressure equation (solver " + ppe_.solver().type() + ")"
    );
    checkKeys
    (
        sphDict.subDict("timeControl"),
        {"CFL", "maxDeltaT", "maxSolidSubSteps", "solidSubcycling"},
        "the time control"
    );
    if (CFL_ <= 0 || CFL_ > 1)
    {
        FatalIOErrorInFunction(sphDict.subDict("timeControl"))
            << "CFL must be in (0, 1], not " << CFL_ << exit(FatalIOError);
    }
    if (maxDeltaT_ <= 0)
    {
        FatalIOErrorInFunction(sphDict.subDict("timeControl"))
            << "maxDeltaT must be positive" << exit(FatalIOError);
    }
    if (maxSolidSubSteps_ < 0)
    {
        FatalIOErrorInFunction(sphDict.subDict("timeControl"))
            << "maxSolidSubSteps must be 0 (no cap) or positive, not "
            << maxSolidSubSteps_ << exit(FatalIOError);
    }
}


Foam::scalar Foam::isphProjection::maxDeltaT
(
    const sphParticles& particles,
    const scalar t,
    word& limiter
) const
{
    const scalar h = kernel_.h();
    scalar Umax2 = 0;
    const vectorField& U = particles.U();
    forAll(U, i) { Umax2 = max(Umax2, magSqr(U[i])); }

    scalar dt = maxDeltaT_;
    limiter = "maxDeltaT";
    if (Umax2 > 0)
    {
        const scalar dtU = CFL_*h/Foam::sqrt(Umax2);
        if (dtU < dt) { dt = dtU; limiter = "advection"; }
    }
    dt = effects_.maxDeltaT(particles, h, dt, limiter, dtSolid_);
    dt = boundaries_.maxDeltaT(particles, h, t, dt, limiter);
    if
    (
        subcycle_.valid() && maxSolidSubSteps_ > 0
     && maxSolidSubSteps_*dtSolid_ < dt
    )
    {
        dt = maxSolidSubSteps_*dtSolid_;
        limiter = "maxSolidSubSteps";
    }
    return dt;
}

bool Foam::isphProjection::inStep
(
    const sphParticles& particles,
    const label i
) const
{
    // Solids sub-cycled after the step stay at x^n with u^n in it, and
    // their effects run in their sub-steps
    return particles.moves(i)
        && !(subcycle_.valid() && subcycle_->advances(particles, i));
}


void Foam::isphProjection::predict
(
    sphParticles& particles,
    const scalar t0,
    const scalar dt
)
{
    const label n = particles.size();
    vectorField& x = particles.x();
    vectorField& U = particles.U();
    const sphEffectList::stepKind fluid = sphEffectList::stepKind::fluid;

    // 0. The particles' own state at x^n (the solid's deviatoric stress)
    effects_.updateState(particles, nbrs_, dt, fluid);

    // 1. Body force at t^n (eq. 25)
    acc_ = Zero;
    effects_.addBodyAcceleration(particles, t0, acc_);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (inStep(particles, i)) U[i] += dt*acc_[i];
    }

    // 2. Neighbour terms from u* (eqs. 26-28), intermediate position (29)
    acc_ = Zero;
    effects_.addAcceleration(particles, nbrs_, U, acc_, fluid);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (inStep(particles, i))
        {
            U[i] += dt*acc_[i];
            x[i] += dt*U[i];
        }
    }
}


void Foam::isphProjection::correct(sphParticles& particles, const scalar dt)
{
    const label n = particles.size();
    vectorField& U = particles.U();

    // Pressure gradient (eqs. 33-34): the velocity of the particles of the
    // step, the water's force on the sub-cycled solids
    aPressure_.setSize(n);
    aPressure_ = Zero;
    gradient_->acceleration
    (
        particles, materials_, nbrs_, ppe_, particles.p(), aPressure_
    );
    // The water's force on a sub-cycled solid: the pressure's and the
    // reaction of the fluid step's neighbour terms (acc_ of predict: the
    // viscous force of the water next to it), so that each pair's forces
    // stay equal and opposite.  Staggered: handed over.  One pressure
    // equation: the solids ran their sub-steps under the last step's force
    // aWater_ (evolve sized it): the increment now
    const bool handOver = subcycle_.valid() && !onePPE_;
    if (handOver) { aWater_.setSize(n); aWater_ = Zero; }
    vectorField& x = particles.x();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (!particles.moves(i)) continue;
        if (inStep(particles, i)) U[i] += dt*aPressure_[i];
        else if (handOver) aWater_[i] = aPressure_[i] + acc_[i];
        else
        {
            // A solid of the one pressure equation, sub-cycled to u*, x*
            // under the last force: the increment, with the trapezoidal
            // rule's displacement (eq. 36) of it
            const vector aw(aPressure_[i] + acc_[i]);
            const vector da(aw - aWater_[i]);
            U[i] += dt*da;
            x[i] += (0.5*dt*dt)*da;
            aWater_[i] = aw;
        }
    }

    // Velocity corrections of the effects (particle collisions)
    effects_.correctVelocity(particles, nbrs_, U);
}


void Foam::isphProjection::advect(sphParticles& particles, const scalar dt)
{
    vectorField& x = particles.x();

    // Advection velocity (eq. 35) and final position (eq. 36)
    advection_.advect
    (
        effects_, particles, nbrs_, dt,
        [&](const label i) { return inStep(particles, i); }
    );

    // Particle shifting, from the concentration at the intermediate positions
    effects_.shiftPositions(particles, nbrs_, ppe_.freeSurface(), dt, x);
    effects_.constrainPositions(particles, nbrs_, x);
}


const Foam::ppeSolverPerformance& Foam::isphProjection::evolve
(
    sphParticles& particles,
    const scalar t,
    const scalar dt
)
{
    // The boundary conditions' prescribed state at t^n
    boundaries_.beginStep(particles, t - dt);

    const label nDim = particles.nDim();
    vectorField& x = particles.x();

    advection_.begin(particles);
    acc_.setSize(particles.size());

    clock::time_point t0 = clock::now();
    nbrs_.build(x, nDim);
    profile_.neighbours += since(t0);
    t0 = clock::now();

    // 1-2. Prediction at x^n
    predict(particles, t - dt, dt);
    // The boundary conditions' prescribed x* and velocity at t^{n+1}
    boundaries_.prescribeIntermediate(particles, t);
    profile_.rest += since(t0);

    // The solids of the one pressure equation to u*, x* (deviatoric
    // stress, body and neighbour forces over the step's sub-steps)
    if (onePPE_)
    {
        const clock::time_point ts = clock::now();
        if (aWater_.size() != particles.size())
        {
            aWater_.setSize(particles.size());
            aWater_ = Zero;
        }
        subcycle_->advance(particles, nbrs_, aWater_, t - dt, dt, dtSolid_);
        profile_.solid += since(ts);
    }

    // 3. Correction at the intermediate positions
    t0 = clock::now();
    nbrs_.build(x, nDim);
    profile_.neighbours += since(t0);

    // The solids of the one pressure equation enter it with the velocity
    // their sub-steps would have had under this step's viscous force
    // of the water instead of the last step's whole force of the water
    // (the equation gives the pressure's; the correction then adds the
    // increment)
    const vectorField* Uppe = &particles.U();
    if (onePPE_)
    {
        Uppe_ = particles.U();
        forAll(Uppe_, i)
        {
            if (!inStep(particles, i))
            {
                Uppe_[i] -= dt*(aWater_[i] - acc_[i]);
            }
        }
        Uppe = &Uppe_;
    }
    const ppeSolverPerformance& perf = ppe_.solve
    (
        particles, materials_, nbrs_, *Uppe, dt, particles.p()
    );
    profile_.assembly = ppe_.assemblyTime();
    profile_.solve = ppe_.solveTime();
    t0 = clock::now();

    correct(particles, dt);
    boundaries_.constrainVelocity(particles, nbrs_, t, particles.U());

    // 4. Advection to x^{n+1}
    advect(particles, dt);

    // The solids over the step, under the water's force of this step
    if (subcycle_.valid() && !onePPE_)
    {
        const clock::time_point ts = clock::now();
        subcycle_->advance(particles, nbrs_, aWater_, t - dt, dt, dtSolid_);
        profile_.solid += since(ts);
    }
    // The boundary conditions have the last word on the positions
    boundaries_.constrainPositions(particles, nbrs_, t, x, particles.U());
    profile_.rest += since(t0);
    ++profile_.nSteps;
    profile_.nIterations += perf.nIterations;

    return perf;
}
