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

#include "secondOrderKernelGradient.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace kernelGradients
{
    defineTypeNameAndDebug(secondOrderKernelGradient, 0);
    addToRunTimeSelectionTable
    (
        kernelGradient,
        secondOrderKernelGradient,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kernelGradients::secondOrderKernelGradient::secondOrderKernelGradient
(
    const dictionary& dict
)
:
    kernelGradient(dict, true),
    nCorrections_(dict.getOrDefault<label>("hessianCorrections", 2))
{
    if (nCorrections_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "hessianCorrections must be >= 1, not " << nCorrections_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::kernelGradients::secondOrderKernelGradient::weightsBuilt
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& body
) const
{
    const label n = particles.size();
    const vectorField& x = particles.x();
    const labelList& kind = particles.kind();
    forAll(T_, d) T_[d].setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        for (direction d = 0; d < 3; ++d) T_[d][i] = Zero;
        if (kind[i] != sphParticles::SOLID) continue;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (!sphParticles::bonded(kind, body, i, j)) continue;
            const symmTensor rr(0.5*sqr(x[j] - x[i]));
            for (direction d = 0; d < 3; ++d)
            {
                T_[d][i] += psi_[k][d]*rr;
            }
        }
    }
}


void Foam::kernelGradients::secondOrderKernelGradient::correct
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    tensorField& G
) const
{
    const label n = particles.size();
    const labelList& kind = particles.kind();

    // Deferred Hessian correction: the linear-exact gradient G of a
    // quadratic field errs by T : H, T_a = (1/2) sum_b psi_ab (x) r_ab (x)
    // r_ab, which vanishes on a symmetric support but is O(h) where the
    // surface cuts it (the outer layers of a bent plate, where its bending
    // stiffness sits).  With H = G[G f] the error is T : G[T : H], again
    // O(h) but smaller; repeated, the corrections sum the series
    //     G2 f = sum_k (-T : G)^k G f,   k = 0 .. nCorrections,
    // whose limit is exact for quadratic fields
    term_ = G;
    next_.setSize(n);
    for (label it = 0; it < nCorrections_; ++it)
    {
        const tensorField& term = term_;
        tensorField& next = next_;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            next[i] = Zero;
            if (kind[i] != sphParticles::SOLID) continue;
            // H[c](e, f) = d2 term_c / dx_e dx_f
            tensor H[3] = {Zero, Zero, Zero};
            for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
            {
                const tensor dG(term[nbrs.nbr(k)] - term[i]);
                H[0] += dG.x()*psi_[k];
                H[1] += dG.y()*psi_[k];
                H[2] += dG.z()*psi_[k];
            }
            for (direction c = 0; c < 3; ++c)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    next[i](c, d) = -(H[c] && T_[d][i]);
                }
            }
        }
        G += next_;
        term_.swap(next_);
    }
}


void Foam::kernelGradients::secondOrderKernelGradient::adjointStress
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& body,
    tensorField& etaK,
    tensorField& etaV
) const
{
    // The divergence adjoint to the second-order gradient G2 = G - T:G[G]
    // is the adjoint divergence of an effective stress
    //     sigma~_b = sigma_b - eta_b / V_b,
    //     eta_b = sum_a zeta_a . psi_ab - zeta_b . sum_c psi_bc,
    //     zeta_a,c = V_a sum_d sigma_a,cd T_a,d
    // (the adjoint of G applied to zeta = V sigma . T), so that the
    // stress power still balances the kinetic energy
    // eta_0 = V sigma, eta_k = G^T (T^T eta_(k-1)),
    // sigma~ = sigma - sum_k>=1 (-1)^(k+1) eta_k / V
    const label n = particles.size();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    zeta_.setSize(n);
    List<FixedList<symmTensor, 3>>& zeta = zeta_;
    for (label it = 0; it < nCorrections_; ++it)
    {
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            zeta[i] = symmTensor::zero;
            if (kind[i] != sphParticles::SOLID) continue;
            for (direction c = 0; c < 3; ++c)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    zeta[i][c] += etaK[i](c, d)*T_[d][i];
                }
            }
        }
        const scalar sign = (it % 2 == 0) ? 1 : -1;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            etaK[i] = Zero;
            if (kind[i] != sphParticles::SOLID) continue;
            vector sumPsi(Zero);
            tensor eta(Zero);
            for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
            {
                const label j = nbrs.nbr(k);
                if (!sphParticles::bonded(kind, body, i, j)) continue;
                sumPsi += psi_[k];
                if (rev_[k] < 0) continue;
                const vector& psiJI = psi_[rev_[k]];
                for (direction c = 0; c < 3; ++c)
                {
                    const vector row(zeta[j][c] & psiJI);
                    eta(c, 0) += row.x();
                    eta(c, 1) += row.y();
                    eta(c, 2) += row.z();
                }
            }
            for (direction c = 0; c < 3; ++c)
            {
                const vector row(zeta[i][c] & sumPsi);
                eta(c, 0) -= row.x();
                eta(c, 1) -= row.y();
                eta(c, 2) -= row.z();
            }
            etaK[i] = eta;
            etaV[i] += sign*eta/(m[i]/rho[i]);
        }
    }
}


void Foam::kernelGradients::secondOrderKernelGradient::describe
(
    Ostream& os
) const
{
    os  << " (" << nCorrections_ << " Hessian corrections)";
}


// ************************************************************************* //
