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
    Foam::sphShape

Description
    Abstract base of the shapes that a scene is built from (run-time
    selectable).  A shape owns a region of space, a material, an initial
    velocity and a flag 'fixed' (clamped particles that never move).

    The particle generator paints all shapes onto one lattice of spacing dx
    in the order they are listed: a site inside several shapes belongs to
    the last one.  A site on a shape's boundary (within 1e-6 dx) cannot be
    given to a side and is refused; move the shape by dx/2.

    The initial velocity of its moving particles is an initialVelocity
    field (run-time selectable: uniform, linearStrain, rigidRotation,
    cantileverMode, expression; see Foam::initialVelocity); the entry U is
    short for a uniform one.  The initial pressure of its particles is an
    initialPressure field (uniform, hydrostatic, expression; see
    Foam::initialPressure), zero without the entry.

Usage
    In the geometry sub-dictionary of constant/sphProperties:
    \verbatim
    geometry
    {
        column
        {
            type      box;           // polygon, annulus, tank
            material  water;
            fixed     false;         // optional
            U         (0 0 0);       // optional, m/s
            ...                      // shape parameters
        }
        plate
        {
            type      box;
            ...
            initialVelocity
            {
                type        cantileverMode;
                root        (0 0 0);  axis (1 0 0);  direction (0 1 0);
                length      0.2;  kL 1.87510407;  tipVelocity 2.85;
            }
        }
    }
    \endverbatim

    \table
        Property        | Description                    | Required | Default
        type            | box, tank, annulus, polygon    | yes      |
        material        | a name from materials          | yes      |
        fixed           | clamped particles              | no       | false
        U               | uniform initial velocity [m/s] | no       | (0 0 0)
        initialVelocity | a Foam::initialVelocity dict   | no       | U
        initialPressure | a Foam::initialPressure dict   | no       | p = 0
    \endtable
    (give U or initialVelocity, not both.)

See also
    Foam::particleGenerator
    Foam::initialVelocity
    Foam::sphShapes::box
    Foam::sphShapes::tank
    Foam::sphShapes::annulus
    Foam::sphShapes::polygon

SourceFiles
    sphShape.C

\*---------------------------------------------------------------------------*/

#ifndef sphShape_H
#define sphShape_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "boundBox.H"
#include "initialVelocity.H"
#include "initialPressure.H"

namespace Foam
{

class sphShape
{
public:

    //- Result of a point test
    enum inside { OUTSIDE = 0, INSIDE = 1, ON_BOUNDARY = 2 };

protected:

    const word name_;
    const dictionary dict_;
    const word material_;
    const bool fixed_;

    //- The initial velocity field (entry initialVelocity, or U)
    autoPtr<initialVelocity> U0_;

    //- The initial pressure field (entry initialPressure; none: zero)
    autoPtr<initialPressure> p0_;

    //- Classify a signed distance (negative inside) against tol
    static inside classify(const scalar dist, const scalar tol)
    {
        return dist < -tol ? INSIDE : (dist > tol ? OUTSIDE : ON_BOUNDARY);
    }

    //- Distance-like measure of p to the box lo-hi (max-norm, negative
    //  inside), over the first nDim components
    static scalar boxDist
    (
        const point& p, const point& lo, const point& hi, const label nDim
    )
    {
        scalar d = -GREAT;
        for (label c = 0; c < nDim; ++c)
        {
            d = Foam::max(d, Foam::max(lo[c] - p[c], p[c] - hi[c]));
        }
        return d;
    }

public:

    TypeName("sphShape");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphShape,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const scalar dx,
            const label nLayers
        ),
        (name, dict, dx, nLayers)
    );

    sphShape(const word& name, const dictionary& dict);

    sphShape(const sphShape&) = delete;
    void operator=(const sphShape&) = delete;

    //- Select; nLayers is the number of wall layers the kernel needs
    static autoPtr<sphShape> New
    (
        const word& name,
        const dictionary& dict,
        const scalar dx,
        const label nLayers
    );

    virtual ~sphShape() = default;

    const word& name() const { return name_; }
    const dictionary& dict() const { return dict_; }
    const word& material() const { return material_; }
    bool fixed() const { return fixed_; }
    //- Initial velocity at the points x (of the shape's moving particles)
    tmp<vectorField> U(const vectorField& x) const { return U0_->value(x); }

    //- Initial pressure at the points x of its material (density rho0);
    //  zero without an initialPressure entry
    tmp<scalarField> p(const vectorField& x, const scalar rho0) const
    {
        return
            p0_.valid()
          ? p0_->value(x, rho0)
          : tmp<scalarField>::New(x.size(), Zero);
    }

    //- The keys of its dictionary (the type adds its own)
    virtual wordList keys() const
    {
        return wordList
        ({
            "type", "material", "fixed", "U", "initialVelocity",
            "initialPressure"
        });
    }

    //- Bounding box of the region
    virtual boundBox bounds() const = 0;

    //- Classify point p (only the first nDim components are used)
    virtual inside test(const point& p, const label nDim, const scalar tol)
        const = 0;
};

} // End namespace Foam

#endif
