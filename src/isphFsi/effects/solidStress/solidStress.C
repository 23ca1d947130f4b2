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
#include "solidStress.H"
#include "neighbourList.H"
#include "sphKernel.H"
#include "hypoelasticSolid.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEffects
{
    defineTypeNameAndDebug(solidStress, 0);
    addToRunTimeSelectionTable(sphEffect, solidStress, dictionary);
}
}

Foam::sphEffects::solidStress::solidStress
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    sphEffect(name, dict, materials),
    G_(materials.size(), 0.0),
    Keos_(materials.size(), 0.0),
    factor_(dict.getOrDefault<scalar>("deltaTFactor", 0.25)),
    gradient_(kernelGradient::New(dict)),
    hourglass_(dict),
    artificialStress_(materials),
    c_(materials.size(), 0.0),
    model_(solidModel::New(dict)),
    bodies_(dict),
    clamps_(dict)
{
    forAll(materials, i)
    {
        G_[i] = materials[i].shearModulus();
        if (materials.explicitPressure()[i]) Keos_[i] = materials.bulk()[i];
        // Artificial stress counters the tensile instability of the
        // current pairs; the pairs of x0 have none, and its pair force
        // (of the x0 kernel, not derived from the strain) then feeds
        // the solid: the H/16 plate diverged at 0.066 s
        if
        (
            artificialStress_.on(i)
         && !model_->artificialStressAllowed()
        )
        {
            FatalIOErrorInFunction(dict)
                << "solidStress configuration reference: material "
                << materials[i].name() << " has artificialStress on,"
                << " which this configuration needs not and cannot"
                << " take (the pairs of x0 have no tensile instability;"
                << " with it an oscillating plate diverges): set"
                << " artificialStress off; in its dictionary of"
                << " materials, or configuration current"
                << exit(FatalIOError);
        }
        c_[i] = Foam::sqrt((4*G_[i]/3 + Keos_[i])/materials.rho0()[i]);
    }
}

void Foam::sphEffects::solidStress::describe(Ostream& os) const
{
    os  << "solidStress: deviatoric stress of the hypoelastic solids"
        << " (Jaumann rate, eqs. 6-8; divergence with artificial stress,"
        << " eq. 27; explicit pressure of the solids with pressureModel"
        << " equationOfState), built because the scene has a solid; velocity"
        << " gradient " << gradient_->type();
    gradient_->describe(os);
    os  << ", clamp " << clampMirror::clampNames[clamps_.clamp()]
        << ", configuration " << model_->configuration();
    model_->describe(os);
    os  << ", bodies " << bodyContact::bodiesNames[bodies_.bodies()];
    if (bodies_.bodies() == bodyContact::separate)
    {
        os  << " (stress within each body, contact by normal traction)";
    }
    os  << ", hourglass control ";
    if (hourglass_.on()) os << hourglass_.alpha();
    else os << "off";
}

void Foam::sphEffects::solidStress::updateState
(
    sphParticles& particles,
    const neighbourList& currentPairs,
    const scalar dt
) const
{
    const neighbourList& nbrs = model_->pairs(particles, currentPairs);
    const label n = particles.size();
    const labelList& kind = particles.kind();
    const labelList& mat = particles.material();
    const vectorField& U = particles.U();
    symmTensorField& S = particles.S();
    scalarField& p = particles.p();
    // The bodies, found once, live with the particles (XSPH reads them)
    if (particles.body().size() != n)
    {
        bodies_.findBodies(particles, currentPairs);
    }
    gradient_->update(particles, nbrs, particles.body());

    if (!clamps_.found(n)) clamps_.find(particles, nbrs);
    gradient_->gradient(particles, nbrs, clamps_.ghosted(U), gradU_);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] != sphParticles::SOLID) continue;
        S[i] +=
            dt*sphMaterials::hypoelasticSolid::jaumannRate
            (
                S[i], gradU_[i], G_[mat[i]]
            );
        p[i] -= dt*Keos_[mat[i]]*tr(gradU_[i]);
    }
}

