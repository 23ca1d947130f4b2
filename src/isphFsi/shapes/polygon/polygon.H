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
    Foam::sphShapes::polygon

Description
    General simple polygon in the x-y plane (2D), given by its vertices in
    order; inside by the even-odd rule.

Usage
    \verbatim
    geometry
    {
        ramp
        {
            type polygon; points ((0 0 0) (1 0 0) (1 0.2 0)); material walls;
        }
    }
    \endverbatim

    \table
        Property | Description                       | Required | Default
        type     | Type name: polygon                | yes      |
        points   | vertices in order [m], at least 3 | yes      |
    \endtable
    with the entries common to every shape (sphShape).

See also
    Foam::sphShape

SourceFiles
    polygon.C

\*---------------------------------------------------------------------------*/

#ifndef sphShapes_polygon_H
#define sphShapes_polygon_H

#include "sphShape.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphShapes
{

class polygon
:
    public sphShape
{
    const List<point> points_;

    //- Distance from p to segment a-b in the x-y plane
    static scalar segDist(const point& p, const point& a, const point& b);

public:

    TypeName("polygon");

    polygon
    (
        const word& name,
        const dictionary& dict,
        const scalar dx,
        const label nLayers
    );

    virtual ~polygon() = default;

    virtual wordList keys() const
    {
        return joinKeys(sphShape::keys(), {"points"});
    }

    virtual boundBox bounds() const;

    virtual inside test(const point& p, const label nDim, const scalar tol)
        const;
};

} // End namespace sphShapes
} // End namespace Foam

#endif
