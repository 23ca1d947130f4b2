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
    Foam::sphMaterials::rigidWall

Description
    Rigid wall: fixed particles in as many layers as the kernel support
    needs.  They take part in the pressure Poisson equation and the
    pressure gradient (so water never passes through them) and act as
    no-slip walls in the viscous term (seed paper eq. 26, with the fluid's
    mu and zero velocity).  A wall particle whose pressure comes out
    negative is dry and held at p = 0 (pressurePoisson, dryWalls).

Usage
    In constant/sphProperties:
    \verbatim
    materials
    {
        walls { type rigidWall; }
    }
    \endverbatim

    \table
        Property      | Description          | Required | Default
        type          | Type name: rigidWall | yes      |
        rho           | density [kg/m^3]     | no       | 1000
        mu            | viscosity [Pa s]     | no       | 0
    \endtable

See also
    Foam::sphMaterial
    Foam::sphShapes::tank

SourceFiles
    rigidWall.C

\*---------------------------------------------------------------------------*/

#ifndef sphMaterials_rigidWall_H
#define sphMaterials_rigidWall_H

#include "sphMaterial.H"

namespace Foam
{
namespace sphMaterials
{

class rigidWall
:
    public sphMaterial
{
public:

    TypeName("rigidWall");

    rigidWall(const word& name, const dictionary& dict);

    virtual ~rigidWall() = default;

    virtual sphParticles::kindType kind() const
    {
        return sphParticles::WALL;
    }
};

} // End namespace sphMaterials
} // End namespace Foam

#endif
