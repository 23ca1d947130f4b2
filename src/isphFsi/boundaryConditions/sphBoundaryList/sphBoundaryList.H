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
    Foam::sphBoundaryList

Description
    The boundary conditions of a scene, owned in one list, each hook of the
    step called once per condition in the list's order (the order of the
    'boundaryConditions' sub-dictionary of sphProperties), then a wall
    condition (Foam::sphBoundaries::wall, named after the material) for
    each rigidWall material that no condition of type wall holds: every
    wall keeps the water out by default.  The hooks of one step
    from t^n to t^{n+1}, in the order isphProjection calls them, beside the
    effects' (Foam::sphEffectList):

      1. beginStep              t^n     before the neighbours of x^n
         (effects: updateState, addBodyAcceleration, addAcceleration)
      2. prescribeIntermediate  t^{n+1} before the neighbours of x* and
                                        the pressure equation
         (pressure equation and gradient; effects: correctVelocity)
      3. constrainVelocity      t^{n+1} after the velocity correction
         (effects: smoothVelocity, shiftPositions, constrainPositions)
      4. constrainPositions     t^{n+1} last, so that the conditions win

    and in each sub-step of sub-cycled solids (Foam::solidSubcycle)
      S. constrainSolidVelocity         after the sub-step's kick

    and maxDeltaT(t^n), the smallest bound of the conditions, before the
    step.  The particles of each condition are selected (select) once they
    exist: generated, or read back at a restart.

Usage
    \verbatim
    boundaryConditions
    {
        piston { type movingWall; shape piston; motion sine; ... }
    }
    \endverbatim
    Each entry is a condition with its 'type' (see Foam::sphBoundary).

See also
    Foam::sphBoundary
    Foam::sphEffectList
    Foam::isphProjection

SourceFiles
    sphBoundaryList.C

\*---------------------------------------------------------------------------*/

#ifndef sphBoundaryList_H
#define sphBoundaryList_H

#include "sphBoundary.H"
#include "PtrList.H"

namespace Foam
{

class sphBoundaryList
:
    public PtrList<sphBoundary>
{
    // Private Member Functions

        //- A wall condition (named after the material) for each rigidWall
        //  material that no condition of type wall holds
        void addWalls
        (
            const dictionary& geometryDict,
            const sphMaterialList& materials
        );

public:

    // Constructors

        //- Build the conditions of bcDict (may be empty); logs them
        sphBoundaryList
        (
            const dictionary& bcDict,
            const dictionary& geometryDict,
            const sphMaterialList& materials
        );

        sphBoundaryList(const sphBoundaryList&) = delete;
        void operator=(const sphBoundaryList&) = delete;


    // Member Functions

        //- Select the particles of each condition; logs their number
        void select(const sphParticles& particles, const label nLayers);

        //- The smallest step bound below dt of the conditions from t,
        //  naming the limiting condition in limiter
        scalar maxDeltaT
        (
            const sphParticles& particles,
            const scalar h,
            const scalar t,
            const scalar dt,
            word& limiter
        ) const;

        // The hooks (see Foam::sphBoundary), each condition in turn

            void beginStep(sphParticles& particles, const scalar t) const;

            void prescribeIntermediate
            (
                sphParticles& particles,
                const scalar t
            ) const;

            void constrainVelocity
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                const scalar t,
                vectorField& U
            ) const;

            void constrainPositions
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                const scalar t,
                vectorField& x,
                vectorField& U
            ) const;

            void constrainSolidVelocity
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                const labelList& map,
                const scalar dt,
                const vectorField& xs,
                vectorField& Us
            ) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
