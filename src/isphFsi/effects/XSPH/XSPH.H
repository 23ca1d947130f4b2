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
    Foam::sphEffects::XSPH

Description
    XSPH velocity smoothing of Monaghan (1989), seed paper eq. 35 (with the
    corrected sign): fluid particles are advected with

        u~_a = u_a + xi sum_b 2 m_b / (rho_a + rho_b) (u_b - u_a) W_ab

    summed over fluid neighbours, 0 <= xi <= 1.  The velocity itself is
    kept; only the advection uses u~ (eq. 36).

    The seed paper advects every particle so; Gray, Monaghan & Swift (2001)
    smooth their solids' advection with 0.5.  Solids take the sum over
    solid neighbours with their own xi_s (solidCoefficient, default 0: off,
    so that a scene with water alone or a baffle is unchanged), in each of
    their sub-steps when they are sub-cycled, and over their own body only
    with solidStress { bodies separate; } (particles.body()).

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        XSPH
        {
            coefficient         0.5;    // water, over water neighbours
            solidCoefficient    0;      // solids, over solid neighbours
        }
    }
    \endverbatim

    \table
        Property         | Description                | Required | Default
        type             | Type name: XSPH            | no       | name
        coefficient      | xi for fluids, in [0, 1]   | no       | 0.5
        solidCoefficient | xi_s for solids, in [0, 1] | no       | 0
    \endtable
    (type defaults to the entry's name.)

    References:
    \verbatim
        Monaghan, J. J. (1989). On the problem of penetration in particle
            methods. J. Comput. Phys., 82, 1-15.
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
    \endverbatim

See also
    Foam::sphEffect
    Foam::sphEffects::solidStress
    doc/theory/fluidEffects.md

SourceFiles
    XSPH.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_XSPH_H
#define sphEffects_XSPH_H

#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphEffects
{

class XSPH
:
    public sphEffect
{
    //- Coefficient for water
    scalar xi_;
    //- Coefficient for solids
    scalar xiSolid_;

public:

    TypeName("XSPH");

    XSPH
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~XSPH() = default;

    virtual void describe(Ostream& os) const;

    virtual wordList keys() const
    {
        return joinKeys(sphEffect::keys(), {"coefficient", "solidCoefficient"});
    }

    virtual void smoothVelocity
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vectorField& U,
        vectorField& Uadvect
    ) const;
};

} // End namespace sphEffects
} // End namespace Foam

#endif
