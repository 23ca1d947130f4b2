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
    Foam::sphBoundaries::wall

Description
    A wall that water does not pass: the kinematic no-penetration
    condition on the wall's face, for the water that the pressure does not
    reach (free-surface water, p = 0, sliding along a wall or running over
    a floor beside walls found dry).  The face lies half a spacing in front
    of the wall's first layer of particles; a water particle's centre stays
    at least faceDistance dx from it.  For a fluid particle a and a face
    particle w of the wall (outward normal n_w) in front of which a
    lies (its offset from w across n_w at most 0.75 dx), with

        s = (x_a - x_w) . n_w,     s_min = (0.5 + faceDistance) dx,

    after the pressure correction (at x*) the approach is removed where a
    touches the face,

        u_a -= min((u_a - u_w) . n_w, 0) n_w     if s <= s_min,

    (free slip: the tangential velocity is kept) and at the end of the
    step the position is moved out to it and the approach removed again,

        x_a += (s_min - s) n_w                   if s < s_min.

    The condition does nothing to a particle that keeps its distance, so
    water the pressure holds (hydrostatic water on a floor sits at s = dx) is
    left alone.  The normals are found once, from the first neighbour
    list: the outward direction -grad C_w of the colour of what does not
    move, C = sum_b V_b W_wb over walls and clamped solid particles, taken
    along the lattice: n_w is the unit vector from the neighbour that does
    not move within 1.5 dx best aligned with -grad C_w to w (exact on a lattice's flat faces; next to a concave
    corner -grad C leans by up to 20 degrees, which would push the corner's
    water off at the start).  Face particles: |grad C_w| at least half the
    wall's largest.  A moving wall (movingWall) moves rigidly without
    rotating, so its normals hold; the condition uses each wall particle's
    current position and velocity, and is to be listed after the motion.

    faceDistance is 0.25 by default, not 0.5 (the rest lattice's first
    layer, s = dx): at 0.5 the first layer of water can give nothing to an
    impact while the pressure equation, whose wall rows do not know the
    condition, lets the next layer come on, so that layer is squeezed onto
    it (closest water pairs 0.34 dx at the first layer in the elastic
    baffle's sloshing at b/4, 0.39 dx in the closed dam break at L/40,
    where 0.25 keeps them above 0.4 dx).

    Every wall material has this condition: the scene adds one
    (named after the material) for each rigidWall material that no
    condition of type wall names.

    A moving solid particle touching the face has its approach removed
    in the same way after the correction, and in each of the solids'
    sub-steps (Foam::solidSubcycle, after the kick, sub-step dt_s) the
    approach that would take it past the face in that sub-step,

        u_a += (v_min - v_n) n_w   if v_n < v_min,
        v_n = (u_a - u_w) . n_w,   v_min = min((s_min - s)/dt_s, 0),

    (nothing pushes out), so a solid meets a wall as a kinematic contact: the particles at the face stop, the rest
    of the body is stopped by the stress this compression builds (the
    solid's velocity gradient sees the stop).  A solid particle touches
    the face at its volume's edge, s_min = dx, whatever faceDistance is.  Its positions are not
    moved: a hypoelastic solid's stress integrates its velocity
    gradient, so a position moved out of the wall would leave the solid
    squashed without stress (an elastic block thrown at a floor at 0.5
    m/s stayed 27 % shorter, at rest).

Usage
    \verbatim
    boundaryConditions
    {
        tankWalls
        {
            type          wall;
            material      walls;       // or shape tank;
            faceDistance  0.25;        // [dx]
        }
    }
    \endverbatim

    \table
        Property     | Description                              | Required | Default
        type         | wall                                     | yes      |
        shape        | name of a shape of 'geometry'            | one of   |
        material     | name of a rigidWall material             | one of   |
        faceDistance | closest approach of a water centre to the face [dx], in [0, 0.5] | no | 0.25
        noPenetration | the condition on (false: the wall acts through the pressure equation only) | no | true
    \endtable
    Every particle selected must be a wall particle (kind WALL).

    References:
    \verbatim
        Kruisbrink, A., Korzilius, S., Pearce, F., Morvan, H. (2018). SPH
            particle collisions for the reduction of particle clustering,
            interface stabilisation and wall modelling. J. Appl. Math.
            Phys., 6, 1860-1882 (the kinematic wall condition).
        Adami, S., Hu, X.Y., Adams, N.A. (2012). A generalized wall
            boundary condition for smoothed particle hydrodynamics.
            J. Comput. Phys., 231, 7057-7075 (walls as particle layers).
    \endverbatim

See also
    Foam::sphBoundary
    Foam::sphBoundaries::movingWall
    Foam::sphEffects::particleCollisions
    Foam::solidSubcycle

SourceFiles
    wall.C

\*---------------------------------------------------------------------------*/

#ifndef sphBoundaries_wall_H
#define sphBoundaries_wall_H

#include "sphBoundary.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphBoundaries
{

class wall
:
    public sphBoundary
{
    // Private Data

        //- Closest approach of a water centre to the face [dx]
        scalar faceDistance_;

        //- Is the condition on?
        bool on_;

        //- Outward unit normal of each face particle (zero elsewhere),
        //  found at the first call
        mutable vectorField normal_;

        //- Positions moved out to the face so far (a particle in a corner
        //  counts once per wall)
        mutable label nMoved_;


    // Private Member Functions

        //- Find the face particles and their normals (at the first call;
        //  later calls return at once)
        void findNormals
        (
            const sphParticles& particles,
            const neighbourList& nbrs
        ) const;

        //- Visit each face particle w of this wall (positions xw) that a
        //  particle a at xa is in front of: f(w, s, n_w)
        template<class Visit>
        inline void forFaces
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const vectorField& xw,
            const label a,
            const vector& xa,
            const Visit& visit
        ) const;

        //- Visit each (a, face particle w) pair of this wall with a in
        //  front of w: f(a, w, s, n_w), a a fluid particle or (solids)
        //  also a moving solid one; positions x as they are then
        template<class Visit>
        void forFacePairs
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const vectorField& x,
            const bool solids,
            const Visit& visit
        ) const;


public:

    //- Runtime type information
    TypeName("wall");


    // Constructors

        wall
        (
            const word& name,
            const dictionary& dict,
            const dictionary& geometryDict,
            const sphMaterialList& materials
        );


    //- Destructor
    virtual ~wall() = default;


    // Member Functions

        //- Refuse particles that are not walls
        virtual void checkSelection(const sphParticles& particles) const;

        virtual void describe(Ostream& os) const;

        virtual wordList keys() const
        {
            return joinKeys
            (
                sphBoundary::keys(), {"faceDistance", "noPenetration"}
            );
        }

        //- The approach of particles touching the face removed
        virtual void constrainVelocity
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const scalar t,
            vectorField& U
        ) const;

        //- Particles inside faceDistance moved out to it, their approach
        //  removed
        virtual void constrainPositions
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const scalar t,
            vectorField& x,
            vectorField& U
        ) const;

        //- The approach of sub-cycled solid particles touching the face
        //  removed in each sub-step (the contact of solids and walls)
        virtual void constrainSolidVelocity
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const labelList& map,
            const scalar dt,
            const vectorField& xs,
            vectorField& Us
        ) const;

        //- Positions moved out to the face so far
        label nMoved() const { return nMoved_; }
};

} // End namespace sphBoundaries
} // End namespace Foam

#endif

// ************************************************************************* //
