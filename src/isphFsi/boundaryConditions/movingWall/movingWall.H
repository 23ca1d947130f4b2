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
    Foam::sphBoundaries::movingWall

Description
    The wall particles of a shape (or material) follow a prescribed rigid
    motion, a displacement d(t) from their initial positions x0:

        x_i(t) = x0_i + d(t),    u_i(t) = d'(t)

    d is any Function1<vector> of OpenFOAM (sine, table, tableFile,
    polynomial, ...).  v1912's Function1 has no derivative, so

        d'(t) = (d(t + e) - d(t - e))/(2 e),   e = derivativeStep

    (exact for a table's linear pieces away from its points; O(e^2) for a
    smooth d).  The wall takes part in the pressure equation as the
    other walls do, through its velocity: the source sum_j V_j (u_i - u_j)
    . grad W_ij of the water next to it sees u_j = d'(t^{n+1}), so the
    wall pushes (and draws) the water; the viscous term sees it as a
    moving no-slip wall.  Positions and velocities are set at t^n at the
    start of the step (beginStep), at t^{n+1} before the neighbours of x*
    and the pressure equation (prescribeIntermediate) and again after the
    correction and at the end (constrainVelocity, constrainPositions), so
    the neighbour list, the written cloud (D = d(t)) and the guard's
    background-mesh check (runGuard) all see the moved wall.  Time-step
    bound: CFL h/|d'(t)|, which matters in the first step (the wall is at
    rest until then, so the advection bound cannot see it).

Usage
    \verbatim
    boundaryConditions
    {
        piston
        {
            type        movingWall;
            shape       piston;          // or material ...
            motion      sine;            // a Function1<vector>
            motionCoeffs
            {
                frequency   0.975;       // [1/s]
                amplitude   0.02;        // [m]
                scale       (1 0 0);
                level       (0 0 0);
            }
        }
    }
    \endverbatim

    \table
        Property       | Description                          | Required | Default
        type           | movingWall                           | yes      |
        shape          | name of a shape of 'geometry'        | one of   |
        material       | name of a rigidWall material         | one of   |
        motion         | displacement d(t) [m], Function1<vector> | yes  |
        derivativeStep | e of the central difference [s]      | no       | 1e-6
        CFL            | step bound CFL h/abs(d'(t))          | no       | 0.2
    \endtable
    Every particle selected must be a wall particle (kind WALL).

See also
    Foam::sphBoundary
    Foam::Function1
    tutorials/pistonWaveMaker

SourceFiles
    movingWall.C

\*---------------------------------------------------------------------------*/

#ifndef sphBoundaries_movingWall_H
#define sphBoundaries_movingWall_H

#include "sphBoundary.H"
#include "dictionaryKeys.H"
#include "Function1.H"

namespace Foam
{
namespace sphBoundaries
{

class movingWall
:
    public sphBoundary
{
    // Private Data

        //- The displacement d(t)
        autoPtr<Function1<vector>> motion_;

        //- Step e of the central difference of d [s]
        scalar e_;

        //- Step bound coefficient
        scalar CFL_;


    // Private Member Functions

        //- d'(t)
        vector velocity(const scalar t) const;

        //- x = x0 + d(t), U = d'(t) of the wall's particles
        void set(sphParticles& particles, const scalar t) const;


public:

    //- Runtime type information
    TypeName("movingWall");


    // Constructors

        movingWall
        (
            const word& name,
            const dictionary& dict,
            const dictionary& geometryDict,
            const sphMaterialList& materials
        );


    //- Destructor
    virtual ~movingWall() = default;


    // Member Functions

        //- Refuse particles that are not walls
        virtual void checkSelection(const sphParticles& particles) const;

        virtual void describe(Ostream& os) const;

        virtual wordList keys() const
        {
            return joinKeys
            (
                sphBoundary::keys(),
                {"motion", "motionCoeffs", "derivativeStep", "CFL"}
            );
        }

        virtual void beginStep(sphParticles& particles, const scalar t) const
        {
            set(particles, t);
        }

        virtual void prescribeIntermediate
        (
            sphParticles& particles,
            const scalar t
        ) const
        {
            set(particles, t);
        }

        virtual void constrainVelocity
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const scalar t,
            vectorField& U
        ) const;

        virtual void constrainPositions
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const scalar t,
            vectorField& x,
            vectorField& U
        ) const;

        virtual scalar maxDeltaT
        (
            const sphParticles& particles,
            const scalar h,
            const scalar t
        ) const;
};

} // End namespace sphBoundaries
} // End namespace Foam

#endif

// ************************************************************************* //
