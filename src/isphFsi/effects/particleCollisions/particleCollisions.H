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
    Foam::sphEffects::particleCollisions

Description
    Particle collisions against clustering and wall penetration, after
    Kruisbrink, Korzilius, Pearce & Morvan (2018): a kinematic condition
    instead of a force.  Two fluid particles a, b closer than distance dx
    that approach each other,
        v_n = (u_a - u_b) . n < 0,   n = (x_a - x_b)/|x_a - x_b|,
    collide: the normal part of their relative velocity becomes -e v_n
    (e = restitution), with their momentum kept,
        u_a -= (1 + e) m_b/(m_a + m_b) v_n n,
        u_b += (1 + e) m_a/(m_a + m_b) v_n n,
    which changes the kinetic energy by -(1 - e^2)/2 m_a m_b/(m_a + m_b)
    v_n^2 <= 0.  A wall or solid particle closer than wallDistance dx is a
    partner of the same law: a moving solid particle with its own mass
    (the pair's momentum kept across the water-solid interface), a wall
    or clamped particle rigid (m_b -> inf): u_a -= (1 + e) v_n n.

    The pairs are resolved one after the other (Gauss-Seidel, in particle
    order, so the result does not depend on the thread count), on the
    velocity after the pressure correction, at the intermediate positions.
    With constrainPositions a water particle that ends a step closer than
    wallDistance dx to a wall or clamped particle is moved back to that
    distance along the pair's line (its velocity is kept).

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        particleCollisions
        {
            distance            0.5;    // fraction of dx, fluid pairs
            wallDistance        0.75;   // fraction of dx, walls and solids
            restitution         0.5;
            constrainPositions  true;   // keep water off the walls
        }
    }
    \endverbatim

    \table
        Property           | Description                   | Required | Default
        type               | Type name: particleCollisions | no       | name
        distance           | fluid pairs [dx], in (0, 1)   | no       | 0.5
        wallDistance       | walls, solids [dx], (0.5, 1]  | no       | 0.75
        restitution        | restitution coefficient e     | no       | 0.5
        constrainPositions | keep water off walls          | no       | true
    \endtable
    (type defaults to the entry's name.)

    References:
    \verbatim
        Kruisbrink, A., Korzilius, S., Pearce, F., Morvan, H. (2018). SPH
            particle collisions for the reduction of particle clustering,
            interface stabilisation and wall modelling. J. Appl. Math.
            Phys., 6, 1860-1882.
    \endverbatim

    Why collisions and the position constraint, measured:
    doc/developer/classNotes/particleCollisions.md.

See also
    Foam::sphEffects::particleShifting
    doc/theory/fluidEffects.md

SourceFiles
    particleCollisions.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_particleCollisions_H
#define sphEffects_particleCollisions_H

#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphEffects
{

class particleCollisions
:
    public sphEffect
{
    //- Collision distance as a fraction of the particle spacing
    scalar distance_;
    //- Collision distance to wall and solid particles (fraction of dx)
    scalar wallDistance_;
    //- Coefficient of restitution, 0 (plastic) to 1 (elastic)
    scalar e_;
    //- Keep water wallDistance from particles that do not move?
    bool constrain_;
    //- Rows with a close pair (work space)
    mutable boolList close_;
    //- Collisions so far
    mutable label nCollisions_;
    //- Positions moved out of walls so far
    mutable label nWallCorrections_;

public:

    TypeName("particleCollisions");

    particleCollisions
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~particleCollisions() = default;

    virtual void describe(Ostream& os) const;

    virtual wordList keys() const
    {
        return joinKeys(sphEffect::keys(), {"distance", "wallDistance", "restitution", "constrainPositions"});
    }

    virtual void correctVelocity
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        vectorField& U
    ) const;

    //- Moves each water particle that ends the step closer than
    //  wallDistance to a particle that does not move (wall, clamped solid)
    //  back to that distance, along the pair's line
    virtual void constrainPositions
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        vectorField& x
    ) const;

    //- Counts of collisions and of positions moved out of walls
    virtual void report(Ostream& os) const;

    //- Number of collisions resolved so far
    label nCollisions() const { return nCollisions_; }

    //- Number of positions moved out of walls so far
    label nWallCorrections() const { return nWallCorrections_; }
};

} // End namespace sphEffects
} // End namespace Foam

#endif
