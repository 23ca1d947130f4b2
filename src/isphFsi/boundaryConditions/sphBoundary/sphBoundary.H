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
    Foam::sphBoundary

Description
    Abstract base of the boundary conditions of a scene (run-time
    selectable by 'type'): a condition acts on the particles of one named
    shape of the geometry, or of one material, and prescribes or
    constrains their state.  A particle of shape s is one whose initial
    position x0 lies inside s and inside no shape listed after s (the
    particle generator's rule: the last shape owns a site), so the set is
    found again at a restart.

    The hooks, each a whole loop over the condition's own particles (no
    virtual call per pair), in the order the step calls them for a step
    from t^n to t^{n+1} = t^n + dt (see Foam::sphBoundaryList):

      1. beginStep             at t^n, before the neighbours of x^n:
                               prescribed x^n and u^n
      2. prescribeIntermediate after the prediction (eqs. 25-29), before
                               the neighbours of x* and the pressure
                               equation: prescribed x*, u at t^{n+1} (the
                               velocity the pressure equation's source
                               sum_j V_j (u_i - u_j).grad W_ij sees)
      3. constrainVelocity     after the pressure correction (and the
                               effects' velocity corrections), at t^{n+1}
      4. constrainPositions    at the end of the step, after shifting and
                               the effects' constraints, at t^{n+1}

    and, for sub-cycled solids (Foam::solidSubcycle), in each sub-step:

      S. constrainSolidVelocity after the sub-step's kick, before its
                               advection: the solids' own sub-cloud
                               (xs, us; solid s is particle map[s] of
                               the cloud), the neighbours of the step

    and maxDeltaT(t^n), its own time-step bound, before the step.

Usage
    \verbatim
    boundaryConditions
    {
        piston
        {
            type    movingWall;
            shape   piston;        // or: material paddle;
            ...                    // entries of the type
        }
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | type of condition (e.g. movingWall)  | yes      |
        shape    | name of a shape of 'geometry'        | one of   |
        material | name of a material of 'materials'    | one of   |
    \endtable

See also
    Foam::sphBoundaryList
    Foam::sphBoundaries::movingWall
    Foam::sphEffect

SourceFiles
    sphBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef sphBoundary_H
#define sphBoundary_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"
#include "sphMaterialList.H"

namespace Foam
{

class neighbourList;

class sphBoundary
{
    // Private Data

        //- Name of the shape acted on (empty: a material)
        word shape_;

        //- Index of the material acted on (-1: a shape)
        label material_;

        //- The geometry sub-dictionary of sphProperties (the shapes)
        const dictionary& geometry_;


protected:

    // Protected Data

        const word name_;
        const dictionary dict_;
        const sphMaterialList& materials_;

        //- Indices of the particles acted on (set by select)
        labelList ids_;


    // Protected Member Functions

        //- Refuse a selection with particles that are not walls (kind
        //  WALL); what: what the condition does, for the message
        void requireWalls
        (
            const sphParticles& particles,
            const char* what
        ) const;


public:

    //- Runtime type information
    TypeName("sphBoundary");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphBoundary,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const dictionary& geometryDict,
            const sphMaterialList& materials
        ),
        (name, dict, geometryDict, materials)
    );


    // Constructors

        //- Read and check the entries (shape or material)
        sphBoundary
        (
            const word& name,
            const dictionary& dict,
            const dictionary& geometryDict,
            const sphMaterialList& materials
        );

        sphBoundary(const sphBoundary&) = delete;
        void operator=(const sphBoundary&) = delete;


    // Selectors

        //- Select by the 'type' entry (FatalIOError naming it if unknown)
        static autoPtr<sphBoundary> New
        (
            const word& name,
            const dictionary& dict,
            const dictionary& geometryDict,
            const sphMaterialList& materials
        );


    //- Destructor
    virtual ~sphBoundary() = default;


    // Member Functions

        const word& name() const { return name_; }
        const dictionary& dict() const { return dict_; }

        //- The particles acted on
        const labelList& ids() const { return ids_; }

        //- The material acted on (-1: a shape)
        label material() const { return material_; }

        //- The shape acted on (empty: a material)
        const word& shape() const { return shape_; }

        //- What it acts on, for the log: "shape piston" or "material walls"
        string target() const;

        //- Find the particles acted on, once the particles exist (generated
        //  or read back); refuses an empty set.  nLayers as for the shapes
        void select(const sphParticles& particles, const label nLayers);

        //- Check the particles selected (e.g. their kind); FatalIOError
        virtual void checkSelection(const sphParticles& particles) const
        {}

        //- What the condition does, for the start-up log (one line)
        virtual void describe(Ostream& os) const = 0;

        //- The keys of its dictionary (the type adds its own)
        virtual wordList keys() const
        {
            return wordList({"type", "shape", "material"});
        }


        // Hooks (see Description for when each is called)

            //- 1. The prescribed state at the start of the step, time t^n
            virtual void beginStep(sphParticles&, const scalar t) const
            {}

            //- 2. The prescribed intermediate state (x*, u) at t^{n+1}
            virtual void prescribeIntermediate
            (
                sphParticles&,
                const scalar t
            ) const
            {}

            //- 3. Constrain the corrected velocity at t^{n+1}
            virtual void constrainVelocity
            (
                const sphParticles&,
                const neighbourList&,
                const scalar t,
                vectorField& U
            ) const
            {}

            //- 4. Constrain the final positions at t^{n+1} (and the
            //  velocities that go with them: the solids' sub-steps have
            //  moved them since 3)
            virtual void constrainPositions
            (
                const sphParticles&,
                const neighbourList&,
                const scalar t,
                vectorField& x,
                vectorField& U
            ) const
            {}

            //- S. Constrain the velocity of the sub-cycled solids in a
            //  sub-step: Us of the sub-cloud at positions xs, solid s
            //  being particle map[s] of particles (whose neighbours nbrs
            //  are those of the step)
            virtual void constrainSolidVelocity
            (
                const sphParticles&,
                const neighbourList&,
                const labelList& map,
                const scalar dt,
                const vectorField& xs,
                vectorField& Us
            ) const
            {}

            //- Largest stable time step from t (GREAT if none)
            virtual scalar maxDeltaT
            (
                const sphParticles&,
                const scalar h,
                const scalar t
            ) const
            {
                return GREAT;
            }
};

} // End namespace Foam

#endif

// ************************************************************************* //
