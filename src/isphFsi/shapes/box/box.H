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
    Foam::sphShapes::box

Description
    Axis-aligned box between min and max (2D: x and y only): the points p
    with min < p < max in every solved direction.

Usage
    \verbatim
    geometry
    {
        water { type box; min (0 0 0); max (0.146 0.292 0); material water; }
    }
    \endverbatim

    \table
        Property | Description             | Required | Default
        type     | Type name: box          | yes      |
        min      | lower corner [m]        | yes      |
        max      | upper corner [m], > min | yes      |
    \endtable
    with the entries common to every shape (sphShape).

See also
    Foam::sphShape

SourceFiles
    box.C

\*---------------------------------------------------------------------------*/

#ifndef sphShapes_box_H
#define sphShapes_box_H

#include "sphShape.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphShapes
{

class box
:
    public sphShape
{
    const point min_;
    const point max_;


public:

    TypeName("box");

    box
    (
        const word& name,
        const dictionary& dict,
        const scalar dx,
        const label nLayers
    );

    virtual ~box() = default;

    virtual wordList keys() const
    {
        return joinKeys(sphShape::keys(), {"min", "max"});
    }

    virtual boundBox bounds() const;

    virtual inside test(const point& p, const label nDim, const scalar tol)
        const;
};

} // End namespace sphShapes
} // End namespace Foam

#endif
