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
#include "sphFieldAverage.H"
#include "dictionaryKeys.H"
#include "sphScene.H"
#include "sphKernel.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"
#include <unordered_map>
#include <vector>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphFieldAverage, 0);
    addToRunTimeSelectionTable(functionObject, sphFieldAverage, dictionary);
}
}

Foam::functionObjects::sphFieldAverage::sphFieldAverage
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    kind_(sphParticles::FLUID),
    kindName_("fluid")
{
    read(dict);
}

bool Foam::functionObjects::sphFieldAverage::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    checkKeys
    (
        dict, functionObjectKeys({"kind"}),
        "function object " + name() + " (a sphFieldAverage)"
    );
    kindName_ = dict.getOrDefault<word>("kind", "fluid");
    if (kindName_ == "fluid") kind_ = sphParticles::FLUID;
    else if (kindName_ == "solid") kind_ = sphParticles::SOLID;
    else if (kindName_ == "wall") kind_ = sphParticles::WALL;
    else if (kindName_ == "all") kind_ = -1;
    else
    {
        FatalIOErrorInFunction(dict)
            << "Unknown particle kind " << kindName_
            << "; valid: fluid solid wall all" << exit(FatalIOError);
    }
    return true;
}

bool Foam::functionObjects::sphFieldAverage::execute()
{
    return true;
}

// About 85 lines: the kernel average onto the mesh and the writing of
// its fields are one pass over the cells
bool Foam::functionObjects::sphFieldAverage::write()
{
    // At the run's write times only (whatever the writeControl)
    if (!time_.writeTime() || !mesh_.foundObject<sphScene>("sphScene"))
    {
        return true;
    }
    const sphScene& sph = mesh_.lookupObject<sphScene>("sphScene");
    const sphParticles& P = sph.particles();
    const sphKernel& kernel = sph.kernel();
    const label nDim = P.nDim();
    const scalar s = kernel.support();
    const vectorField& x = P.x();

    // Particles of the kind in bins of the kernel support
    auto key = [&](const point& q, const label dx, const label dy, const label dz)
    {
        const long i = long(std::floor(q.x()/s)) + dx;
        const long j = nDim > 1 ? long(std::floor(q.y()/s)) + dy : 0;
        const long k = nDim > 2 ? long(std::floor(q.z()/s)) + dz : 0;
        return (i*73856093L) ^ (j*19349663L) ^ (k*83492791L);
    };
    std::unordered_map<long, std::vector<label>> bins;
    forAll(x, a)
    {
        if (kind_ >= 0 && P.kind()[a] != kind_) continue;
        bins[key(x[a], 0, 0, 0)].push_back(a);
    }

    const volVectorField& C = mesh_.C();
    volScalarField alpha
    (
        IOobject("alpha." + kindName_, time_.timeName(), mesh_),
        mesh_, dimensionedScalar(dimless, Zero)
    );
    volScalarField p
    (
        IOobject("p", time_.timeName(), mesh_),
        mesh_, dimensionedScalar(dimPressure, Zero)
    );
    volVectorField U
    (
        IOobject("U", time_.timeName(), mesh_),
        mesh_, dimensionedVector(dimVelocity, Zero)
    );

    const label dz = nDim > 2 ? 1 : 0, dy = nDim > 1 ? 1 : 0;
    forAll(C, c)
    {
        point q(C[c]);
        scalar sumW = 0, sumP = 0;
        vector sumU(Zero);
        for (label kz = -dz; kz <= dz; ++kz)
        for (label ky = -dy; ky <= dy; ++ky)
        for (label kx = -1; kx <= 1; ++kx)
        {
            auto it = bins.find(key(q, kx, ky, kz));
            if (it == bins.end()) continue;
            for (const label a : it->second)
            {
                vector r(q - x[a]);
                for (direction d = nDim; d < 3; ++d) r[d] = 0;
                const scalar d = mag(r);
                if (d >= s) continue;
                const scalar w = P.m()[a]/P.rho()[a]*kernel.W(d);
                sumW += w;
                sumP += w*P.p()[a];
                sumU += w*P.U()[a];
            }
        }
        alpha[c] = min(sumW, 1.0);
        if (sumW > SMALL)
        {
            p[c] = sumP/sumW;
            U[c] = sumU/sumW;
        }
    }
    alpha.correctBoundaryConditions();
    p.correctBoundaryConditions();
    U.correctBoundaryConditions();
    alpha.write();
    p.write();
    U.write();
    Log << type() << " " << name() << ": " << kindName_
        << " particles averaged onto " << mesh_.nCells() << " cells" << endl;
    return true;
}
