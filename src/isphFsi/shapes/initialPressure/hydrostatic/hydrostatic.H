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
    Foam::initialPressures::hydrostatic

Description
    The hydrostatic pressure of a material of density rho0 under gravity g,

        p0(x) = p + rho0 g . (x - level),

    zero (plus p) at the free surface through the point level, rising with
    depth: with g = (0 -9.81 0), p0 = p + rho0 9.81 (y_level - y).

Usage
    \verbatim
    initialPressure
    {
        type        hydrostatic;
        g           (0 -9.81 0);    // m/s^2
        level       (0 0.5 0);      // m, a point of the free surface
        p           0;              // Pa, optional: the pressure there
    }
    \endverbatim

    \table
        Property | Description                            | Required | Default
        type     | hydrostatic                                  | yes      |
        g        | gravity [m/s^2]                        | yes      |
        level    | a point of the free surface [m]        | yes      |
        p        | the pressure at the surface [Pa]       | no       | 0
    \endtable

See also
    Foam::initialPressure

SourceFiles
    hydrostatic.C

\*---------------------------------------------------------------------------*/

#ifndef initialPressures_hydrostatic_H
#define initialPressures_hydrostatic_H

#include "initialPressure.H"

namespace Foam
{
namespace initialPressures
{

class hydrostatic
:
    public initialPressure
{
    const vector g_;
    const point level_;
    const scalar p_;

public:

    TypeName("hydrostatic");

    hydrostatic(const word& shape, const dictionary& dict);

    virtual ~hydrostatic() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialPressure::keys(), {"g", "level", "p"});
    }

    virtual tmp<scalarField> value
    (
        const vectorField& x,
        const scalar rho0
    ) const;
};

} // End namespace initialPressures
} // End namespace Foam

#endif

// ************************************************************************* //
