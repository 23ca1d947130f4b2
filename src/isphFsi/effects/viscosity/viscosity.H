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
    Foam::sphEffects::viscosity

Description
    Laminar viscous stress of Morris, Fox & Zhu (1997), the second
    prediction step for fluid particles (seed paper eq. 26):

        T_a = sum_b m_b (mu_a + mu_b) (u_a - u_b) r_ab . grad_a W_ab
                        / (rho_a rho_b (|r_ab|^2 + eta^2)),   eta = 0.1 h

    with mu the dynamic viscosity of each material (entry mu).  Walls and
    solids are no-slip boundaries for the fluid: their mu is the fluid's,
    their velocity their own (zero for walls); a solid particle feels the
    reaction of the fluid next to it.  Time-step bound

        dt <= deltaTFactor h^2 rho/mu.

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        viscosity { }
    }
    \endverbatim

    \table
        Property     | Description                   | Required | Default
        type         | Type name: viscosity          | no       | name
        deltaTFactor | factor of the time-step bound | no       | 0.125
    \endtable
    (type defaults to the entry's name.)

    References:
    \verbatim
        Morris, J. P., Fox, P. J., Zhu, Y. (1997). Modeling low Reynolds
            number incompressible flows using SPH. J. Comput. Phys., 136,
            214-226.
    \endverbatim

See also
    Foam::sphMaterial
    doc/theory/fluidEffects.md

SourceFiles
    viscosity.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_viscosity_H
#define sphEffects_viscosity_H

#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphEffects
{

class viscosity
:
    public sphEffect
{
    scalar factor_;
    scalar nuMax_;

public:

    TypeName("viscosity");

    viscosity
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~viscosity() = default;

    virtual void describe(Ostream& os) const;

    virtual wordList keys() const
    {
        return joinKeys(sphEffect::keys(), {"deltaTFactor"});
    }

    virtual void addAcceleration
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vectorField& U,
        vectorField& a
    ) const;

    virtual scalar maxDeltaT(const sphParticles&, const scalar h) const;
};

} // End namespace sphEffects
} // End namespace Foam

#endif
