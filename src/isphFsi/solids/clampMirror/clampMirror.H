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
    Foam::clampMirror

Description
    The clamped (fixed) solid particles of the solids (solidStress entry
    clamp) and, with clamp mirror, their mirror ghosts.  A clamped
    particle i within 4h of the free part is the ghost of the free
    particle j = mirror(i) at its mirror image across the clamp face,

        u_i = -u_j,      a_j -= (m_i/m_j) a_i,

    so that the stencils crossing the face see a field vanishing on it
    (exact for any linear field that does), and the force on the ghost
    acts on its image with the opposite sign (the adjoint of the ghost
    map: energy balances).  The face: the lattice plane half a spacing
    beyond the nearest free particles of the same material, normal to the
    axis closest to the direction of those particles; deeper clamped
    particles take the face of a clamped neighbour.  The mirror map is
    found once, from the initial positions x0.  A ghost carries no stress
    of its own (its strain is its image's).  With clamp zero the clamped
    particles keep zero velocity and their own stress (an O(h) root
    rotation).

Usage
    In the solidStress dictionary:
    \verbatim
    clamp       mirror;     // zero
    \endverbatim

    \table
        Property | Description      | Required | Default
        clamp    | mirror or zero   | no       | mirror
    \endtable

    Measurements of each option: doc/developer/classNotes/solidStress.md.

See also
    Foam::sphEffects::solidStress
    Foam::solidModel

SourceFiles
    clampMirror.C

\*---------------------------------------------------------------------------*/

#ifndef clampMirror_H
#define clampMirror_H

#include "dictionary.H"
#include "Enum.H"
#include "sphParticles.H"
#include "neighbourList.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class clampMirror Declaration
\*---------------------------------------------------------------------------*/

class clampMirror
{
public:

    //- Treatment of clamped particles
    enum clampType { zero, mirror };
    static const Enum<clampType> clampNames;


private:

    // Private Data

        clampType clamp_;

        //- The free particle at the mirror image of each clamped particle
        //  across its clamp face (-1: none, or not clamped)
        mutable labelList mirror_;

        //- Field with the clamped particles' ghost values (ghosted)
        mutable vectorField ghost_;

        //- Force on each ghost, passed on to its image
        mutable vectorField ghostA_;


    // Private Member Functions

        //- Is i a clamped solid particle?
        static bool clamped(const sphParticles& particles, const label i)
        {
            return particles.kind()[i] == sphParticles::SOLID
                && !particles.moves(i);
        }

        //- Is j a free solid particle of i's material?
        static bool freeOf
        (
            const sphParticles& particles,
            const label i,
            const label j
        )
        {
            return particles.kind()[j] == sphParticles::SOLID
                && particles.moves(j)
                && particles.material()[j] == particles.material()[i];
        }

        //- The face normal and position of each clamped particle with
        //  free neighbours of its material (face GREAT: none)
        void findFaces
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            vectorField& normal,
            scalarField& face
        ) const;

        //- Two sweeps give the deeper clamped particles the face of a
        //  clamped neighbour: they reach those within 4h of the free
        //  ones, all that the free particles' forces depend on
        static void spreadFaces
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            vectorField& normal,
            scalarField& face
        );

        //- mirror_ of each clamped particle with a face: the free
        //  particle of its material at its image; logs the count
        void matchImages
        (
            const sphParticles& particles,
            const vectorField& normal,
            const scalarField& face
        ) const;


public:

    // Constructors

        //- Construct from the solidStress dictionary
        explicit clampMirror(const dictionary& dict);

        clampMirror(const clampMirror&) = delete;
        void operator=(const clampMirror&) = delete;


    // Member Functions

        //- mirror or zero
        clampType clamp() const { return clamp_; }

        //- Is the mirror map found for a cloud of n particles?
        bool found(const label n) const { return mirror_.size() == n; }

        //- Find the mirror map (once, from the initial positions x0): none
        //  with clamp zero
        void find
        (
            const sphParticles& particles,
            const neighbourList& nbrs
        ) const;

        //- A map without mirrors for a cloud of n particles, unless found
        void noneUnlessFound(const label n) const;

        //- Is particle i a ghost (a clamped particle with a mirror)?
        bool ghost(const label i) const { return mirror_[i] >= 0; }

        //- Does solid particle i carry its own stress?  Not a clamped one
        //  with clamp mirror: its ghost's strain is its image's, counted
        //  there, and a deeper clamped particle would store energy from
        //  its ghost neighbours' data (about 6 % of the plate's)
        bool stressed(const sphParticles& particles, const label i) const
        {
            return particles.kind()[i] == sphParticles::SOLID
                && (clamp_ == clampType::zero || particles.moves(i));
        }

        //- f with the clamped particles' values replaced by their ghosts,
        //  minus the value at their mirror image (in work space, or f
        //  itself without the map)
        const vectorField& ghosted(const vectorField& f) const;

        //- The ghosts' accelerations, zero, for a cloud of n particles
        vectorField& ghostAcceleration(const label n) const;

        //- Pass the force on each ghost (ghostAcceleration) on to its
        //  image: a_j -= (m_i/m_j) a_i.  Each free particle is the image
        //  of at most one ghost
        void passToImages(const scalarField& m, vectorField& a) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
