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

#include "solidModel.H"
#include "sphKernel.H"
#include "hypoelasticSolid.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(solidModel, 0);
    defineRunTimeSelectionTable(solidModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidModel::solidModel
(
    const dictionary& dict,
    const sphMaterialList& materials
)
:
    G_(materials.size(), 0.0),
    Keos_(materials.size(), 0.0),
    c_(materials.size(), 0.0),
    gradient_(kernelGradient::New(dict)),
    hourglass_(dict),
    artificialStress_(materials),
    clamps_(dict),
    bodies_(dict)
{
    forAll(materials, i)
    {
        G_[i] = materials[i].shearModulus();
        if (materials.explicitPressure()[i]) Keos_[i] = materials.bulk()[i];
        c_[i] = Foam::sqrt((4*G_[i]/3 + Keos_[i])/materials.rho0()[i]);
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::solidModel> Foam::solidModel::New
(
    const dictionary& dict,
    const sphMaterialList& materials
)
{
    const word configuration
    (
        dict.getOrDefault<word>("configuration", "current")
    );

    autoPtr<solidModel> model
    (
        selectFrom<solidModel>
        (
            dict, configuration, "configuration", dict, materials
        )
    );
    model->checkArtificialStress(dict, materials);
    return model;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solidModel::checkArtificialStress
(
    const dictionary& dict,
    const sphMaterialList& materials
) const
{
    forAll(materials, i)
    {
        // Artificial stress counters the tensile instability of the
        // current pairs; the pairs of x0 have none, and its pair force
        // (of the x0 kernel, not derived from the strain) then feeds
        // the solid: the H/16 plate diverged at 0.066 s
        if (artificialStress_.on(i) && !artificialStressAllowed())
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
    }
}


void Foam::solidModel::prepareDivergence
(
    const sphParticles& particles,
    const neighbourList& nbrs
) const
{
    const label n = particles.size();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const scalarField& p = particles.p();
    const labelList& mat = particles.material();
    const symmTensorField& S = particles.S();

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
        gradient_->adjointStress
        (
            particles, nbrs, particles.body(), etaK, etaV_
        );
    }
}


Foam::vector Foam::solidModel::bondedPairForce
(
    const sphParticles& particles,
    const label i,
    const label j,
    const tensor& Ti,
    const vector& psiAB,
    const vector& psiBA,
    const bool eosI,
    const bool eos,
    const bool ghostI
) const
{
    const scalarField& rho = particles.rho();
    const scalarField& p = particles.p();
    const symmTensorField& S = particles.S();
    const tensor Sj
    (
        (clamps_.stressed(particles, j) ? 1 : 0)
       *(S[j] - (eos ? p[j] : 0)*symmTensor::I)
      - etaV_[j]
    );
    vector f((Ti & psiAB) - ((Sj/sqr(rho[j])) & psiBA));
    if (eosI && !eos && !ghostI)
    {
        // i's pressure stays with the symmetric pressure gradient
        f += (p[i]/sqr(rho[i]))*psiAB;
    }
    return f;
}


// Divergence adjoint to the velocity gradient, each end of the pair with
// its own weights (psi-hat = psi / V):
//     a_a = sum_b m_b (sigma_a/rho_a^2 . psi_ab - sigma_b/rho_b^2 . psi_ba)
// so that the pair forces stay equal and opposite and the stress power
// balances the kinetic energy; consistent also in the solid's outer
// layers, where the plain sum carries about half of the stress gradient
// and half of a thin plate's bending stiffness sits.  With an explicit
// pressure the pair carries the total stress S - p I (the pressure
// gradient then skips the pair).  A ghost has no stress of its own (its
// strain is its image's, counted there): it only carries the velocity
// data of the stencils crossing the clamp face, and its force goes to its
// image
Foam::vector Foam::solidModel::divergence
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& Ug,
    const vectorField& xw,
    const scalar Wdx,
    const label i
) const
{
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const scalarField& p = particles.p();
    const labelList& kind = particles.kind();
    const labelList& body = particles.body();
    const labelList& mat = particles.material();
    const symmTensorField& S = particles.S();
    const vectorField& x = particles.x();
    const scalar h = nbrs.kernel().h();
    const scalar eta2 = sqr(0.1*h);
    const vectorField& psi = gradient_->psi();
    const labelList& rev = gradient_->rev();

    const bool ghostI = clamps_.ghost(i);
    const scalar ownI = clamps_.stressed(particles, i) ? 1 : 0;
    const bool eosI = Keos_[mat[i]] > 0;
    const tensor Ti
    (
        (ownI*(S[i] - (eosI ? p[i] : 0)*symmTensor::I) - etaV_[i])
       /sqr(rho[i])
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
            // Contact of two bodies: nothing pulls; frictionless contact
            // by the normal tractions (with p alone the colliding rings at
            // dx 0.001 gained 1.8 % of their energy, with -n.sigma.n 0.3 %)
            if (eos && !ghostI)
            {
                bodyContact::addTraction
                (
                    ai, x[i] - x[j], p[i], p[j], S[i], S[j], m[j],
                    rho[i], rho[j], gW
                );
            }
            continue;
        }
        const vector psiAB(psi[k]*(rho[j]/m[j]));
        const vector psiBA(rev[k] >= 0 ? psi[rev[k]]/Vi : vector(-gW));
        vector f
        (
            bondedPairForce
            (
                particles, i, j, Ti, psiAB, psiBA, eosI, eos, ghostI
            )
        );
        artificialStress_.addPairTerm(f, i, j, nbrs.W(k), Wdx, ni, gW);
        ai += m[j]*f;
        if (ghostI || nuHg <= 0) continue;
        // The weight with the separation the kernel gradient was taken
        // at: r.grad W(R) of the reference pairs goes as the cosine of the
        // pair's rotation, and would turn the damping into a drive past a
        // quarter turn
        solidStabilisation::hourglassControl::addPairTerm
        (
            ai, nuHg, m[j], rho[j], Ug[j] - Ug[i], gradU_[i], gradU_[j],
            x[j] - x[i], xw[j] - xw[i], gW, eta2
        );
    }
    return ai;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidModel::describe(Ostream& os) const
{
    os  << "velocity gradient " << gradient_->type();
    gradient_->describe(os);
    os  << ", clamp " << clampMirror::clampNames[clamps_.clamp()]
        << ", configuration " << configuration();
    describeConfiguration(os);
    os  << ", bodies " << bodyContact::bodiesNames[bodies_.bodies()];
    if (bodies_.bodies() == bodyContact::separate)
    {
        os  << " (stress within each body, contact by normal traction)";
    }
    os  << ", hourglass control ";
    if (hourglass_.on()) os << hourglass_.alpha();
    else os << "off";
}


void Foam::solidModel::updateState
(
    sphParticles& particles,
    const neighbourList& current,
    const scalar dt
) const
{
    const neighbourList& nbrs = pairs(particles, current);
    const label n = particles.size();
    const labelList& kind = particles.kind();
    const labelList& mat = particles.material();
    const vectorField& U = particles.U();
    symmTensorField& S = particles.S();
    scalarField& p = particles.p();
    // The bodies, found once, live with the particles (XSPH reads them)
    if (particles.body().size() != n)
    {
        bodies_.findBodies(particles, current);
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


void Foam::solidModel::addAcceleration
(
    const sphParticles& particles,
    const neighbourList& current,
    const vectorField& U,
    vectorField& a
) const
{
    const neighbourList& nbrs = pairs(particles, current);
    const label n = particles.size();
    const labelList& kind = particles.kind();
    // The positions the kernel gradients are taken at (x, or x0 with a
    // total Lagrangian model)
    const vectorField& xw = kernelPositions(particles);
    const scalar Wdx = nbrs.kernel().W(particles.dx());

    // Velocity with the clamped particles' ghosts
    const vectorField& Ug = clamps_.ghosted(U);
    clamps_.noneUnlessFound(n);
    vectorField& ghostA = clamps_.ghostAcceleration(n);
    prepareDivergence(particles, nbrs);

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
        const vector ai(divergence(particles, nbrs, Ug, xw, Wdx, i));
        if (particles.moves(i)) a[i] += ai;
        else ghostA[i] = ai;
    }
    // A ghost's velocity is minus its image's, so the force on the ghost
    // acts on the image with the opposite sign (the adjoint of the ghost
    // map: energy balances)
    clamps_.passToImages(particles.m(), a);
}


// ************************************************************************* //
