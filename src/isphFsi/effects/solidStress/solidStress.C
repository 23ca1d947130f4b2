#include "solidStress.H"
#include "neighbourList.H"
#include "sphKernel.H"
#include "kernelCorrection.H"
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

const Foam::Enum<Foam::sphEffects::solidStress::gradientType>
Foam::sphEffects::solidStress::gradientNames
({
    { gradientType::plain, "plain" },
    { gradientType::corrected, "corrected" },
});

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
    artificial_(materials.size(), false),
    epsilon_(materials.size(), 0.0),
    n_(materials.size(), 4.0),
    factor_(dict.getOrDefault<scalar>("deltaTFactor", 0.25)),
    gradient_
    (
        gradientNames.getOrDefault("gradient", dict, gradientType::corrected)
    ),
    hourglass_(dict.getOrDefault<scalar>("hourglassControl", 0.1)),
    c_(materials.size(), 0.0)
{
    if (hourglass_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "hourglassControl must be >= 0, not " << hourglass_
            << exit(FatalIOError);
    }
    forAll(materials, i)
    {
        G_[i] = materials[i].shearModulus();
        if (materials.explicitPressure()[i]) Keos_[i] = materials.bulk()[i];
        const sphMaterials::hypoelasticSolid* s =
            dynamic_cast<const sphMaterials::hypoelasticSolid*>(&materials[i]);
        if (s)
        {
            artificial_[i] = s->artificialStress();
            epsilon_[i] = s->epsilon();
            n_[i] = s->exponent();
        }
        c_[i] = Foam::sqrt((4*G_[i]/3 + Keos_[i])/materials.rho0()[i]);
    }
}

Foam::symmTensor Foam::sphEffects::solidStress::jaumannRate
(
    const symmTensor& S,
    const tensor& gradU,
    const scalar G
)
{
    const symmTensor epsDot(symm(gradU));
    const tensor omega(skew(gradU));
    const tensor St(S);
    // S . omega^T + omega . S, symmetric for symmetric S and skew omega
    return 2*G*dev(epsDot) + symm((St & omega.T()) + (omega & St));
}

Foam::symmTensor Foam::sphEffects::solidStress::artificialStress
(
    const symmTensor& sigma,
    const scalar rho,
    const scalar epsilon,
    const label nDim
)
{
    const scalar k = -epsilon/sqr(rho);
    if (nDim == 2)
    {
        // Principal axes in the x-y plane (eq. 21), rotated stresses (22)
        const scalar theta =
            0.5*std::atan2(2*sigma.xy(), sigma.xx() - sigma.yy());
        const scalar c = std::cos(theta), s = std::sin(theta);
        const scalar sxx =
            c*c*sigma.xx() + 2*s*c*sigma.xy() + s*s*sigma.yy();
        const scalar syy =
            s*s*sigma.xx() - 2*s*c*sigma.xy() + c*c*sigma.yy();
        // Only tension is opposed (eq. 23), back to x-y (eq. 24)
        const scalar Rxx = sxx > 0 ? k*sxx : 0;
        const scalar Ryy = syy > 0 ? k*syy : 0;
        return symmTensor
        (
            c*c*Rxx + s*s*Ryy, s*c*(Rxx - Ryy), 0,
            s*s*Rxx + c*c*Ryy, 0,
            0
        );
    }
    // 3D: the same in the eigenbasis of sigma
    const vector lambda(eigenValues(sigma));
    const tensor V(eigenVectors(sigma, lambda));
    symmTensor R(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (lambda[d] > 0)
        {
            const vector e(d == 0 ? V.x() : (d == 1 ? V.y() : V.z()));
            R += (k*lambda[d])*sqr(e);
        }
    }
    return R;
}

void Foam::sphEffects::solidStress::describe(Ostream& os) const
{
    os  << "solidStress: deviatoric stress of the hypoelastic solids"
        << " (Jaumann rate, eqs. 6-8; divergence with artificial stress,"
        << " eq. 27; explicit pressure of the solids with pressureModel"
        << " equationOfState), built because the scene has a solid; velocity"
        << " gradient " << gradientNames[gradient_]
        << ", hourglass control ";
    if (hourglass_ > 0) os << hourglass_;
    else os << "off";
}

