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
    Foam::sphEffectList

Description
    The effects a scene calls for, owned in one list, each hook of the step
    called once per effect in the list's order.  The list is built from the
    'effects' sub-dictionary of sphProperties (in the order written there),
    and a scene with a solid gets solidStress appended if it names none.
    The hooks of one step, in the order the step calls them:

      1. updateState          the particles' own state at x^n
      2. addBodyAcceleration  first prediction (seed paper eq. 25)
      3. addAcceleration      second prediction, from u* (eqs. 26-28)
      4. correctVelocity      after the pressure correction (collisions)
      5. smoothVelocity       advection velocity (eq. 35)
      6. shiftPositions       position shift, each shifter in turn
      7. constrainPositions   positions back onto geometric constraints

    and maxDeltaT, the smallest step bound of the effects, before the step.
    When the solids are sub-cycled (fsi/solidSubcycle), the solid-only
    effects leave the fluid step (hooks 1 and 3 and the step bound) and run
    in the solid's sub-steps.

Usage
    \verbatim
    effects
    {
        gravity   { g (0 -9.81 0); }
        viscosity { }
    }
    \endverbatim
    Each entry is an effect: its keyword is its type unless it has a
    'type' entry (see Foam::sphEffect).

See also
    Foam::sphEffect
    Foam::isphProjection
    Foam::solidSubcycle

SourceFiles
    sphEffectList.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffectList_H
#define sphEffectList_H

#include "sphEffect.H"
#include "PtrList.H"

namespace Foam
{

class sphEffectList
:
    public PtrList<sphEffect>
{
public:

    //- Which step a hook is called from
    enum class stepKind { fluid, solid };

private:

    //- Are solid-only effects run by the solid's sub-steps?
    bool subcycled_;

    //- Work field of the shifts
    mutable vectorField shift_;

    //- Does effect e run in a step of kind k?
    bool runsIn(const label e, const stepKind k) const
    {
        return k == stepKind::solid || !(subcycled_ && operator[](e).solidOnly());
    }

public:

    // Constructors

        //- Build the effects named in effectsDict; with a solid, append
        //  solidStress if not named.  Logs what is built and what is not
        sphEffectList
        (
            const dictionary& effectsDict,
            const sphMaterialList& materials,
            const bool hasSolid
        );

        sphEffectList(const sphEffectList&) = delete;
        void operator=(const sphEffectList&) = delete;


    // Member Functions

        //- Solid-only effects are run by the solid's sub-steps
        void setSubcycled(const bool s) { subcycled_ = s; }

        //- The smallest step bound below dt of the effects of the fluid
        //  step, naming the limiting effect in limiter; the bound of the
        //  sub-cycled solid-only effects in dtSolid (GREAT if none)
        scalar maxDeltaT
        (
            const sphParticles& particles,
            const scalar h,
            const scalar dt,
            word& limiter,
            scalar& dtSolid
        ) const;

        // The hooks (see Foam::sphEffect), each effect in turn

            void updateState
            (
                sphParticles& particles,
                const neighbourList& nbrs,
                const scalar dt,
                const stepKind k
            ) const;

            void addBodyAcceleration
            (
                const sphParticles& particles,
                const scalar t,
                vectorField& a
            ) const;

            void addAcceleration
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                const vectorField& U,
                vectorField& a,
                const stepKind k
            ) const;

            void correctVelocity
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                vectorField& U
            ) const;

            void smoothVelocity
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                const vectorField& U,
                vectorField& Uadvect
            ) const;

            //- x += the shift of each shifting effect, one after another
            void shiftPositions
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                const labelList& freeSurface,
                const scalar dt,
                vectorField& x
            ) const;

            void constrainPositions
            (
                const sphParticles& particles,
                const neighbourList& nbrs,
                vectorField& x
            ) const;

        //- Each effect's end-of-run count
        void report(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
