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
#include "sphMaterial.H"
#include "dimensionedScalar.H"

namespace Foam
{
    defineTypeNameAndDebug(sphMaterial, 0);
    defineRunTimeSelectionTable(sphMaterial, dictionary);
}

Foam::sphMaterial::sphMaterial
(
    const word& name,
    const dictionary& dict,
    const scalar rhoDefault
)
:
    name_(name),
    dict_(dict),
    rho0_(0),
    mu_(0)
{
    refuseMovedEntries();
    if (rhoDefault > 0)
    {
        rho0_ = dimensionedScalar::getOrDefault
        (
            "rho", dict, dimDensity, rhoDefault
        ).value();
    }
    else
    {
        rho0_ = dimensionedScalar("rho", dimDensity, dict).value();
    }
    mu_ = dimensionedScalar::getOrDefault
    (
        "mu", dict, dimDynamicViscosity, 0
    ).value();

    if (rho0_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Material " << name_ << ": density rho must be positive, not "
            << rho0_ << exit(FatalIOError);
    }
    if (mu_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Material " << name_ << ": viscosity mu must not be negative"
            << exit(FatalIOError);
    }
}

void Foam::sphMaterial::refuseMovedEntries() const
{
    // The solver options a material held until the solids' pressure model
    // got its own family: refused, naming where they live now
    static const char* const moved[][2] =
    {
        {
            "pressureModel",
            "the solids' pressure model is an option of the solver, one"
            " for all solids: effects { solidStress { pressureModel"
            " equationOfState; } } (or projection; Foam::solidPressureModel)"
        },
        {
            "ppeRelaxation",
            "the relaxation lambda of eq. 32 belongs to the solids' pressure"
            " model projection and acts on the solids' rows only: effects {"
            " solidStress { pressureModel projection; ppeRelaxation 1.1; } }"
            " (water and walls have none)"
        }
    };
    for (const auto& m : moved)
    {
        if (dict_.found(m[0]))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry " << m[0] << " of material " << name_ << " in "
                << dict_.name() << " is no longer a material's: " << m[1]
                << exit(FatalIOError);
        }
    }
}

void Foam::sphMaterial::describe(Ostream& os) const
{
    os  << name_ << ": " << type() << ", rho " << rho0_ << " kg/m^3";
    if (mu_ > 0) os << ", mu " << mu_ << " Pa s";
}
