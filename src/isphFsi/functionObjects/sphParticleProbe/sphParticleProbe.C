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
#include "sphParticleProbe.H"
#include "dictionaryKeys.H"
#include "sphScene.H"
#include "addToRunTimeSelectionTable.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphParticleProbe, 0);
    addToRunTimeSelectionTable(functionObject, sphParticleProbe, dictionary);
}
}

Foam::functionObjects::sphParticleProbe::sphParticleProbe
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    points_(),
    material_(),
    origIds_()
{
    read(dict);
}

bool Foam::functionObjects::sphParticleProbe::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    checkKeys
    (
        dict, functionObjectKeys({"points", "material"}),
        "function object " + name() + " (a sphParticleProbe)"
    );
    points_ = dict.get<pointField>("points");
    material_ = dict.getOrDefault<word>("material", word::null);
    if (points_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "sphParticleProbe " << name() << ": no points given"
            << exit(FatalIOError);
    }
    origIds_.clear();
    return true;
}

void Foam::functionObjects::sphParticleProbe::locate()
{
    const sphScene& sph = mesh_.lookupObject<sphScene>("sphScene");
    const sphParticles& P = sph.particles();
    const label mi =
        material_.empty() ? -1 : sph.materials().index(material_, sph.dict());
    origIds_.setSize(points_.size());
    forAll(points_, k)
    {
        scalar best = GREAT;
        label who = -1;
        forAll(P.x(), i)
        {
            if (mi >= 0 && P.material()[i] != mi) continue;
            const scalar d = magSqr(P.x0()[i] - points_[k]);
            if (d < best) { best = d; who = i; }
        }
        if (who < 0)
        {
            FatalErrorInFunction
                << "sphParticleProbe " << name() << ": no particle of material "
                << material_ << exit(FatalError);
        }
        origIds_[k] = P.origId()[who];
        Info<< "sphParticleProbe " << name() << ": point " << points_[k]
            << " -> particle " << origIds_[k] << " starting at "
            << P.x0()[who] << endl;
    }

    file_.reset(createFile(name()).ptr());
    writeHeader(file_(), "Particle probe: position x, displacement D = x - x0, velocity U, pressure p");
    forAll(origIds_, k)
    {
        writeHeaderValue(file_(), "particle " + Foam::name(k) + " origId", origIds_[k]);
    }
    writeCommented(file_(), "Time");
    forAll(origIds_, k)
    {
        const word s(Foam::name(k));
        writeTabbed(file_(), "x" + s); writeTabbed(file_(), "y" + s);
        writeTabbed(file_(), "z" + s);
        writeTabbed(file_(), "Dx" + s); writeTabbed(file_(), "Dy" + s);
        writeTabbed(file_(), "Dz" + s);
        writeTabbed(file_(), "Ux" + s); writeTabbed(file_(), "Uy" + s);
        writeTabbed(file_(), "Uz" + s);
        writeTabbed(file_(), "p" + s);
    }
    file_() << endl;
}

bool Foam::functionObjects::sphParticleProbe::execute()
{
    if (!mesh_.foundObject<sphScene>("sphScene")) return true;
    if (origIds_.empty()) locate();

    const sphParticles& P =
        mesh_.lookupObject<sphScene>("sphScene").particles();
    // Particles keep their place in the arrays; origId guards a reordering
    OFstream& os = file_();
    writeCurrentTime(os);
    forAll(origIds_, k)
    {
        label i = origIds_[k];
        if (i >= P.size() || P.origId()[i] != origIds_[k])
        {
            i = P.origId().find(origIds_[k]);
        }
        const vector& x = P.x()[i];
        const vector D(x - P.x0()[i]);
        const vector& U = P.U()[i];
        os  << tab << x.x() << tab << x.y() << tab << x.z()
            << tab << D.x() << tab << D.y() << tab << D.z()
            << tab << U.x() << tab << U.y() << tab << U.z()
            << tab << P.p()[i];
    }
    os  << endl;
    return true;
}

bool Foam::functionObjects::sphParticleProbe::write()
{
    return true;
}
