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
    Foam::sphEffects::shiftingEffect

Description
    What the particle-shifting laws share (particleShifting,
    repulsiveShifting): their two entries, the check of them, and the two
    steps every law ends with for a fluid particle:

        dr -> dr - (dr . n) n,   n = grad C/|grad C|  (at the free surface)
        dr -> dr min(1, maxShift dx/|dr|)

    A law derives from it, reads nothing else and implements
    shiftPositions.

Usage
    \table
        Property    | Description                     | Required | Default
        coefficient | the law's coefficient, >= 0     | no       | the law's
        maxShift    | largest shift, a fraction of dx | no       | 0.1
    \endtable

See also
    Foam::sphEffects::particleShifting
    Foam::sphEffects::repulsiveShifting

SourceFiles
    shiftingEffect.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_shiftingEffect_H
#define sphEffects_shiftingEffect_H

#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphEffects
{

class shiftingEffect
:
    public sphEffect
{
protected:

    //- The law's coefficient (entry coefficient)
    const scalar coefficient_;

    //- Largest shift, a fraction of dx (entry maxShift)
    const scalar maxShift_;

    //- The tangential part of dr to a surface of outward gradient gradC
    static vector tangential(const vector& dr, const vector& gradC)
    {
        const scalar g = mag(gradC);
        if (g <= VSMALL) return dr;
        const vector n(gradC/g);
        return dr - (dr & n)*n;
    }

    //- dr limited to length cap
    static vector limited(const vector& dr, const scalar cap)
    {
        const scalar d = mag(dr);
        return d > cap ? dr*(cap/d) : dr;
    }

public:

    shiftingEffect
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials,
        const scalar defaultCoefficient
    );

    virtual ~shiftingEffect() = default;

    virtual wordList keys() const
    {
        return joinKeys(sphEffect::keys(), {"coefficient", "maxShift"});
    }

    virtual bool shifts() const { return true; }
};

} // End namespace sphEffects
} // End namespace Foam

#endif

// ************************************************************************* //
