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
#include "solidStress.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEffects
{
    defineTypeNameAndDebug(solidStress, 0);
    addToRunTimeSelectionTable(sphEffect, solidStress, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphEffects::solidStress::solidStress
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    sphEffect(name, dict, materials),
    factor_(dict.getOrDefault<scalar>("deltaTFactor", 0.25)),
    model_(solidModel::New(dict, materials))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphEffects::solidStress::describe(Ostream& os) const
{
    os  << "solidStress: deviatoric stress of the hypoelastic solids"
        << " (Jaumann rate, eqs. 6-8; divergence with artificial stress,"
        << " eq. 27, of S - p I where the solids' pressure is explicit,"
        << " pressureModel equationOfState), built because the scene has a"
        << " solid; ";
    model_->describe(os);
}


void Foam::sphEffects::solidStress::updateState
(
    sphParticles& particles,
    const neighbourList& nbrs,
    const scalar dt
) const
{
    model_->updateState(particles, nbrs, dt);
}


void Foam::sphEffects::solidStress::addAcceleration
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& U,
    vectorField& a
) const
{
    model_->addAcceleration(particles, nbrs, U, a);
}


Foam::scalar Foam::sphEffects::solidStress::maxDeltaT
(
    const sphParticles&,
    const scalar h
) const
{
    const scalar c = model_->maxWaveSpeed();
    return c > 0 ? factor_*h/c : GREAT;
}


// ************************************************************************* //
