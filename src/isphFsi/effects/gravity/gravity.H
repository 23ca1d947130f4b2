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
    Foam::sphEffects::gravity

Description
    Uniform body force, the first prediction step (seed paper eq. 25):

        u* = u^n + g(t^n) dt,   g(t) = r(t) g

    on every moving particle (fluid and solid), at the start t^n of the
    step (of each sub-step for sub-cycled solids).  r(t) = 1 unless a ramp
    is given: any Function1 of time, e.g. OpenFOAM's quarterCosineRamp
    (0 before start, 1 after start + duration), which lets a case start
    from rest without the shock of gravity switched on at once (a clamped
    solid under still water: a load applied at once overshoots to twice
    its static deflection, one ramped over several periods of the solid
    does not).  Time-step bound (with the full g)

        dt <= deltaTFactor sqrt(h / |g|).

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        gravity
        {
            g       (0 -9.81 0);
            ramp    { type quarterCosineRamp; start 0; duration 0.2; }
        }
    }
    \endverbatim

    \table
        Property     | Description                   | Required | Default
        type         | Type name: gravity            | no       | name
        g            | acceleration [m/s^2]          | yes      |
        ramp         | r(t), a Function1 of time [s] | no       | 1
        deltaTFactor | factor of the time-step bound | no       | 0.03
    \endtable
    (type defaults to the entry's name.)

    Why the default bound: doc/developer/classNotes/gravity.md.

See also
    Foam::sphEffect
    Foam::Function1Types::ramp
    doc/theory/scheme.md

SourceFiles
    gravity.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_gravity_H
#define sphEffects_gravity_H

#include "sphEffect.H"
#include "dictionaryKeys.H"
#include "Function1.H"

namespace Foam
{
namespace sphEffects
{

class gravity
:
    public sphEffect
{
    vector g_;
    //- r(t) (none: 1)
    autoPtr<Function1<scalar>> ramp_;
    scalar factor_;

public:

    TypeName("gravity");

    gravity
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~gravity() = default;

    virtual void describe(Ostream& os) const;

    virtual wordList keys() const
    {
        return joinKeys(sphEffect::keys(), {"g", "ramp", "deltaTFactor"});
    }

    virtual void addBodyAcceleration
    (
        const sphParticles& particles,
        const scalar t,
        vectorField& a
    ) const;

    virtual scalar maxDeltaT(const sphParticles&, const scalar h) const;
};

} // End namespace sphEffects
} // End namespace Foam

#endif
