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
\*---------------------------------------------------------------------------*/
#include "sphShape.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(sphShape, 0);
    defineRunTimeSelectionTable(sphShape, dictionary);
}

Foam::sphShape::sphShape(const word& name, const dictionary& dict)
:
    name_(name),
    dict_(dict),
    material_(dict.get<word>("material")),
    fixed_(dict.getOrDefault<bool>("fixed", false)),
    U_(dict.getOrDefault<vector>("U", Zero)),
    root_(Zero),
    axis_(1, 0, 0),
    dir_(0, 1, 0),
    length_(1),
    kL_(1.875),
    tipU_(0)
{
    if (dict.isDict("initialVelocity"))
    {
        const dictionary& d = dict.subDict("initialVelocity");
        checkKeys
        (
            d,
            {"type", "root", "axis", "direction", "length", "kL", "tipVelocity"},
            "the initial velocity of shape " + name
        );
        const word t(d.get<word>("type"));
        if (t != "cantileverMode")
        {
            FatalIOErrorInFunction(d)
                << "Unknown initialVelocity type " << t
                << ", valid: (cantileverMode)" << exit(FatalIOError);
        }
        root_ = d.get<point>("root");
        axis_ = normalised(d.get<vector>("axis"));
        dir_ = normalised(d.get<vector>("direction"));
        length_ = d.get<scalar>("length");
        kL_ = d.getOrDefault<scalar>("kL", 1.87510407);
        tipU_ = d.get<scalar>("tipVelocity");
    }
}

Foam::vector Foam::sphShape::U(const point& p) const
{
    if (tipU_ == 0) return U_;
    const scalar s = (p - root_) & axis_;
    if (s <= 0) return Zero;
    const scalar k = kL_/length_, ks = k*s;
    const scalar M = std::sin(kL_) + std::sinh(kL_);
    const scalar N = std::cos(kL_) + std::cosh(kL_);
    const scalar Q =
        2*(std::cos(kL_)*std::sinh(kL_) - std::sin(kL_)*std::cosh(kL_));
    const scalar v =
        tipU_*(M*(std::cos(ks) - std::cosh(ks)) - N*(std::sin(ks) - std::sinh(ks)))/Q;
    return v*dir_;
}

Foam::autoPtr<Foam::sphShape> Foam::sphShape::New
(
    const word& name,
    const dictionary& dict,
    const scalar dx,
    const label nLayers
)
{
    const word shapeType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(shapeType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "shape",
            shapeType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<sphShape> shape(cstrIter()(name, dict, dx, nLayers));
    checkKeys(dict, shape->keys(), "shape " + name + " (a " + shapeType + ")");
    return shape;
}