void Foam::sphEffects::solidStress::updateState
(
    sphParticles& particles,
    const neighbourList& nbrs,
    const scalar dt
) const
{
    const label n = particles.size();
    const label nDim = particles.nDim();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    const labelList& mat = particles.material();
    const vectorField& U = particles.U();
    symmTensorField& S = particles.S();
    scalarField& p = particles.p();
    gradU_.setSize(n);
    psi_.setSize(nbrs.nPairs());
    rev_.setSize(nbrs.nPairs());

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const label k0 = nbrs.begin(i), k1 = nbrs.end(i);
        if (kind[i] != sphParticles::SOLID)
        {
            for (label k = k0; k < k1; ++k) { psi_[k] = Zero; rev_[k] = -1; }
            continue;
        }
        // Gradient weights psi_ab over the solid neighbours: grad f_a =
        // sum_b (f_b - f_a) psi_ab.  Kernel-corrected (Bonet & Lok 1999):
        // exact for linear fields also on the support cut by the solid's
        // surface, where the plain sum gives about half the strain rate
        tensor L(tensor::I);
        if (gradient_ == gradientType::corrected)
        {
            tensor M(Zero);
            for (label k = k0; k < k1; ++k)
            {
                const label j = nbrs.nbr(k);
                if (kind[j] != sphParticles::SOLID) continue;
                M += m[j]/rho[j]*(nbrs.gradW(k)*(x[j] - x[i]));
            }
            L = kernelCorrection(M, nDim);
        }
        tensor gradU(Zero);
        for (label k = k0; k < k1; ++k)
        {
            const label j = nbrs.nbr(k);
            psi_[k] = Zero;
            rev_[k] = -1;
            if (kind[j] != sphParticles::SOLID) continue;
            psi_[k] = m[j]/rho[j]*(L & nbrs.gradW(k));
            gradU += (U[j] - U[i])*psi_[k];
            // The pair (b, a) in b's row, for the adjoint divergence
            for (label q = nbrs.begin(j); q < nbrs.end(j); ++q)
            {
                if (nbrs.nbr(q) == i) { rev_[k] = q; break; }
            }
        }
        gradU_[i] = gradU;
        S[i] += dt*jaumannRate(S[i], gradU, G_[mat[i]]);
        p[i] -= dt*Keos_[mat[i]]*tr(gradU);
    }
}

void Foam::sphEffects::solidStress::addAcceleration
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const vectorField& U,
    vectorField& a
) const
{
    const label n = particles.size();
    const label nDim = particles.nDim();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const scalarField& p = particles.p();
    const labelList& kind = particles.kind();
    const labelList& mat = particles.material();
    const symmTensorField& S = particles.S();
    const scalar Wdx = nbrs.kernel().W(particles.dx());
    const vectorField& x = particles.x();
    const scalar h = nbrs.kernel().h();
    const scalar eta2 = sqr(0.1*h);

    R_.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        R_[i] =
            (kind[i] == sphParticles::SOLID && artificial_[mat[i]])
          ? artificialStress
            (
                S[i] - p[i]*symmTensor::I, rho[i], epsilon_[mat[i]], nDim
            )
          : symmTensor::zero;
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] != sphParticles::SOLID || !particles.moves(i)) continue;
        // Divergence adjoint to the velocity gradient, each end of the
        // pair with its own weights (psi-hat = psi / V):
        //     a_a = sum_b m_b (sigma_a/rho_a^2 . psi_ab - sigma_b/rho_b^2 . psi_ba)
        // so that the pair forces stay equal and opposite and the stress
        // power balances the kinetic energy; consistent also in the
        // solid's outer layers, where the plain sum carries about half of
        // the stress gradient and half of a thin plate's bending
        // stiffness sits.  With an explicit pressure the pair carries the
        // total stress S - p I (the pressure gradient then skips the pair)
        const bool eosI = Keos_[mat[i]] > 0;
        const symmTensor Ti
        (
            (S[i] - (eosI ? p[i] : 0)*symmTensor::I)/sqr(rho[i])
        );
        const scalar Vi = m[i]/rho[i];
        const scalar ni = n_[mat[i]];
        const scalar nuHg = hourglass_*c_[mat[i]]*h;
        vector ai(Zero);
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (kind[j] != sphParticles::SOLID) continue;
            const vector& gW = nbrs.gradW(k);
            const bool eos = eosI && Keos_[mat[j]] > 0;
            const symmTensor Sj
            (
                S[j] - (eos ? p[j] : 0)*symmTensor::I
            );
            const vector psiAB(psi_[k]*(rho[j]/m[j]));
            const vector psiBA
            (
                rev_[k] >= 0 ? psi_[rev_[k]]/Vi : vector(-gW)
            );
            vector f((Ti & psiAB) - ((Sj/sqr(rho[j])) & psiBA));
            if (eosI && !eos)
            {
                // i's pressure stays with the symmetric pressure gradient
                f += (p[i]/sqr(rho[i]))*psiAB;
            }
            const symmTensor Rij(R_[i] + R_[j]);
            if (Rij != symmTensor::zero)
            {
                f += Foam::pow(nbrs.W(k)/Wdx, ni)*(Rij & gW);
            }
            ai += m[j]*f;
            if (nuHg > 0)
            {
                const vector rji(x[j] - x[i]);
                const vector e
                (
                    U[j] - U[i] - (0.5*(gradU_[i] + gradU_[j]) & rji)
                );
                ai += (2*nuHg*m[j]/rho[j]*(rji & gW)/(magSqr(rji) + eta2))*e;
            }
        }
        a[i] += ai;
    }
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
