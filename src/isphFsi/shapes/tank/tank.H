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
    Foam::sphShapes::tank

Description
    Walls of a rectangular tank (box) between min and max: layers of
    particles outside the inner box on every side except those named open
    (left, right, bottom, top, back, front).  The number of layers defaults
    to what the kernel support needs, ceil(support/dx).

Usage
    \verbatim
    geometry
    {
        tank { type tank; min (0 0 0); max (0.584 1.2 0); material walls; }
    }
    \endverbatim

    \table
        Property | Description                 | Required | Default
        type     | Type name: tank             | yes      |
        min      | inner box, lower corner [m] | yes      |
        max      | inner box, upper corner [m] | yes      |
        open     | sides without walls (words) | no       | ()
        layers   | wall layers, >= 1           | no       | ceil(support/dx)
    \endtable
    with the entries common to every shape (sphShape).

See also
    Foam::sphShape
    Foam::sphMaterials::rigidWall

SourceFiles
    tank.C

\*---------------------------------------------------------------------------*/

#ifndef sphShapes_tank_H
#define sphShapes_tank_H

#include "sphShape.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphShapes
{

class tank
:
    public sphShape
{
    point min_;
    point max_;
    point outerMin_;
    point outerMax_;
    label layers_;

public:

    TypeName("tank");

    tank
    (
        const word& name,
        const dictionary& dict,
        const scalar dx,
        const label nLayers
    );

    virtual ~tank() = default;

    virtual wordList keys() const
    {
        return joinKeys(sphShape::keys(), {"min", "max", "open", "layers"});
    }

    virtual boundBox bounds() const;

    virtual inside test(const point& p, const label nDim, const scalar tol)
        const;
};

} // End namespace sphShapes
} // End namespace Foam

#endif
