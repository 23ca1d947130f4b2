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

    The initial velocity is a uniform U or, with initialVelocity
    cantileverMode, the first bending mode of a cantilever (Gray, Monaghan
    & Swift 2001, section 6):

        v(s) = V [M (cos ks - cosh ks) - N (sin ks - sinh ks)] / Q
        M = sin kL + sinh kL, N = cos kL + cosh kL,
        Q = 2 (cos kL sinh kL - sin kL cosh kL),  v(L) = V

    with s the distance from root along axis (v = 0 for s <= 0), L = length,
    V = tipVelocity, along direction.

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
        initialVelocity | cantileverMode dictionary      | no       | none
    \endtable
    In initialVelocity:
    \table
        Property    | Description                | Required | Default
        type        | cantileverMode             | yes      |
        root        | root of the cantilever [m] | yes      |
        axis        | direction of its length    | yes      |
        direction   | direction of the velocity  | yes      |
        length      | free length L [m]          | yes      |
        kL          | mode number kL             | no       | 1.87510407
        tipVelocity | V = v(L) [m/s]             | yes      |
    \endtable

    References:
    \verbatim
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
    \endverbatim

See also
    Foam::particleGenerator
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
    const vector U_;

    // Cantilever mode (tipVelocity 0: uniform U)
    point root_;
    vector axis_;
    vector dir_;
    scalar length_;
    scalar kL_;
    scalar tipU_;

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
    //- Initial velocity of a particle at p
    vector U(const point& p) const;

    //- The keys of its dictionary (the type adds its own)
    virtual wordList keys() const
    {
        return wordList({"type", "material", "fixed", "U", "initialVelocity"});
    }

    //- Bounding box of the region
    virtual boundBox bounds() const = 0;

    //- Classify point p (only the first nDim components are used)
    virtual inside test(const point& p, const label nDim, const scalar tol)
        const = 0;
};

} // End namespace Foam

#endif
