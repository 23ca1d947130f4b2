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
    Foam::sphEffects::particleShifting

Description
    Fickian particle shifting of Lind, Xu, Stansby & Rogers (2012), with
    the diffusion coefficient of Skillen et al. (2013): fluid particles are
    moved down the gradient of particle concentration,

        dr_a = -D grad C_a,   grad C_a = sum_b V_b grad_a W_ab,
        D    = A h |u_a| dt

    so the distribution stays regular and no voids open along streamlines.
    At the free surface and next to it only the tangential part is kept
    (dr - (dr . n) n, n = grad C/|grad C|), so the surface does not diffuse.
    The shift is limited to maxShift dx.

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        particleShifting { coefficient 2; maxShift 0.1; }
    }
    \endverbatim

    \table
        Property    | Description                     | Required | Default
        type        | Type name: particleShifting     | no       | name
        coefficient | A in D = A h abs(u) dt, >= 0    | no       | 2
        maxShift    | largest shift, a fraction of dx | no       | 0.1
    \endtable
    (type defaults to the entry's name.)

    References:
    \verbatim
        Lind, S. J., Xu, R., Stansby, P. K., Rogers, B. D. (2012).
            Incompressible smoothed particle hydrodynamics for free-surface
            flows: a generalised diffusion-based algorithm for stability
            and validations for impulsive flows and propagating waves.
            J. Comput. Phys., 231, 1499-1523.
        Skillen, A., Lind, S., Stansby, P. K., Rogers, B. D. (2013).
            Incompressible smoothed particle hydrodynamics (SPH) with
            reduced temporal noise and generalised Fickian smoothing
            applied to body-water slam and efficient wave-body
            interaction. Comput. Methods Appl. Mech. Eng., 265, 163-173.
    \endverbatim

See also
    Foam::sphEffects::shiftingEffect
    Foam::sphEffects::particleCollisions
    doc/theory/fluidEffects.md

SourceFiles
    particleShifting.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_particleShifting_H
#define sphEffects_particleShifting_H

#include "shiftingEffect.H"

namespace Foam
{
namespace sphEffects
{

class particleShifting
:
    public shiftingEffect
{
public:

    TypeName("particleShifting");

    particleShifting
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~particleShifting() = default;

    virtual void describe(Ostream& os) const;

    virtual void shiftPositions
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const labelList& freeSurface,
        const scalar dt,
        vectorField& shift
    ) const;
};

} // End namespace sphEffects
} // End namespace Foam

#endif
