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

#include "sphBoundary.H"
#include "dictionaryKeys.H"
#include "sphShape.H"
#include "PtrList.H"

namespace Foam
{
    defineTypeNameAndDebug(sphBoundary, 0);
    defineRunTimeSelectionTable(sphBoundary, dictionary);
}

Foam::sphBoundary::sphBoundary
(
    const word& name,
    const dictionary& dict,
    const dictionary& geometryDict,
    const sphMaterialList& materials
)
:
    shape_(),
    material_(-1),
    geometry_(geometryDict),
    name_(name),
    dict_(dict),
    materials_(materials),
    ids_()
{
    const bool byShape = dict.found("shape");
    const bool byMaterial = dict.found("material");
    if (byShape == byMaterial)
    {
        FatalIOErrorInFunction(dict)
            << "Boundary condition " << name << ": give exactly one of "
            << "'shape' (a name from geometry) or 'material' (a name from "
            << "materials) to say which particles it acts on"
            << exit(FatalIOError);
    }
    if (byShape)
    {
        dict.readEntry("shape", shape_);
        if (!geometry_.isDict(shape_))
        {
            FatalIOErrorInFunction(dict)
                << "Boundary condition " << name << ": entry shape "
                << shape_ << " names no shape of geometry; the shapes are "
                << geometry_.toc() << exit(FatalIOError);
        }
    }
    else
    {
        material_ = materials.index(dict.get<word>("material"), dict);
    }
}

Foam::autoPtr<Foam::sphBoundary> Foam::sphBoundary::New
(
    const word& name,
    const dictionary& dict,
    const dictionary& geometryDict,
    const sphMaterialList& materials
)
{
    if (!dict.found("type"))
    {
        FatalIOErrorInFunction(dict)
            << "Boundary condition " << name << ": entry type missing; "
            << "the types are "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const word bcType(dict.get<word>("type"));

    return selectChecked<sphBoundary>
    (
        dict, bcType, "boundary condition", "boundary condition " + name,
        name, dict, geometryDict, materials
    );
}

void Foam::sphBoundary::requireWalls
(
    const sphParticles& particles,
    const char* what
) const
{
    for (const label i : ids_)
    {
        if (particles.kind()[i] != sphParticles::WALL)
        {
            FatalIOErrorInFunction(dict_)
                << "Boundary condition " << name_ << " (" << type()
                << ") acts on " << target().c_str() << ", which holds"
                << " particles that are not walls (material "
                << materials_[particles.material()[i]].name()
                << "): a " << type() << " " << what
                << exit(FatalIOError);
        }
    }
}

Foam::string Foam::sphBoundary::target() const
{
    return
        shape_.size()
      ? string("shape " + shape_)
      : string("material " + materials_[material_].name());
}

void Foam::sphBoundary::select
(
    const sphParticles& particles,
    const label nLayers
)
{
    const label n = particles.size();
    DynamicList<label> ids;
    if (shape_.empty())
    {
        for (label i = 0; i < n; ++i)
        {
            if (particles.material()[i] == material_) ids.append(i);
        }
    }
    else
    {
        // The generator's rule: the last shape listed that holds a site
        // owns it.  So: inside the named shape, inside none listed after
        const scalar dx = particles.dx();
        const label nDim = particles.nDim();
        const scalar tol = 1e-6*dx;
        const wordList names(geometry_.toc());
        const label s = names.find(shape_);
        PtrList<sphShape> shapes(names.size());
        for (label t = s; t < names.size(); ++t)
        {
            shapes.set
            (
                t, sphShape::New(names[t], geometry_.subDict(names[t]), dx, nLayers)
            );
        }
        const label mi =
            materials_.index(shapes[s].material(), shapes[s].dict());
        for (label i = 0; i < n; ++i)
        {
            const point& p = particles.x0()[i];
            if (shapes[s].test(p, nDim, tol) != sphShape::INSIDE) continue;
            bool later = false;
            for (label t = s + 1; t < names.size() && !later; ++t)
            {
                later = shapes[t].test(p, nDim, tol) == sphShape::INSIDE;
            }
            if (!later && particles.material()[i] == mi) ids.append(i);
        }
    }
    ids_.transfer(ids);

    if (ids_.empty())
    {
        FatalIOErrorInFunction(dict_)
            << "Boundary condition " << name_ << " (" << type() << ") acts on "
            << target().c_str() << ", which holds no particle"
            << exit(FatalIOError);
    }
    checkSelection(particles);
}


// ************************************************************************* //
