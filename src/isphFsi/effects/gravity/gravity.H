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

        u* = u^n + g dt

    on every moving particle (fluid and solid).  Time-step bound

        dt <= deltaTFactor sqrt(h / |g|).

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        gravity { g (0 -9.81 0); }
    }
    \endverbatim

    \table
        Property     | Description                   | Required | Default
        type         | Type name: gravity            | no       | name
        g            | acceleration [m/s^2]          | yes      |
        deltaTFactor | factor of the time-step bound | no       | 0.03
    \endtable
    (type defaults to the entry's name.)

    Why the default bound: doc/developer/classNotes/gravity.md.

See also
    Foam::sphEffect
    doc/theory/scheme.md

SourceFiles
    gravity.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_gravity_H
#define sphEffects_gravity_H

#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphEffects
{

class gravity
:
    public sphEffect
{
    vector g_;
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
        return joinKeys(sphEffect::keys(), {"g", "deltaTFactor"});
    }

    virtual void addBodyAcceleration
    (
        const sphParticles& particles,
        vectorField& a
    ) const;

    virtual scalar maxDeltaT(const sphParticles&, const scalar h) const;
};

} // End namespace sphEffects
} // End namespace Foam

#endif