void Foam::sphEffects::solidStress::addAcceleration
(
    const sphParticles& particles,
    const neighbourList& currentPairs,
    const vectorField& U,
    vectorField& a
) const
{
    const neighbourList& nbrs = model_->pairs(particles, currentPairs);
    const label n = particles.size();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const scalarField& p = particles.p();
    const labelList& kind = particles.kind();
    const labelList& body = particles.body();
    const labelList& mat = particles.material();
    const symmTensorField& S = particles.S();
    const scalar Wdx = nbrs.kernel().W(particles.dx());
    const vectorField& x = particles.x();
    // The positions the kernel gradients are taken at (x, or x0 with a
    // total Lagrangian model)
    const vectorField& xw = model_->kernelPositions(particles);
    const scalar h = nbrs.kernel().h();
    const scalar eta2 = sqr(0.1*h);
    const vectorField& psi = gradient_->psi();
    const labelList& rev = gradient_->rev();

    // Velocity with the clamped particles' ghosts
    const vectorField& Ug = clamps_.ghosted(U);
    clamps_.noneUnlessFound(n);
    vectorField& ghostA = clamps_.ghostAcceleration(n);
    artificialStress_.update
    (
        particles,
        [&](const label i) { return clamps_.stressed(particles, i); }
    );

    etaV_.setSize(n);
    etaV_ = Zero;
    if (gradient_->adjointCorrected())
    {
        // eta_0 = V sigma of each particle carrying its own stress
        tensorField& etaK = etaK_;
        etaK.setSize(n);
        forAll(etaK, i)
        {
            etaK[i] = Zero;
            if (!clamps_.stressed(particles, i)) continue;
            etaK[i] =
                m[i]/rho[i]
               *(S[i] - (Keos_[mat[i]] > 0 ? p[i] : 0)*symmTensor::I);
        }
        gradient_->adjointStress(particles, nbrs, body, etaK, etaV_);
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if
        (
            kind[i] != sphParticles::SOLID
         || (!particles.moves(i) && !clamps_.ghost(i))
        )
        {
            continue;
        }
        // Divergence adjoint to the velocity gradient, each end of the
        // pair with its own weights (psi-hat = psi / V):
        //     a_a = sum_b m_b (sigma_a/rho_a^2 . psi_ab - sigma_b/rho_b^2 . psi_ba)
        // so that the pair forces stay equal and opposite and the stress
        // power balances the kinetic energy; consistent also in the
        // solid's outer layers, where the plain sum carries about half of
        // the stress gradient and half of a thin plate's bending
        // stiffness sits.  With an explicit pressure the pair carries the
        // total stress S - p I (the pressure gradient then skips the pair)
        // A ghost has no stress of its own (its strain is its image's,
        // counted there): it only carries the velocity data of the stencils
        // crossing the clamp face, and its force goes to its image
        const bool ghostI = clamps_.ghost(i);
        const scalar ownI = clamps_.stressed(particles, i) ? 1 : 0;
        const bool eosI = Keos_[mat[i]] > 0;
        const tensor Ti
        (
            (
                ownI*(S[i] - (eosI ? p[i] : 0)*symmTensor::I)
              - etaV_[i]
            )/sqr(rho[i])
        );
        const scalar Vi = m[i]/rho[i];
        const scalar ni = artificialStress_.exponent(mat[i]);
        const scalar nuHg = hourglass_.nu(c_[mat[i]], h);
        vector ai(Zero);
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (kind[j] != sphParticles::SOLID) continue;
            const vector& gW = nbrs.gradW(k);
            const bool eos = eosI && Keos_[mat[j]] > 0;
            if (body[j] != body[i])
            {
                // Contact of two bodies: nothing pulls (no stress is
                // shared across the contact)
                if (eos && !ghostI)
                {
                    // Frictionless contact by the normal tractions (the
                    // deviatoric part counts: with p alone the colliding
                    // rings at dx 0.001 gained 1.8 % of their energy in
                    // the contact, with -n.sigma.n 0.3 %)
                    bodyContact::addTraction
                    (
                        ai, x[i] - x[j], p[i], p[j], S[i], S[j], m[j],
                        rho[i], rho[j], gW
                    );
                }
                continue;
            }
            const tensor Sj
            (
                (clamps_.stressed(particles, j) ? 1 : 0)
               *(S[j] - (eos ? p[j] : 0)*symmTensor::I)
              - etaV_[j]
            );
            const vector psiAB(psi[k]*(rho[j]/m[j]));
            const vector psiBA
            (
                rev[k] >= 0 ? psi[rev[k]]/Vi : vector(-gW)
            );
            vector f((Ti & psiAB) - ((Sj/sqr(rho[j])) & psiBA));
            if (eosI && !eos && !ghostI)
            {
                // i's pressure stays with the symmetric pressure gradient
                f += (p[i]/sqr(rho[i]))*psiAB;
            }
            artificialStress_.addPairTerm(f, i, j, nbrs.W(k), Wdx, ni, gW);
            ai += m[j]*f;
            if (ghostI) continue;
            if (nuHg > 0)
            {
                const vector rji(x[j] - x[i]);
                // The weight with the separation the kernel gradient was
                // taken at: r.grad W(R) of the reference pairs goes as the
                // cosine of the pair's rotation, and would turn the
                // damping into a drive past a quarter turn
                const vector rw(xw[j] - xw[i]);
                solidStabilisation::hourglassControl::addPairTerm
                (
                    ai, nuHg, m[j], rho[j], Ug[j] - Ug[i], gradU_[i],
                    gradU_[j], rji, rw, gW, eta2
                );
            }
        }
        if (particles.moves(i)) a[i] += ai;
        else ghostA[i] = ai;
    }
    // A ghost's velocity is minus its image's, so the force on the ghost
    // acts on the image with the opposite sign (the adjoint of the ghost
    // map: energy balances).  Each free particle is the image of at most
    // one ghost
    clamps_.passToImages(m, a);
}

Foam::scalar Foam::sphEffects::solidStress::maxDeltaT
(
    const sphParticles&,
    const scalar h
) const
{
    const scalar c = max(c_);
    return c > 0 ? factor_*h/c : GREAT;
}
