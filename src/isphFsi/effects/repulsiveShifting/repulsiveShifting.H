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
    Foam::sphEffects::repulsiveShifting

Description
    Particle shifting of Xu, Stansby & Laurence (2009): each fluid particle
    is moved away from its neighbours by an inverse-square repulsion,

        dr_a = C alpha rbar_a^2 sum_b e_ab/r_ab^2,
        e_ab = r_ab/|r_ab|,  rbar_a = (1/N_a) sum_b |r_ab|,
        alpha = max_fluid |u| dt,

    capped at maxShift dx.  Unlike the Fickian shifting (particleShifting),
    whose push on a close pair vanishes with the kernel gradient as r -> 0,
    this one grows as the pair closes, so it breaks up the pairs that the
    projection cannot see (the divergence of a pair's relative velocity
    vanishes with the gradient too).  Which neighbours push:
      - water neighbours within the support, walls and solids only when
        closer than dx (at rest the first water layer sits dx from theirs,
        so a wall does not push water at rest; their far push along a
        floor drives the dam-break front);
      - a free-surface particle: only neighbours closer than dx (its
        missing half support would push it out);
      - at and next to the free surface only the tangential part is kept
        (n = grad C/|grad C|, grad C = sum_b V_b grad_a W_ab), so the
        surface does not diffuse; except the push of pairs closer than
        dx/2, kept whole (no surface has that shape).
    On a lattice the sum is zero by symmetry, and alpha is zero at rest.

Usage
    In constant/sphProperties:
    \verbatim
    effects
    {
        repulsiveShifting { coefficient 0.1; maxShift 0.1; }
    }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        type        | Type name: repulsiveShifting       | no       | name
        coefficient | C in dr = C alpha ..., >= 0        | no       | 0.1
        maxShift    | largest shift, a fraction of dx    | no       | 0.1
    \endtable
    (type defaults to the entry's name.)  Xu et al. used C = 0.01-0.1.  With
    0.1 and densityCorrection 0.015 the closed dam break at L/40 stays
    ordered to 2 s (closest pair 0.445 dx); 0.01 and 0.02 fail by single
    free-surface pairs (doc/theory/fluidEffects.md).

    References:
    \verbatim
        Xu, R., Stansby, P., Laurence, D. (2009).
            Accuracy and stability in incompressible SPH (ISPH) based on
            the projection method and a new approach.
            J. Comput. Phys., 228, 6703-6725.
    \endverbatim

See also
    Foam::sphEffects::shiftingEffect
    Foam::sphEffects::particleShifting
    doc/theory/fluidEffects.md

SourceFiles
    repulsiveShifting.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_repulsiveShifting_H
#define sphEffects_repulsiveShifting_H

#include "shiftingEffect.H"

namespace Foam
{
namespace sphEffects
{

class repulsiveShifting
:
    public shiftingEffect
{
public:

    TypeName("repulsiveShifting");

    repulsiveShifting
    (
        const word& name,
        const dictionary& dict,
        const sphMaterialList& materials
    );

    virtual ~repulsiveShifting() = default;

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

// ************************************************************************* //
