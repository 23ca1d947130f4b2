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
#include "gravity.H"
#include "addToRunTimeSelectionTable.H"
#include "dimensionedVector.H"

namespace Foam
{
namespace sphEffects
{
    defineTypeNameAndDebug(gravity, 0);
    addToRunTimeSelectionTable(sphEffect, gravity, dictionary);
}
}

Foam::sphEffects::gravity::gravity
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    sphEffect(name, dict, materials),
    g_(dimensionedVector("g", dimAcceleration, dict).value()),
    ramp_
    (
        dict.found("ramp")
      ? Function1<scalar>::New("ramp", dict)
      : autoPtr<Function1<scalar>>()
    ),
    factor_(dict.getOrDefault<scalar>("deltaTFactor", 0.03))
{}

void Foam::sphEffects::gravity::describe(Ostream& os) const
{
    os  << "gravity: g = " << g_ << " m/s^2 on fluid and solid particles"
        << " (eq. 25)";
    if (ramp_.valid()) os << ", ramped by a " << ramp_->type();
}

void Foam::sphEffects::gravity::addBodyAcceleration
(
    const sphParticles& particles,
    const scalar t,
    vectorField& a
) const
{
    const vector g(ramp_.valid() ? ramp_->value(t)*g_ : g_);
    const label n = particles.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (particles.moves(i)) a[i] += g;
    }
}

Foam::scalar Foam::sphEffects::gravity::maxDeltaT
(
    const sphParticles&,
    const scalar h
) const
{
    const scalar gm = mag(g_);
    return gm > 0 ? factor_*Foam::sqrt(h/gm) : GREAT;
}
