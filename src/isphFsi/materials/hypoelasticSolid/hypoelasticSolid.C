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

Foam::Pair<Foam::scalar> Foam::sphMaterials::hypoelasticSolid::elasticConstants
(
    const word& name,
    const dictionary& dict
)
{
    // The entries given, each a dimensioned value
    const wordList all({"E", "nu", "K", "G"});
    scalarList v(4, 0.0);
    boolList given(4, false);
    label nGiven = 0;
    forAll(all, c)
    {
        if (!dict.found(all[c])) continue;
        v[c] =
            dimensionedScalar
            (
                all[c], c == 1 ? dimless : dimPressure, dict
            ).value();
        given[c] = true;
        ++nGiven;
        if (c != 1 && !(v[c] > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Material " << name << ": " << all[c]
                << " must be positive, not " << v[c] << exit(FatalIOError);
        }
    }
    if (nGiven < 2)
    {
        FatalIOErrorInFunction(dict)
            << "Material " << name << " needs two of the elastic constants"
            << " E (Young's modulus), nu (Poisson's ratio), K (bulk"
            << " modulus), G (shear modulus); given: " << nGiven
            << exit(FatalIOError);
    }
    // E and nu from the first two given, in the order E, nu, K, G
    label a = -1, b = -1;
    forAll(all, c)
    {
        if (!given[c]) continue;
        if (a < 0) a = c; else if (b < 0) b = c;
    }
    const scalar E = v[0], nu = v[1], K = v[2], G = v[3];
    scalar e = 0, n = 0;
    if (a == 0 && b == 1) { e = E; n = nu; }
    else if (a == 0 && b == 2) { e = E; n = (3*K - E)/(6*K); }
    else if (a == 0 && b == 3) { e = E; n = E/(2*G) - 1; }
    else if (a == 1 && b == 2) { e = 3*K*(1 - 2*nu); n = nu; }
    else if (a == 1 && b == 3) { e = 2*G*(1 + nu); n = nu; }
    else { e = 9*K*G/(3*K + G); n = (3*K - 2*G)/(2*(3*K + G)); }

    // More than two: each further one must agree (to 1e-6)
    if (nGiven > 2)
    {
        const scalar Kd = n < 0.5 ? e/(3*(1 - 2*n)) : GREAT;
        const scalar derived[4] = {e, n, Kd, e/(2*(1 + n))};
        forAll(all, c)
        {
            if (!given[c] || c == a || c == b) continue;
            const scalar ref = c == 1 ? 1 : mag(derived[c]);
            if (mag(v[c] - derived[c]) > 1e-6*ref)
            {
                FatalIOErrorInFunction(dict)
                    << "Material " << name << ": the elastic constants"
                    << " disagree: " << all[a] << " " << v[a] << " and "
                    << all[b] << " " << v[b] << " give " << all[c] << " "
                    << derived[c] << ", not " << v[c] << " (give any two of"
                    << " E, nu, K, G)" << exit(FatalIOError);
            }
        }
    }
    return Pair<scalar>(e, n);
}


Foam::sphMaterials::hypoelasticSolid::hypoelasticSolid
(
    const word& name,
    const dictionary& dict
)
:
    hypoelasticSolid(name, dict, elasticConstants(name, dict))
{}


Foam::sphMaterials::hypoelasticSolid::hypoelasticSolid
(
    const word& name,
    const dictionary& dict,
    const Pair<scalar>& Enu
)
:
    sphMaterial(name, dict, 0),
    E_(Enu.first()),
    nu_(Enu.second()),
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
            << "Material " << name << ": Poisson's ratio nu (given or from"
            << " the two elastic constants given) must be in "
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
