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
    Foam::sphAdvection

Description
    The advection that ends a step (seed paper section IV), shared by the
    fluid step (isphProjection) and the solids' sub-steps (solidSubcycle):
    it keeps the state x^n, u^n at the start of the (sub-)step, and at its
    end moves the particles of the step with the advection velocity of the
    effects (eq. 35, XSPH where the scene asks) by the trapezoidal rule
    (eq. 36),

        u~      = u^{n+1} + smoothing of the effects            (35)
        x^{n+1} = x^n + dt/2 (u~ + u^n)                         (36)

    The particles that take part are given by a predicate, inlined in the
    particle loop (no virtual call per particle).

Usage
    \verbatim
    sphAdvection advection;
    advection.begin(particles);           // x^n, u^n
    ...                                   // the step's velocity update
    advection.advect(effects, particles, nbrs, dt, moves);
    \endverbatim
    (no dictionary entries)

    References:
    \verbatim
        Amanifard, N., Hesan, M., Rahbar, B. (2011). An SPH approach for
            fluid-hypoelastic structure interactions with free surfaces.
            Conference paper, ISBN 978-988-19251-5-2 (the seed paper).
    \endverbatim

See also
    Foam::isphProjection
    Foam::solidSubcycle
    Foam::sphEffects::XSPH

SourceFiles
    sphAdvection.C

\*---------------------------------------------------------------------------*/

#ifndef sphAdvection_H
#define sphAdvection_H

#include "sphParticles.H"
#include "sphEffectList.H"
#include "neighbourList.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphAdvection Declaration
\*---------------------------------------------------------------------------*/

class sphAdvection
{
    // Private Data

        //- Positions x^n at the start of the step
        vectorField xn_;

        //- Velocities u^n at the start of the step
        vectorField Un_;

        //- Work space: the advection velocity u~ (eq. 35)
        vectorField Uadv_;


public:

    // Constructors

        //- Construct with empty work space
        sphAdvection() = default;

        sphAdvection(const sphAdvection&) = delete;
        void operator=(const sphAdvection&) = delete;


    // Member Functions

        //- Keep x^n and u^n of the particles at the start of the step
        void begin(const sphParticles& particles);

        //- The advection velocity of the effects (eq. 35) and the final
        //  position (eq. 36) of each particle i for which moves(i)
        template<class Moves>
        void advect
        (
            const sphEffectList& effects,
            sphParticles& particles,
            const neighbourList& nbrs,
            const scalar dt,
            const Moves& moves
        )
        {
            const label n = particles.size();
            vectorField& x = particles.x();
            const vectorField& U = particles.U();
            Uadv_ = U;
            effects.smoothVelocity(particles, nbrs, U, Uadv_);
            #pragma omp parallel for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                if (moves(i))
                {
                    x[i] = xn_[i] + 0.5*dt*(Uadv_[i] + Un_[i]);
                }
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
