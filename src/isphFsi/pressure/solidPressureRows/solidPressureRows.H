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
    Foam::solidPressureRows

Description
    The rows of the solids whose pressure is an unknown of the pressure
    Poisson equation (pressureModel projection), made the step's own
    equation.  The implicit equation of state over the step, with the
    correction u^{n+1} = u* + dt a(p) of eq. 33,
        p_a = p_a^n - K dt div(u^{n+1})_a,
        div(v)_a = sum_b V_b (v_b - v_a) . grad W_ab                (30)
        a_b(p)   = -sum_c m_c (p_b + p_c)/(rho_b rho_c) grad W_bc   (33)
    scaled by m_a/dt, is the row
        m_a p_a/(K dt^2) + m_a sum_b w_b . a_b(p)
            = m_a p_a^n/(K dt^2) - m_a div(u*)_a/dt,
        w_b = V_b grad W_ab,    w_a = -sum_b w_b,
    over a and its neighbours that the correction moves: the operator is
    div a itself, over the neighbours' neighbours, not eq. 32's Laplacian.
    With eq. 32's operator the solid's pressure relaxes towards its
    neighbours' at each step by a share K dt^2/(rho h^2) that the
    correction does not carry out, and loses its memory p^n (measured on
    the oscillating plate: the pressure of bending stays near 0 and the
    period doubles).  With div a the rows hold a static state exactly.
    The solid's rows need no surface condition (its traction-free
    surface is the divergence's; p = 0 there drops the volumetric stress
    of bending).  The matrix is not symmetric (the symmetric solvers are
    refused by pressurePoisson's check).  Measured, and why this is not
    the default: doc/theory/fsiCoupling.md.

    The rows replace eq. 32's and the terms' entries in them; their right
    side is set to the known pressures' part, to which pressurePoisson
    adds the source and the equation of state's terms.  lambda of eq. 32
    multiplies the diagonal as on the other rows.

Usage
    Owned by pressurePoisson when the scene's solids are unknowns of the
    equation (no dictionary entries):
    \verbatim
    solidPressureRows rows;
    rows.assemble(particles, lambda, nbrs, sys);    // after eq. 32's rows
    \endverbatim

    References:
    \verbatim
        Amanifard, N., Hesan, M., Rahbar, B. (2011). An SPH approach for
            fluid-hypoelastic structure interactions with free surfaces.
            Conference paper, ISBN 978-988-19251-5-2 (the seed paper).
    \endverbatim

See also
    Foam::pressurePoisson
    Foam::solidPressureModels::projection

SourceFiles
    solidPressureRows.C

\*---------------------------------------------------------------------------*/

#ifndef solidPressureRows_H
#define solidPressureRows_H

#include "ppeTerm.H"
#include "neighbourList.H"
#include <vector>
#include <utility>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class solidPressureRows Declaration
\*---------------------------------------------------------------------------*/

class solidPressureRows
{
    // Private Data

        //- The rows rebuilt, their particles, and their (column, value)
        //  entries (kept between steps: no allocation once warm)
        DynamicList<label> rows_;
        std::vector<std::vector<std::pair<label, scalar>>> entries_;
        scalarField bRow_;
        //- Per thread: the row under assembly, dense over the particles
        std::vector<std::vector<scalar>> acc_;
        std::vector<std::vector<label>> mark_;
        std::vector<std::vector<label>> touched_;
        //- The rebuilt matrix before it replaces sys.A
        ppeMatrix A_;

public:

    solidPressureRows() = default;

    solidPressureRows(const solidPressureRows&) = delete;
    void operator=(const solidPressureRows&) = delete;

    //- Call f(c, coefficient) for each pressure p_c in a_b(p) (eq. 33
    //  above), c = b included; the dry particles (air) left out
    template<class F>
    static void forAcceleration
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const ppeAssembly& sys,
        const label b,
        const F& f
    )
    {
        const scalarField& m = particles.m();
        const scalarField& rho = particles.rho();
        vector self(Zero);
        for (label k = nbrs.begin(b); k < nbrs.end(b); ++k)
        {
            const label c = nbrs.nbr(k);
            if (sys.dry(c)) continue;
            const vector g(-(m[c]/(rho[b]*rho[c]))*nbrs.gradW(k));
            self += g;
            f(c, g);
        }
        f(b, self);
    }

    //- Rebuild the rows of the unknown solid particles of sys (kind SOLID,
    //  not a boundary); lambda per material on the diagonal.  Returns the
    //  number of rows rebuilt
    label assemble
    (
        const sphParticles& particles,
        const scalarList& lambda,
        const neighbourList& nbrs,
        ppeAssembly& sys
    );
};

} // End namespace Foam

#endif

// ************************************************************************* //
