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
Class
    Foam::sphMaterials::newtonianFluid

Description
    Newtonian fluid: incompressible water-like material held at its density
    rho0 by the pressure Poisson equation (seed paper eqs. 31-32), with
    dynamic viscosity mu in the viscous term of Morris, Fox & Zhu (1997,
    eq. 26):

        T_a = sum_b m_b (mu_a + mu_b) (u_a - u_b) r_ab . grad_a W_ab
                        / (rho_a rho_b (|r_ab|^2 + eta^2))

Usage
    In constant/sphProperties:
    \verbatim
    materials
    {
        water { type newtonianFluid; rho 1000; mu 1e-3; }
    }
    \endverbatim

    \table
        Property      | Description                | Required | Default
        type          | Type name: newtonianFluid  | yes      |
        rho           | reference density [kg/m^3] | yes      |
        mu            | dynamic viscosity [Pa s]   | no       | 0
    \endtable

See also
    Foam::sphMaterial
    Foam::sphEffects::viscosity

SourceFiles
    newtonianFluid.C

\*---------------------------------------------------------------------------*/

#ifndef sphMaterials_newtonianFluid_H
#define sphMaterials_newtonianFluid_H

#include "sphMaterial.H"

namespace Foam
{
namespace sphMaterials
{

class newtonianFluid
:
    public sphMaterial
{
public:

    TypeName("newtonianFluid");

    newtonianFluid(const word& name, const dictionary& dict);

    virtual ~newtonianFluid() = default;

    virtual sphParticles::kindType kind() const
    {
        return sphParticles::FLUID;
    }
};

} // End namespace sphMaterials
} // End namespace Foam

#endif
