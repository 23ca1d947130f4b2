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
    Foam::sphShapes::annulus

Description
    Annulus (ring) in the x-y plane about centre, the points with

        innerRadius < |p - centre| < outerRadius;

    innerRadius 0 gives a disc.

Usage
    \verbatim
    geometry
    {
        ring
        {
            type annulus; centre (0 0 0); innerRadius 0.03; outerRadius 0.04;
            material rubber;
        }
    }
    \endverbatim

    \table
        Property    | Description                     | Required | Default
        type        | Type name: annulus              | yes      |
        centre      | centre [m]                      | yes      |
        outerRadius | outer radius [m]                | yes      |
        innerRadius | inner radius [m], < outerRadius | no       | 0
    \endtable
    with the entries common to every shape (sphShape).

See also
    Foam::sphShape

SourceFiles
    annulus.C

\*---------------------------------------------------------------------------*/

#ifndef sphShapes_annulus_H
#define sphShapes_annulus_H

#include "sphShape.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphShapes
{

class annulus
:
    public sphShape
{
    const point centre_;
    const scalar rIn_;
    const scalar rOut_;

public:

    TypeName("annulus");

    annulus
    (
        const word& name,
        const dictionary& dict,
        const scalar dx,
        const label nLayers
    );

    virtual ~annulus() = default;

    virtual wordList keys() const
    {
        return joinKeys(sphShape::keys(), {"centre", "innerRadius", "outerRadius"});
    }

    virtual boundBox bounds() const;

    virtual inside test(const point& p, const label nDim, const scalar tol)
        const;
};

} // End namespace sphShapes
} // End namespace Foam

#endif
