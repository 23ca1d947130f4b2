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
    Foam::sphEffects::artificialViscosity

Description
    Monaghan's artificial viscosity between solid particles (Monaghan 1992;
    used for the elastic solids of Gray, Monaghan & Swift 2001):

        a_a -= sum_b m_b Pi_ab grad_a W_ab,
        Pi_ab = (-alpha c mu_ab + beta mu_ab^2) / rho_ab  if u_ab . r_ab < 0
        mu_ab = h u_ab . r_ab / (|r_ab|^2 + eta^2),  eta = 0.1 h

    with rho_ab and c the pair's mean density and mean longitudinal wave
    speed, c = sqrt((K + 4 G / 3) / rho) of each solid.  It damps the
    pressure-stress modes that grow in an undamped SPH solid whose pressure
    comes from the pressure Poisson equation.

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        artificialViscosity { alpha 1; beta 0; }
    }
    \endverbatim

    \table
        Property | Description                      | Required | Default
        type     | Type name: artificialViscosity   | no       | name
        alpha    | linear coefficient alpha, >= 0   | no       | 1
        beta     | quadratic coefficient beta, >= 0 | no       | 0
    \endtable
    (type defaults to the entry's name.)

    References:
    \verbatim
        Monaghan, J. J. (1992). Smoothed particle hydrodynamics. Annu. Rev.
            Astron. Astrophys., 30, 543-574.
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
    \endverbatim

    Measurements: doc/developer/classNotes/artificialViscosity.md.

See also
    Foam::sphEffects::solidStress
    doc/theory/solids.md

SourceFiles
    artificialViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_artificialViscosity_H
#define sphEffects_artificialViscosity_H

#include "sphEffect.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace sphEffects
{

class artificialViscosity
:
    public sphEffect
{
    scalar alpha_;
    scalar beta_;
    scalarList c_;

public:

    TypeName("artificialViscosity");

    artificialViscosity
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~artificialViscosity() = default;

    virtual bool solidOnly() const { return true; }

    virtual void describe(Ostream& os) const;

    virtual wordList keys() const
    {
        return joinKeys(sphEffect::keys(), {"alpha", "beta"});
    }

    virtual void addAcceleration
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vectorField& U,
        vectorField& a
    ) const;
};

} // End namespace sphEffects
} // End namespace Foam

#endif
