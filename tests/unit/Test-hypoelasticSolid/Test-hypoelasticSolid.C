/*---------------------------------------------------------------------------*\
Application
    Test-hypoelasticSolid

Description
    The hypoelastic solid's point operations and stress divergence:
      - Jaumann rate under a rigid rotation (u = Omega x r): |S| stays
        constant and S(t) = R S0 R^T (1e-3 after half a turn, explicit
        Euler with Omega dt = 1e-4);
      - uniform simple shear du/dy = g: the analytic hypoelastic solution
        S_xy = G std::sin(g t), S_xx = -S_yy = G (1 - std::cos(g t)) (1e-4 at g t = 1);
      - artificial stress (eqs. 21-24 as corrected) is zero under
        compression and equals -epsilon sigma/rho^2 along the tension axis
        for uniaxial tension at 0 and 30 degrees, in 2D and 3D;
      - the divergence of a uniform deviatoric stress (eq. 27, with and
        without artificial stress) vanishes for interior lattice particles.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "solidStress.H"
#include "sphKernel.H"
#include "neighbourList.H"
#include "sphMaterialList.H"
#include "mathematicalConstants.H"
#include "point.H"
#include "testTools.H"

using namespace Foam;
using namespace Foam::testTools;
using constant::mathematical::pi;
typedef sphEffects::solidStress solid;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    const scalar G = 1e6;

    // Rigid rotation about z
    {
        const scalar Omega = 1, dt = 1e-4;
        tensor gradU(Zero);
        gradU.xy() = -Omega;    // u = -Omega y
        gradU.yx() = Omega;     // v =  Omega x
        const symmTensor S0(3e4, 1e4, 0, -2e4, 0, -1e4);
        symmTensor S(S0);
        const label nSteps = label(pi/Omega/dt);
        for (label s = 0; s < nSteps; ++s)
        {
            S += dt*solid::jaumannRate(S, gradU, G);
        }
        const scalar a = Omega*nSteps*dt;
        const tensor R(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1);
        const tensor Sex(R & tensor(S0) & R.T());
        check(mag(mag(S) - mag(S0))/mag(S0) < 1e-3, fmt("rigid rotation keeps |S|: "
            "relative change %.2e after half a turn", mag(mag(S) - mag(S0))/mag(S0)));
        check(mag(tensor(S) - Sex)/mag(S0) < 1e-3, fmt("rigid rotation rotates S: "
            "error %.2e", mag(tensor(S) - Sex)/mag(S0)));
    }

    // Simple shear
    {
        const scalar g = 1, dt = 1e-5;
        tensor gradU(Zero);
        gradU.xy() = g;
        symmTensor S(Zero);
        const label nSteps = label(1/g/dt);
        for (label s = 0; s < nSteps; ++s)
        {
            S += dt*solid::jaumannRate(S, gradU, G);
        }
        const scalar gt = g*nSteps*dt;
        const scalar exy = G*std::sin(gt), exx = G*(1 - std::cos(gt));
        check
        (
            mag(S.xy() - exy) < 1e-4*G && mag(S.xx() - exx) < 1e-4*G
         && mag(S.yy() + exx) < 1e-4*G,
            fmt("simple shear: S_xy %.6g (exact %.6g), S_xx %.6g", S.xy(), exy, S.xx())
          + fmt(" (exact %.6g)", exx)
        );
    }

    // Artificial stress
    for (label nDim = 2; nDim <= 3; ++nDim)
    {
        const scalar rho = 1000, eps = 0.3, T = 1e4;
        const symmTensor comp(-1e4, 2e3, 0, -3e4, 0, -2e4);
        check(mag(solid::artificialStress(comp, rho, eps, nDim)) < 1e-12,
            std::to_string(nDim) + "D: artificial stress vanishes under compression");
        for (const scalar deg : {0.0, 30.0})
        {
            const scalar a = deg*pi/180;
            const vector e(std::cos(a), std::sin(a), 0);
            const symmTensor sigma(T*sqr(e));
            const symmTensor R(solid::artificialStress(sigma, rho, eps, nDim));
            const symmTensor Rex(-eps*T/sqr(rho)*sqr(e));
            check(mag(R - Rex) < 1e-9*mag(Rex), fmt("%gD uniaxial tension at %g deg: ",
                nDim, deg) + fmt("R_xx %.6g (hand value %.6g), ", R.xx(), Rex.xx())
              + fmt("R_xy %.6g (%.6g)", R.xy(), Rex.xy()));
        }
        // Biaxial: tension along x, compression along y: only x opposed
        const symmTensor bi(T, 0, 0, -T, 0, 0);
        const symmTensor Rb(solid::artificialStress(bi, rho, eps, nDim));
        check(mag(Rb.xx() + eps*T/sqr(rho)) < 1e-12 && mag(Rb.yy()) < 1e-12,
            std::to_string(nDim) + "D: only the tension axis is opposed");
    }

    // Divergence of a uniform stress on a lattice vanishes inside
    for (const bool withR : {false, true})
    {
        dictionary mDict;
        dictionary plate;
        plate.add("type", "hypoelasticSolid");
        plate.add("rho", 1000.0);
        plate.add("E", 2e6);
        plate.add("nu", 0.3);
        if (!withR) plate.add("artificialStress", false);
        mDict.add("plate", plate);
        sphMaterialList materials(mDict);

        const label nl = 20;
        const scalar dx = 0.01;
        sphParticles P(2, dx);
        P.setSize(nl*nl);
        label c = 0;
        for (label j = 0; j < nl; ++j)
        for (label i = 0; i < nl; ++i, ++c)
        {
            P.x()[c] = point((i + 0.5)*dx, (j + 0.5)*dx, 0);
            P.m()[c] = 1000*dx*dx;
            P.rho()[c] = 1000;
            P.material()[c] = 0;
            P.kind()[c] = sphParticles::SOLID;
            P.S()[c] = symmTensor(2e4, 5e3, 0, 1e4, 0, -3e4);   // tension
        }
        dictionary kd;
        kd.add("type", "cubicSpline");
        autoPtr<sphKernel> k(sphKernel::New(kd, 2, 1.3*dx));
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        solid eff("solidStress", dictionary(), materials);
        vectorField a(P.size(), Zero);
        eff.updateState(P, nbrs, 0.0);   // the gradient weights at x^n
        eff.addAcceleration(P, nbrs, P.U(), a);
        scalar worst = 0, edge = 0;
        for (label q = 0; q < P.size(); ++q)
        {
            const point& x = P.x()[q];
            const bool inner =
                x.x() > 3*dx && x.x() < (nl - 3)*dx && x.y() > 3*dx && x.y() < (nl - 3)*dx;
            (inner ? worst : edge) = max(inner ? worst : edge, mag(a[q]));
        }
        check(worst < 1e-9*edge, fmt("uniform stress: interior divergence %.2e vs "
            "edge %.2e m/s^2", worst, edge) + (withR ? " (artificial stress on)" : " (artificial stress off)"));
    }

    return finish("Test-hypoelasticSolid");
}
