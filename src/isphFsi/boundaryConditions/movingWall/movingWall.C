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

#include "movingWall.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphBoundaries
{
    defineTypeNameAndDebug(movingWall, 0);
    addToRunTimeSelectionTable(sphBoundary, movingWall, dictionary);
}
}

Foam::sphBoundaries::movingWall::movingWall
(
    const word& name,
    const dictionary& dict,
    const dictionary& geometryDict,
    const sphMaterialList& materials
)
:
    sphBoundary(name, dict, geometryDict, materials),
    motion_(),
    e_(dict.getOrDefault<scalar>("derivativeStep", 1e-6)),
    CFL_(dict.getOrDefault<scalar>("CFL", 0.2))
{
    if (!dict.found("motion"))
    {
        FatalIOErrorInFunction(dict)
            << "Boundary condition " << name << " (movingWall): entry motion"
            << " missing: the displacement d(t) [m] as a Function1<vector>,"
            << " e.g. 'motion sine; motionCoeffs { frequency 1; amplitude"
            << " 0.01; scale (1 0 0); level (0 0 0); }'" << exit(FatalIOError);
    }
    motion_ = Function1<vector>::New("motion", dict);
    if (!(e_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Boundary condition " << name << ": derivativeStep must be"
            << " positive, not " << e_ << exit(FatalIOError);
    }
    if (!(CFL_ > 0) || CFL_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "Boundary condition " << name << ": CFL must be in (0, 1],"
            << " not " << CFL_ << exit(FatalIOError);
    }
}

Foam::vector Foam::sphBoundaries::movingWall::velocity(const scalar t) const
{
    return (motion_->value(t + e_) - motion_->value(t - e_))/(2*e_);
}

void Foam::sphBoundaries::movingWall::set
(
    sphParticles& particles,
    const scalar t
) const
{
    const vector d(motion_->value(t));
    const vector u(velocity(t));
    vectorField& x = particles.x();
    vectorField& U = particles.U();
    const vectorField& x0 = particles.x0();
    for (const label i : ids_)
    {
        x[i] = x0[i] + d;
        U[i] = u;
    }
}

void Foam::sphBoundaries::movingWall::checkSelection
(
    const sphParticles& particles
) const
{
    requireWalls(particles, "moves wall particles only");
}

void Foam::sphBoundaries::movingWall::describe(Ostream& os) const
{
    os  << "rigid motion x = x0 + d(t), u = d'(t), d = motion "
        << motion_->type() << " (d(0) = " << motion_->value(0)
        << " m, d'(0) = " << velocity(0) << " m/s)";
}

void Foam::sphBoundaries::movingWall::constrainVelocity
(
    const sphParticles&,
    const neighbourList&,
    const scalar t,
    vectorField& U
) const
{
    const vector u(velocity(t));
    for (const label i : ids_) { U[i] = u; }
}

void Foam::sphBoundaries::movingWall::constrainPositions
(
    const sphParticles& particles,
    const neighbourList&,
    const scalar t,
    vectorField& x,
    vectorField&
) const
{
    const vector d(motion_->value(t));
    const vectorField& x0 = particles.x0();
    for (const label i : ids_) { x[i] = x0[i] + d; }
}

Foam::scalar Foam::sphBoundaries::movingWall::maxDeltaT
(
    const sphParticles&,
    const scalar h,
    const scalar t
) const
{
    const scalar u = mag(velocity(t));
    return u > VSMALL ? CFL_*h/u : GREAT;
}


// ************************************************************************* //
