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
#include "particleGenerator.H"
#include "sphShape.H"
#include "PtrList.H"
#include "ListOps.H"
#include <map>
#include <tuple>

Foam::particleGenerator::particleGenerator(const dictionary& dict)
:
    dict_(dict)
{}

// About 95 lines: painting the shapes on the lattice and filling the
// particles share the site map, the shapes and their materials
void Foam::particleGenerator::generate
(
    sphParticles& particles,
    const sphMaterialList& materials,
    const label nLayers,
    const point& origin,
    const scalar zPlane
) const
{
    const scalar dx = particles.dx();
    const label nDim = particles.nDim();
    const scalar tol = 1e-6*dx;

    const wordList names(dict_.toc());
    PtrList<sphShape> shapes(names.size());
    labelList shapeMaterial(names.size());
    forAll(names, s)
    {
        shapes.set(s, sphShape::New(names[s], dict_.subDict(names[s]), dx, nLayers));
        shapeMaterial[s] = materials.index(shapes[s].material(), shapes[s].dict());
    }

    // Lattice site (i, j, k) -> owning shape; std::map keeps a fixed order
    typedef std::map<std::tuple<label, label, label>, label> siteMap;
    siteMap owner;

    forAll(shapes, s)
    {
        const boundBox bb(shapes[s].bounds());
        label lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        for (label c = 0; c < nDim; ++c)
        {
            lo[c] = label(std::floor((bb.min()[c] - origin[c])/dx)) - 1;
            hi[c] = label(std::ceil((bb.max()[c] - origin[c])/dx)) + 1;
        }
        label nSites = 0;
        for (label k = lo[2]; k <= hi[2]; ++k)
        for (label j = lo[1]; j <= hi[1]; ++j)
        for (label i = lo[0]; i <= hi[0]; ++i)
        {
            point p(origin.x() + (i + 0.5)*dx, origin.y() + (j + 0.5)*dx,
                    nDim == 3 ? origin.z() + (k + 0.5)*dx : zPlane);
            if (nDim < 2) p.y() = 0;
            const sphShape::inside t = shapes[s].test(p, nDim, tol);
            if (t == sphShape::ON_BOUNDARY)
            {
                FatalIOErrorInFunction(shapes[s].dict())
                    << "Shape " << shapes[s].name() << ": lattice site " << p
                    << " lies on its boundary, so it is ambiguous whether "
                    << "it belongs to it.  Shapes must be bounded between "
                    << "lattice sites (latticeOrigin + (i + 1/2) dx, dx = "
                    << dx << "): move the boundary by dx/2."
                    << exit(FatalIOError);
            }
            if (t == sphShape::INSIDE)
            {
                owner[std::make_tuple(k, j, i)] = s;
                ++nSites;
            }
        }
        if (nSites == 0)
        {
            FatalIOErrorInFunction(shapes[s].dict())
                << "Shape " << shapes[s].name() << " holds no lattice site "
                << "at spacing dx = " << dx << exit(FatalIOError);
        }
    }

    particles.setSize(owner.size());
    const scalar vol = pow(dx, nDim);
    label n = 0;
    labelList count(shapes.size(), 0);
    labelList shapeOf(owner.size());
    for (const auto& site : owner)
    {
        const label k = std::get<0>(site.first);
        const label j = std::get<1>(site.first);
        const label i = std::get<2>(site.first);
        const label s = site.second;
        const label mi = shapeMaterial[s];
        point p(origin.x() + (i + 0.5)*dx, origin.y() + (j + 0.5)*dx,
                nDim == 3 ? origin.z() + (k + 0.5)*dx : zPlane);
        particles.x()[n] = p;
        particles.x0()[n] = p;
        particles.material()[n] = mi;
        particles.kind()[n] = materials.kind()[mi];
        particles.rho()[n] = materials.rho0()[mi];
        particles.m()[n] = materials.rho0()[mi]*vol;
        particles.fixed()[n] = shapes[s].fixed();
        particles.U()[n] = vector::zero;
        shapeOf[n] = s;
        particles.origId()[n] = n;
        ++count[s];
        ++n;
    }

    setInitialFields(shapes, shapeOf, materials, particles);

    Info<< "Generated " << n << " particles at spacing " << dx << ":" << nl;
    forAll(shapes, s)
    {
        Info<< "    " << shapes[s].name() << " (" << shapes[s].type()
            << ", " << shapes[s].material()
            << (shapes[s].fixed() ? ", fixed" : "") << "): " << count[s]
            << nl;
    }
}

void Foam::particleGenerator::setInitialFields
(
    const PtrList<sphShape>& shapes,
    const labelList& shapeOf,
    const sphMaterialList& materials,
    sphParticles& particles
)
{
    const labelListList ofShape(invertOneToMany(shapes.size(), shapeOf));
    forAll(shapes, s)
    {
        const labelList& ids = ofShape[s];
        if (ids.empty()) continue;
        DynamicList<label> moving(ids.size());
        for (const label i : ids)
        {
            if (particles.moves(i)) moving.append(i);
        }
        const vectorField xm(particles.x(), moving);
        const tmp<vectorField> tU(shapes[s].U(xm));
        forAll(moving, k) { particles.U()[moving[k]] = tU()[k]; }
        const vectorField x(particles.x(), ids);
        const scalar rho0 = materials.rho0()[particles.material()[ids[0]]];
        const tmp<scalarField> tp(shapes[s].p(x, rho0));
        forAll(ids, k) { particles.p()[ids[k]] = tp()[k]; }
    }
}


// ************************************************************************* //
