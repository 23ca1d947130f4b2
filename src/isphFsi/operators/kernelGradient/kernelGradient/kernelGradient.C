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

#include "kernelGradient.H"
#include "kernelCorrection.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(kernelGradient, 0);
    defineRunTimeSelectionTable(kernelGradient, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::kernelGradient> Foam::kernelGradient::New
(
    const dictionary& dict
)
{
    const word gradientType
    (
        dict.getOrDefault<word>("gradient", "secondOrder")
    );

    return selectFrom<kernelGradient>(dict, gradientType, "gradient", dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::kernelGradient::update
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const labelList& body
) const
{
    const label n = particles.size();
    const label nDim = particles.nDim();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    psi_.setSize(nbrs.nPairs());
    rev_.setSize(nbrs.nPairs());

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const label k0 = nbrs.begin(i), k1 = nbrs.end(i);
        for (label k = k0; k < k1; ++k) { psi_[k] = Zero; rev_[k] = -1; }
        if (kind[i] != sphParticles::SOLID) continue;
        // Gradient weights psi_ab over the solid neighbours: grad f_a =
        // sum_b (f_b - f_a) psi_ab.  Kernel-corrected (Bonet & Lok 1999):
        // exact for linear fields also on the support cut by the solid's
        // surface, where the plain sum gives about half the strain rate
        tensor L(tensor::I);
        if (correctKernel_)
        {
            tensor M(Zero);
            for (label k = k0; k < k1; ++k)
            {
                const label j = nbrs.nbr(k);
                if (!sphParticles::bonded(kind, body, i, j)) continue;
                M += m[j]/rho[j]*(nbrs.gradW(k)*(x[j] - x[i]));
            }
            L = kernelCorrection(M, nDim);
        }
        for (label k = k0; k < k1; ++k)
        {
            const label j = nbrs.nbr(k);
            if (!sphParticles::bonded(kind, body, i, j)) continue;
            psi_[k] = m[j]/rho[j]*(L & nbrs.gradW(k));
            // The pair (b, a) in b's row, for the adjoint divergence
            for (label q = nbrs.begin(j); q < nbrs.end(j); ++q)
            {
                if (nbrs.nbr(q) == i) { rev_[k] = q; break; }
            }
        }
    }

    weightsBuilt(particles, nbrs, body);
}


void Foam::kernelGradient::gradient
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& f,
    tensorField& G
) const
{
    const label n = particles.size();
    const labelList& kind = particles.kind();
    G.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        tensor g(Zero);
        if (kind[i] == sphParticles::SOLID)
        {
            for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
            {
                g += (f[nbrs.nbr(k)] - f[i])*psi_[k];
            }
        }
        G[i] = g;
    }

    correct(particles, nbrs, G);
}


// ************************************************************************* //
