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
    Foam::sphEffect

Description
    Abstract base of the physical effects a scene may call for (run-time
    selectable): gravity (eq. 25), viscosity (eq. 26), XSPH (eq. 35), ...
    Only the effects named in the case's 'effects' sub-dictionary are built,
    so a scene pays for nothing else.  An effect acts through hooks of the
    projection step, each a whole particle loop (no virtual call per pair):

      - addBodyAcceleration:  first prediction step (eq. 25)
      - addAcceleration:      second prediction step (eqs. 26-28), from the
                              velocity after the body force
      - smoothVelocity:       after the pressure correction (eq. 35)
      - shiftPositions:       after the position update (particle shifting)
      - maxDeltaT:            its own time-step bound

    Dictionary (sphProperties):
    \verbatim
    effects
    {
        gravity   { g (0 -9.81 0); }
        viscosity { }
        XSPH      { coefficient 0.5; }
    }
    \endverbatim

SourceFiles
    sphEffect.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffect_H
#define sphEffect_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"
#include "sphMaterialList.H"

namespace Foam
{

class neighbourList;

class sphEffect
{
protected:

    const word name_;
    const dictionary dict_;
    const sphMaterialList& materials_;

public:

    TypeName("sphEffect");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphEffect,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const sphMaterialList& materials
        ),
        (name, dict, materials)
    );

    sphEffect
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    sphEffect(const sphEffect&) = delete;
    void operator=(const sphEffect&) = delete;

    //- Select by the entry's keyword (or its 'type' entry)
    static autoPtr<sphEffect> New
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~sphEffect() = default;

    const word& name() const { return name_; }

    //- What the effect does and why it is on, for the start-up log
    virtual void describe(Ostream& os) const = 0;

    //- The keys of its dictionary (the type adds its own)
    virtual wordList keys() const
    {
        return wordList({"type"});
    }

    //- At the start of a step, with the neighbours of x^n: update the
    //  particles' own state (the solid's deviatoric stress)
    virtual void updateState
    (
        sphParticles& particles,
        const neighbourList& nbrs,
        const scalar dt
    ) const
    {}

    //- First prediction step: body accelerations (moving particles) at
    //  time t (the start of the step or sub-step)
    virtual void addBodyAcceleration
    (
        const sphParticles& particles,
        const scalar t,
        vectorField& a
    ) const
    {}

    //- Second prediction step: accelerations from neighbours
    virtual void addAcceleration
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vectorField& U,
        vectorField& a
    ) const
    {}

    //- After the correction: change the velocity itself (particle
    //  collisions), at the intermediate positions the neighbours hold
    virtual void correctVelocity
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        vectorField& U
    ) const
    {}

    //- After the correction: add a smoothing to the advection velocity
    virtual void smoothVelocity
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vectorField& U,
        vectorField& Uadvect
    ) const
    {}

    //- After the step: add a position correction (particle shifting)
    //  computed at the intermediate positions the neighbours hold
    virtual void shiftPositions
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const labelList& freeSurface,
        const scalar dt,
        vectorField& shift
    ) const
    {}

    //- Does this effect shift positions?
    virtual bool shifts() const { return false; }

    //- At the end of the step, after shifting: move positions that break
    //  a geometric constraint (water inside a wall) back onto it, using
    //  the neighbours of the intermediate positions
    virtual void constrainPositions
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        vectorField& x
    ) const
    {}

    //- Does this effect act on solids only (then solidSubcycle runs it in
    //  the solid's sub-steps, not in the fluid step)?
    virtual bool solidOnly() const { return false; }

    //- Largest stable time step of this effect (GREAT if none)
    virtual scalar maxDeltaT(const sphParticles&, const scalar h) const
    {
        return GREAT;
    }

    //- What the effect did over the run, for the end-of-run summary (one
    //  line, nothing if it has nothing to count)
    virtual void report(Ostream&) const
    {}
};

} // End namespace Foam

#endif
