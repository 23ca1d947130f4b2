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
#include "hypoelasticSolid.H"
#include "addToRunTimeSelectionTable.H"
#include "dimensionedScalar.H"

namespace Foam
{
namespace sphMaterials
{
    defineTypeNameAndDebug(hypoelasticSolid, 0);
    addToRunTimeSelectionTable(sphMaterial, hypoelasticSolid, dictionary);
}
}

Foam::sphMaterials::hypoelasticSolid::hypoelasticSolid
(
    const word& name,
    const dictionary& dict
)
:
    sphMaterial(name, dict, 0),
    E_(dimensionedScalar("E", dimPressure, dict).value()),
    nu_(dimensionedScalar("nu", dimless, dict).value()),
    artificialStress_(true),
    epsilon_(0.3),
    n_(4)
{
    if (E_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Material " << name << ": Young's modulus E must be positive"
            << exit(FatalIOError);
    }
    if (nu_ < 0 || nu_ > 0.5)
    {
        FatalIOErrorInFunction(dict)
            << "Material " << name << ": Poisson's ratio nu must be in "
            << "[0, 0.5] (0.5, incompressible, needs solidStress "
            << "{ pressureModel projection; }), not " << nu_
            << exit(FatalIOError);
    }
    if (dict.found("artificialStress") && !dict.isDict("artificialStress"))
    {
        artificialStress_ = dict.get<bool>("artificialStress");
    }
    else
    {
        const dictionary& a = dict.subOrEmptyDict("artificialStress");
        checkKeys
        (
            a, {"epsilon", "n"}, "the artificial stress of material " + name
        );
        epsilon_ = a.getOrDefault<scalar>("epsilon", 0.3);
        n_ = a.getOrDefault<scalar>("n", 4);
        if (epsilon_ < 0 || epsilon_ >= 1 || n_ <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "Material " << name << ": artificialStress needs "
                << "0 <= epsilon < 1 and n > 0" << exit(FatalIOError);
        }
    }
}

void Foam::sphMaterials::hypoelasticSolid::describe(Ostream& os) const
{
    sphMaterial::describe(os);
    os  << ", E " << E_ << " Pa, nu " << nu_ << " (G " << shearModulus()
        << " Pa, K " << bulkModulus() << " Pa), artificial stress ";
    if (artificialStress_) os << "epsilon " << epsilon_ << " n " << n_;
    else os << "off";
}
