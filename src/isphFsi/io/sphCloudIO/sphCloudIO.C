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
#include "sphCloudIO.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OSspecific.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

Foam::sphCloudIO::sphCloudIO(const fvMesh& mesh, const word& cloudName)
:
    mesh_(mesh),
    cloudName_(cloudName)
{}

bool Foam::sphCloudIO::found() const
{
    const fileName dir
    (
        mesh_.time().timePath()/cloud::prefix/cloudName_
    );
    return isFile(dir/"positions") || isFile(dir/"coordinates");
}

Foam::label Foam::sphCloudIO::findOutside(const sphParticles& particles) const
{
    const boundBox& bb = mesh_.bounds();
    const label nDim = particles.nDim();
    const vectorField& x = particles.x();
    forAll(x, i)
    {
        for (label c = 0; c < nDim; ++c)
        {
            if (x[i][c] < bb.min()[c] || x[i][c] > bb.max()[c]) return i;
        }
    }
    return -1;
}

void Foam::sphCloudIO::write
(
    const sphParticles& particles,
    const labelList& freeSurface,
    const bool withStress
) const
{
    const label n = particles.size();
    const vectorField& x = particles.x();

    passiveParticleCloud cloud(mesh_, cloudName_, IDLList<passiveParticle>());
    for (label i = 0; i < n; ++i)
    {
        const label celli = mesh_.cellTree().findInside(x[i]);
        if (celli < 0)
        {
            FatalErrorInFunction
                << "Particle " << particles.origId()[i] << " at " << x[i]
                << " is outside the background mesh (bounds "
                << mesh_.bounds() << ")" << exit(FatalError);
        }
        passiveParticle* pp = new passiveParticle(mesh_, x[i], celli);
        pp->origId() = particles.origId()[i];
        pp->origProc() = 0;
        cloud.addParticle(pp);
    }

    auto io = [&](const word& name)
    {
        return cloud.fieldIOobject(name, IOobject::NO_READ);
    };

    IOField<vector>(io("U"), particles.U()).write();
    IOField<scalar>(io("p"), particles.p()).write();
    IOField<scalar>(io("rho"), particles.rho()).write();
    IOField<label>(io("material"), particles.material()).write();
    IOField<label>(io("kind"), particles.kind()).write();
    IOField<label>(io("fixed"), particles.fixed()).write();
    if (freeSurface.size() == n)
    {
        IOField<label>(io("freeSurface"), freeSurface).write();
    }
    else
    {
        IOField<label>(io("freeSurface"), labelList(n, 0)).write();
    }
    IOField<vector>(io("D"), particles.x() - particles.x0()).write();
    if (withStress)
    {
        IOField<symmTensor>(io("S"), particles.S()).write();
    }
    cloud.write();
}

namespace
{

//- Read the cloud's field name into f if present (zero and false if not);
//  a field of another length than the cloud's is an error
template<class Type>
bool readField
(
    const Foam::passiveParticleCloud& cloud,
    const Foam::word& name,
    const Foam::label n,
    Foam::List<Type>& f
)
{
    using namespace Foam;
    IOobject io(cloud.fieldIOobject(name, IOobject::READ_IF_PRESENT));
    if (!io.typeHeaderOk<IOField<Type>>(true))
    {
        f = pTraits<Type>::zero;
        return false;
    }
    f = IOField<Type>(io);
    if (f.size() != n)
    {
        FatalErrorInFunction
            << "Cloud " << cloud.name() << ": field " << name << " has "
            << f.size() << " values for " << n << " particles"
            << exit(FatalError);
    }
    return true;
}

} // End anonymous namespace


Foam::labelList Foam::sphCloudIO::read
(
    sphParticles& particles,
    const sphMaterialList& materials,
    const bool initial
) const
{
    passiveParticleCloud cloud(mesh_, cloudName_, true);
    const label n = cloud.size();
    particles.setSize(n);

    label i = 0;
    for (const passiveParticle& pp : cloud)
    {
        particles.x()[i] = pp.position();
        particles.origId()[i] = pp.origId();
        ++i;
    }
    if (particles.nDim() == 2)
    {
        // Positions come back through barycentric coordinates: keep the
        // 2D plane exact
        const scalar z = 0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z());
        forAll(particles.x(), j) { particles.x()[j].z() = z; }
    }

    // A field: required (a restart, or material), or zero when absent
    // from an initial state
    DynamicList<word> defaulted;
    auto absent = [&](const word& name, const bool required)
    {
        if (!required)
        {
            defaulted.append(name);
            return;
        }
        FatalErrorInFunction
            << "Cloud " << cloudName_ << " at time "
            << mesh_.time().timeName() << " has no field " << name << ": "
            << (
                   initial
                 ? "a cloud at the start time is read as the initial state"
                   " and needs positions and material (the index in"
                   " materials); remove the time's lagrangian folder to"
                   " generate the particles from geometry instead"
                 : "a restart needs every field the solver writes"
               )
            << exit(FatalError);
    };

    if (!readField(cloud, "U", n, particles.U())) absent("U", !initial);
    if (!readField(cloud, "p", n, particles.p())) absent("p", !initial);
    if (!readField(cloud, "material", n, particles.material()))
    {
        absent("material", true);
    }
    if (!readField(cloud, "fixed", n, particles.fixed()))
    {
        absent("fixed", !initial);
    }
    vectorField D(n);
    if (!readField(cloud, "D", n, D)) absent("D", !initial);
    particles.x0() = particles.x() - D;
    if (defaulted.size())
    {
        Info<< "    fields not in the cloud, set to zero: " << defaulted << nl;
    }

    labelList surfaceState;
    IOobject fsio(cloud.fieldIOobject("freeSurface", IOobject::READ_IF_PRESENT));
    if (fsio.typeHeaderOk<IOField<label>>(true))
    {
        surfaceState = IOField<label>(fsio);
    }

    IOobject Sio(cloud.fieldIOobject("S", IOobject::READ_IF_PRESENT));
    if (Sio.typeHeaderOk<IOField<symmTensor>>(true))
    {
        particles.S() = IOField<symmTensor>(Sio);
    }

    const scalar vol = pow(particles.dx(), particles.nDim());
    for (label j = 0; j < n; ++j)
    {
        const label mi = particles.material()[j];
        if (mi < 0 || mi >= materials.size())
        {
            FatalErrorInFunction
                << "Restart cloud " << cloudName_ << " at time "
                << mesh_.time().timeName() << ": particle " << j
                << " has material index " << mi << " but the case has "
                << materials.size() << " materials" << exit(FatalError);
        }
        particles.kind()[j] = materials.kind()[mi];
        particles.rho()[j] = materials.rho0()[mi];
        particles.m()[j] = materials.rho0()[mi]*vol;
    }
    return surfaceState;
}
