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
    Foam::initialVelocities::cantileverMode

Description
    The first bending mode of a cantilever (Gray, Monaghan & Swift 2001,
    section 6):

        v(s) = V [M (cos ks - cosh ks) - N (sin ks - sinh ks)] / Q
        M = sin kL + sinh kL, N = cos kL + cosh kL,
        Q = 2 (cos kL sinh kL - sin kL cosh kL),  v(L) = V

    with s the distance from root along axis (v = 0 for s <= 0), L =
    length, k = kL/L, V = tipVelocity, along direction.

Usage
    \verbatim
    initialVelocity
    {
        type        cantileverMode;
        root        (0 0 0);  axis (1 0 0);  direction (0 1 0);
        length      0.2;  kL 1.87510407;  tipVelocity 2.85;
    }
    \endverbatim

    \table
        Property | Description          | Required | Default
        type     | cantileverMode               | yes      |
        root        | root of the cantilever [m] | yes  |
        axis        | direction of its length    | yes  |
        direction   | direction of the velocity  | yes  |
        length      | free length L [m]          | yes  |
        kL          | k L of the mode            | no   | 1.87510407
        tipVelocity | V [m/s]                    | yes  |
    \endtable

    References:
    \verbatim
        Gray, J.P., Monaghan, J.J., Swift, R.P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Engrg., 190, 6641-6662.
    \endverbatim

See also
    Foam::initialVelocity

SourceFiles
    cantileverMode.C

\*---------------------------------------------------------------------------*/

#ifndef initialVelocities_cantileverMode_H
#define initialVelocities_cantileverMode_H

#include "initialVelocity.H"

namespace Foam
{
namespace initialVelocities
{

class cantileverMode
:
    public initialVelocity
{
    const point root_;
    const vector axis_;
    const vector dir_;
    const scalar length_;
    const scalar kL_;
    const scalar tipU_;

public:

    TypeName("cantileverMode");

    cantileverMode(const word& shape, const dictionary& dict);

    virtual ~cantileverMode() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialVelocity::keys(), {"root", "axis", "direction", "length", "kL", "tipVelocity"});
    }

    virtual tmp<vectorField> value(const vectorField& x) const;
};

} // End namespace initialVelocities
} // End namespace Foam

#endif

// ************************************************************************* //
