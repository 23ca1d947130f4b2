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
Application
    Test-hypoelasticSolid

Description
    The hypoelastic solid's point operations and stress divergence:
      - Jaumann rate under a rigid rotation (u = Omega x r): |S| stays
        constant and S(t) = R S0 R^T (1e-3 after an eighth and a quarter
        of a turn, explicit Euler with Omega dt = 1e-4; at those angles
        the opposite sense of rotation gives a different S, so a wrong
        sign of the spin terms fails);
      - uniform simple shear du/dy = g: the analytic hypoelastic solution
        S_xy = G std::sin(g t), S_xx = -S_yy = G (1 - std::cos(g t)) (1e-4 at g t = 1);
      - artificial stress (eqs. 21-24 as corrected) is zero under
        compression and equals -epsilon sigma/rho^2 along the tension axis
        for uniaxial tension at 0 and 30 degrees, in 2D and 3D;
      - the divergence of a uniform deviatoric stress (eq. 27, with and
        without artificial stress) vanishes for interior lattice particles;
      - the stress divergence is the adjoint of the strain rate: for any
        velocity u and stress sigma, sum_a m_a a_a . u_a = -sum_a V_a
        sigma_a : epsDot_a (1e-10), so that the stress power balances the
        kinetic energy, for each gradient and clamp treatment, on a plate
        clamped at one end;
      - gradient secondOrder on a quadratic velocity field: the strain
        rate at the plate's free surfaces errs at least 4 times less than
        with corrected weights (exact in the interior with both);
      - clamp mirror: a linear field vanishing on the clamp face
        gets its exact strain rate beside the face; clamp zero does not;
      - the elastic constants: E and nu from each of the six pairs of E,
        nu, K, G (1e-12), and three consistent ones accepted (too few or
        disagreeing ones are badInput rows).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "solidStress.H"
#include "hypoelasticSolid.H"
#include "artificialStress.H"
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

//- The materials dictionary of one hypoelastic solid named plate
static dictionary plateMaterials
(
    const scalar rho0, const scalar E, const scalar nu, const bool artificial
)
{
    dictionary mDict, plate;
    plate.add("type", "hypoelasticSolid");
    plate.add("rho", rho0);
    plate.add("E", E);
    plate.add("nu", nu);
    if (!artificial) plate.add("artificialStress", false);
    mDict.add("plate", plate);
    return mDict;
}

//- The solid's state from zero stress after one update of dt, with the
//  pairs of the particles' present positions
static void updateFromRest
(
    sphParticles& P, neighbourList& nbrs, const solid& eff, const scalar dt
)
{
    nbrs.build(P.x(), 2);
    P.S() = symmTensor::zero;
    P.p() = 0;
    eff.updateState(P, nbrs, dt);
}

//- An nx x ny lattice of solid particles of spacing dx at rest (x = x0),
//  its first nc columns fixed (the clamp face at x = 0)
static void solidLattice
(
    sphParticles& P, const label nx, const label ny, const scalar dx,
    const scalar rho0, const label nc
)
{
    P.setSize(nx*ny);
    label c = 0;
    for (label j = 0; j < ny; ++j)
    for (label i = 0; i < nx; ++i, ++c)
    {
        P.x()[c] = point((i - nc + 0.5)*dx, (j + 0.5)*dx, 0);
        P.x0()[c] = P.x()[c];
        P.m()[c] = rho0*dx*dx;
        P.rho()[c] = rho0;
        P.material()[c] = 0;
        P.kind()[c] = sphParticles::SOLID;
        P.fixed()[c] = i < nc;
    }
}

//- The cubic spline of h = 1.3 dx in 2D
static autoPtr<sphKernel> cubicSpline(const scalar dx)
{
    dictionary kd;
    kd.add("type", "cubicSpline");
    return sphKernel::New(kd, 2, 1.3*dx);
}

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    const scalar G = 1e6;

    // Rigid rotation about z.  A symmetric tensor's in-plane part turns
    // at twice the angle, so half a turn (and a quarter turn: 2 theta = pi
    // either way) gives the same S for either sense of rotation and cannot
    // see a wrong sign of the spin terms.  An eighth turn (in-plane part
    // at +-pi/2) and a quarter turn of the out-of-plane part (xz, yz turn
    // like a vector) can: the check first asserts that the two senses'
    // exact answers differ by far more than its tolerance
    for (const scalar turns : {0.125, 0.25})
    {
        const scalar Omega = 1, dt = 1e-4;
        tensor gradU(Zero);
        gradU.xy() = -Omega;    // u = -Omega y
        gradU.yx() = Omega;     // v =  Omega x
        const symmTensor S0(3e4, 1e4, 5e3, -2e4, -7e3, -1e4);
        symmTensor S(S0);
        const label nSteps = label(2*pi*turns/Omega/dt + 0.5);
        for (label s = 0; s < nSteps; ++s)
        {
            S += dt*sphMaterials::hypoelasticSolid::jaumannRate(S, gradU, G);
        }
        const scalar a = Omega*nSteps*dt;
        auto turned = [&S0](const scalar b)
        {
            const tensor R
            (
                std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0,
                0, 0, 1
            );
            return tensor(R & tensor(S0) & R.T());
        };
        const tensor Sex(turned(a));
        const scalar sense = mag(Sex - turned(-a))/mag(S0);
        const std::string at(fmt("%.3g of a turn", turns));
        check(sense > 0.1, fmt("rigid rotation: the two senses differ by "
            "%.2f |S0| at ", sense) + at + " (the check sees a sign)");
        check(mag(mag(S) - mag(S0))/mag(S0) < 1e-3, fmt("rigid rotation keeps "
            "|S|: relative change %.2e after ", mag(mag(S) - mag(S0))/mag(S0))
          + at);
        check(mag(tensor(S) - Sex)/mag(S0) < 1e-3, fmt("rigid rotation rotates "
            "S: error %.2e after ", mag(tensor(S) - Sex)/mag(S0)) + at);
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
            S += dt*sphMaterials::hypoelasticSolid::jaumannRate(S, gradU, G);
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
        check(mag(solidStabilisation::artificialStress::stress(comp, rho, eps, nDim)) < 1e-12,
            std::to_string(nDim) + "D: artificial stress vanishes under compression");
        for (const scalar deg : {0.0, 30.0})
        {
            const scalar a = deg*pi/180;
            const vector e(std::cos(a), std::sin(a), 0);
            const symmTensor sigma(T*sqr(e));
            const symmTensor R(solidStabilisation::artificialStress::stress(sigma, rho, eps, nDim));
            const symmTensor Rex(-eps*T/sqr(rho)*sqr(e));
            check(mag(R - Rex) < 1e-9*mag(Rex), fmt("%gD uniaxial tension at %g deg: ",
                nDim, deg) + fmt("R_xx %.6g (hand value %.6g), ", R.xx(), Rex.xx())
              + fmt("R_xy %.6g (%.6g)", R.xy(), Rex.xy()));
        }
        // Biaxial: tension along x, compression along y: only x opposed
        const symmTensor bi(T, 0, 0, -T, 0, 0);
        const symmTensor Rb(solidStabilisation::artificialStress::stress(bi, rho, eps, nDim));
        check(mag(Rb.xx() + eps*T/sqr(rho)) < 1e-12 && mag(Rb.yy()) < 1e-12,
            std::to_string(nDim) + "D: only the tension axis is opposed");
    }

    // Divergence of a uniform stress on a lattice vanishes inside
    for (const bool withR : {false, true})
    {
        sphMaterialList materials(plateMaterials(1000, 2e6, 0.3, withR));

        // (the second-order corrections reach about 8 dx from a surface)
        const label nl = 30;
        const scalar dx = 0.01;
        sphParticles P(2, dx);
        solidLattice(P, nl, nl, dx, 1000, 0);
        P.S() = symmTensor(2e4, 5e3, 0, 1e4, 0, -3e4);   // tension
        autoPtr<sphKernel> k(cubicSpline(dx));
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
            const scalar e = 9*dx;
            const bool inner =
                x.x() > e && x.x() < nl*dx - e && x.y() > e && x.y() < nl*dx - e;
            (inner ? worst : edge) = max(inner ? worst : edge, mag(a[q]));
        }
        check(worst < 1e-9*edge, fmt("uniform stress: interior divergence %.2e vs "
            "edge %.2e m/s^2", worst, edge) + (withR ? " (artificial stress on)" : " (artificial stress off)"));
    }

    // A plate clamped at its left end: nx x ny lattice, the first nc
    // columns fixed (the clamp face at x = 0)
    {
        const label nx = 24, ny = 8, nc = 6;
        const scalar dx = 0.01, rho0 = 1000, E = 2e6, nu = 0.3;
        const scalar Gs = E/(2*(1 + nu)), K = E/(3*(1 - 2*nu));
        autoPtr<sphKernel> k(cubicSpline(dx));
        sphMaterialList materials(plateMaterials(rho0, E, nu, false));

        auto makePlate = [&](sphParticles& P)
        {
            solidLattice(P, nx, ny, dx, rho0, nc);
        };
        // Strain rate of u from one state update from S = 0, p = 0 with dt
        // = 1: S = 2 G dev(epsDot), p = -K tr(epsDot)
        auto strainRate = [&]
        (
            sphParticles& P, const neighbourList& nbrs, const solid& eff
        )
        {
            P.S() = symmTensor::zero;
            P.p() = 0;
            eff.updateState(P, nbrs, 1.0);
            symmTensorField eps(P.size());
            forAll(eps, q)
            {
                eps[q] = P.S()[q]/(2*Gs) - P.p()[q]/(3*K)*symmTensor::I;
            }
            return eps;
        };

        for (const word grad : {"corrected", "secondOrder"})
        for (const word clamp : {"zero", "mirror"})
        for (const word conf : {"current", "reference"})
        {
            sphParticles P(2, dx);
            makePlate(P);
            // Deformed (x != x0), so that the two configurations differ
            forAll(P.x(), q)
            {
                if (!P.moves(q)) continue;
                const point& X = P.x0()[q];
                P.x()[q] += 0.3*dx*vector
                (
                    std::sin(31*X.x() + 7*X.y()), std::cos(17*X.x() - 13*X.y()), 0
                );
            }
            neighbourList nbrs(*k);
            nbrs.build(P.x(), 2);
            dictionary ed;
            ed.add("gradient", grad);
            ed.add("clamp", clamp);
            ed.add("configuration", conf);
            ed.add("hourglassControl", 0.0);
            solid eff("solidStress", ed, materials);

            // A smooth but general velocity, zero on the clamp
            forAll(P.U(), q)
            {
                const point& x = P.x()[q];
                P.U()[q] = P.moves(q)
                  ? vector(std::sin(37*x.x() + 11*x.y()), std::cos(23*x.x()*x.y() + 5*x.x()), 0)
                  : vector::zero;
            }
            const symmTensorField eps(strainRate(P, nbrs, eff));
            // Any stress
            forAll(P.S(), q)
            {
                const point& x = P.x()[q];
                const scalar a = std::sin(19*x.x()), b = std::cos(29*x.y() + 3*x.x());
                P.S()[q] = symmTensor(1e4*a, 3e3*b, 0, -2e3*a*b, 0, -1e4*a + 2e3*a*b);
                P.p()[q] = 5e3*std::sin(13*x.x() + 7*x.y());
            }
            vectorField a(P.size(), Zero);
            eff.addAcceleration(P, nbrs, P.U(), a);
            scalar P1 = 0, P2 = 0, scale = 0;
            forAll(a, q)
            {
                if (P.moves(q)) P1 += P.m()[q]*(a[q] & P.U()[q]);
                // clamp zero: the clamped particles carry stress too
                if (P.moves(q) || clamp == "zero")
                {
                    const symmTensor sigma(P.S()[q] - P.p()[q]*symmTensor::I);
                    P2 += P.m()[q]/P.rho()[q]*(sigma && eps[q]);
                    scale += P.m()[q]/P.rho()[q]*mag(sigma)*mag(eps[q]);
                }
            }
            check(mag(P1 + P2) < 1e-10*scale, "gradient " + grad + ", clamp " + clamp
              + ", configuration " + conf
              + fmt(": stress power %.10g W/m against strain power %.10g W/m", P1, -P2));
        }

        // Quadratic field: strain rate error at the free surface
        scalar errSurf[2] = {0, 0}, errIn[2] = {0, 0};
        const word grads[2] = {"corrected", "secondOrder"};
        for (label g = 0; g < 2; ++g)
        {
            sphParticles P(2, dx);
            makePlate(P);
            forAll(P.fixed(), q) P.fixed()[q] = false;
            neighbourList nbrs(*k);
            nbrs.build(P.x(), 2);
            dictionary ed;
            ed.add("gradient", grads[g]);
            solid eff("solidStress", ed, materials);
            // u = (x^2 - 2 x y, 3 y^2 + x y) / m: epsDot exact below
            const scalar s = 10;
            forAll(P.U(), q)
            {
                const point& x = P.x()[q];
                P.U()[q] = s*vector(sqr(x.x()) - 2*x.x()*x.y(), 3*sqr(x.y()) + x.x()*x.y(), 0);
            }
            const symmTensorField eps(strainRate(P, nbrs, eff));
            forAll(eps, q)
            {
                const point& x = P.x()[q];
                const scalar X = x.x(), Y = x.y();
                const symmTensor ex
                (
                    s*(2*X - 2*Y), s*0.5*(-2*X + Y), 0, s*(6*Y + X), 0, 0
                );
                const label i = label(X/dx + nc), j = label(Y/dx);
                const bool inner = i >= 3 && i < nx - 3 && j >= 3 && j < ny - 3;
                const bool surface = (j == 0 || j == ny - 1) && i >= 3 && i < nx - 3;
                const scalar e = mag(eps[q] - ex)/(s*dx*10);
                if (inner) errIn[g] = max(errIn[g], e);
                if (surface) errSurf[g] = max(errSurf[g], e);
            }
        }
        check(errIn[0] < 1e-9 && errIn[1] < 1e-9, fmt("quadratic field: interior "
            "strain rate exact (relative error %.1e corrected, %.1e secondOrder)",
            errIn[0], errIn[1]));
        // (measured 0.375 -> 0.080 with the default 2 corrections; 0.165
        // with 1, 0.039 with 3: the series converges by about 2 per term)
        check(errSurf[1] < 0.25*errSurf[0], fmt("quadratic field: surface strain rate "
            "error %.3g (corrected) -> %.3g (secondOrder), at least 4 times smaller",
            errSurf[0], errSurf[1]));

        // Linear field vanishing on the clamp face
        for (const word clamp : {"zero", "mirror"})
        {
            sphParticles P(2, dx);
            makePlate(P);
            neighbourList nbrs(*k);
            nbrs.build(P.x(), 2);
            dictionary ed;
            ed.add("clamp", clamp);
            solid eff("solidStress", ed, materials);
            const tensor A(0.3, -0.2, 0, 0.5, 0.1, 0, 0, 0, 0);
            // u = A . (x, y) with u = 0 on x = 0: only x-derivatives
            forAll(P.U(), q)
            {
                const point& x = P.x()[q];
                P.U()[q] = P.moves(q) ? x.x()*vector(A.xx(), A.yx(), 0) : vector::zero;
            }
            const symmTensorField eps(strainRate(P, nbrs, eff));
            const symmTensor ex(symm(tensor(A.xx(), 0, 0, A.yx(), 0, 0, 0, 0, 0)));
            scalar worst = 0;
            forAll(eps, q)
            {
                const point& x = P.x()[q];
                // the first three free columns, away from the top and bottom
                if (!P.moves(q) || x.x() > 3*dx || x.y() < 3*dx || x.y() > (ny - 3)*dx) continue;
                worst = max(worst, mag(eps[q] - ex)/mag(ex));
            }
            const bool ghosts = clamp != "zero";
            check(ghosts ? worst < 1e-9 : worst > 0.05, "clamp " + clamp
              + fmt(": strain rate of a linear field beside the clamp face, "
                    "relative error %.3g", worst) + (ghosts ? " (exact)" : " (not exact)"));
        }
    }

    // configuration reference: the pairs of x0 survive any stretch.  A
    // plate stretched three times along x (x = F X, F = diag(3, 1): its
    // columns 3 dx apart, beyond the support 2.6 dx) with u = A x: the
    // strain rate is exact with the pairs of X; with those of x the
    // columns no longer see each other (a torn solid)
    {
        const label nx = 16, ny = 10;
        const scalar dx = 0.01, rho0 = 1000, E = 2e6, nu = 0.3;
        autoPtr<sphKernel> k(cubicSpline(dx));
        sphMaterialList materials(plateMaterials(rho0, E, nu, false));
        const scalar Gs = E/(2*(1 + nu)), K = E/(3*(1 - 2*nu));
        const tensor A(0.3, 0.1, 0, -0.2, 0.05, 0, 0, 0, 0);
        for (const word conf : {"current", "reference"})
        {
            sphParticles P(2, dx);
            solidLattice(P, nx, ny, dx, rho0, 0);
            forAll(P.x(), q)
            {
                P.x()[q] = point(3*P.x0()[q].x(), P.x0()[q].y(), 0);
                P.U()[q] = A & P.x()[q];
            }
            neighbourList nbrs(*k);
            dictionary ed;
            ed.add("configuration", conf);
            ed.add("gradient", "corrected");
            solid eff("solidStress", ed, materials);
            updateFromRest(P, nbrs, eff, 1.0);
            const symmTensor ex(symm(A));
            scalar worst = 0;
            forAll(P.x(), q)
            {
                const point& X = P.x0()[q];
                if (X.x() < 3*dx || X.x() > (nx - 3)*dx || X.y() < 3*dx || X.y() > (ny - 3)*dx) continue;
                const symmTensor eps(P.S()[q]/(2*Gs) - P.p()[q]/(3*K)*symmTensor::I);
                worst = max(worst, mag(eps - ex)/mag(ex));
            }
            const bool ref = conf == "reference";
            // (a NaN from a singular moment matrix counts as not exact)
            check(ref ? worst < 1e-9 : !(worst < 0.05), "configuration " + conf
              + fmt(": strain rate of a linear field on a plate stretched 3 times, "
                    "relative error %.3g", worst) + (ref ? " (exact)" : " (not exact)"));
        }
    }

    // Hourglass control dissipates however far the solid has turned: a
    // zigzag velocity on a lattice rotated by 120 degrees (x = Q X) with
    // the reference pairs, no stress: the control's power is negative
    {
        const label nx = 12, ny = 12;
        const scalar dx = 0.01, rho0 = 1000, E = 2e6, nu = 0.3;
        autoPtr<sphKernel> k(cubicSpline(dx));
        sphMaterialList materials(plateMaterials(rho0, E, nu, false));
        const scalar th = 2*pi/3;
        const tensor Q
        (
            std::cos(th), -std::sin(th), 0, std::sin(th), std::cos(th), 0, 0, 0, 1
        );
        sphParticles P(2, dx);
        solidLattice(P, nx, ny, dx, rho0, 0);
        forAll(P.x(), q)
        {
            P.x()[q] = Q & P.x0()[q];
            const label i = q % nx, j = q/nx;
            P.U()[q] = ((i + j) % 2 ? 1.0 : -1.0)*vector(0, 0.01, 0);
        }
        neighbourList nbrs(*k);
        dictionary ed;
        ed.add("configuration", "reference");
        ed.add("hourglassControl", 0.1);
        solid eff("solidStress", ed, materials);
        updateFromRest(P, nbrs, eff, 0.0);
        vectorField a(P.size(), Zero);
        eff.addAcceleration(P, nbrs, P.U(), a);
        scalar power = 0, scale = 0;
        forAll(a, q)
        {
            power += P.m()[q]*(a[q] & P.U()[q]);
            scale += P.m()[q]*mag(a[q])*mag(P.U()[q]);
        }
        check(power < -0.5*scale, fmt("hourglass control on a lattice turned by "
            "120 degrees (reference pairs): power %.3g W/m (of %.3g), dissipative",
            power, scale));
    }

    // bodies separate: two 8 x 8 blocks 1.7 dx apart (two bodies of the
    // 1.5 dx lattice link, within the kernel's 2.6 dx support).  In
    // tension nothing passes between them: the left block accelerates as
    // if alone (joined, the right block pulls on it); in compression the
    // facing particles are pushed apart, pair forces equal and opposite
    {
        sphMaterialList materials(plateMaterials(1000, 2e6, 0.3, true));
        const scalar dx = 0.01;
        const label nb = 8;
        autoPtr<sphKernel> k(cubicSpline(dx));
        auto blocks = [&]
        (
            sphParticles& P, const label nBlocks, const scalar p0,
            const symmTensor& S0
        )
        {
            solidLattice(P, nb, nb*nBlocks, dx, 1000, 0);
            forAll(P.x(), q)
            {
                // the lattice's rows nb.. become the right block
                const label i = q % nb, j = q/nb;
                const label b = j/nb;
                P.x()[q] = point((i + 0.5 + b*(nb + 0.7))*dx, (j % nb + 0.5)*dx, 0);
                P.x0()[q] = P.x()[q];
            }
            P.p() = p0;
            P.S() = S0;
        };
        auto accelerations = [&]
        (
            const label nBlocks, const scalar p0, const word& bodies,
            const symmTensor& S0 = symmTensor(3e3, 0, 0, 1e3, 0, 0)
        )
        {
            sphParticles P(2, dx);
            blocks(P, nBlocks, p0, S0);
            neighbourList nbrs(*k);
            nbrs.build(P.x(), 2);
            dictionary ed;
            ed.add("bodies", bodies);
            solid eff("solidStress", ed, materials);
            eff.updateState(P, nbrs, 0.0);
            vectorField a(P.size(), Zero);
            eff.addAcceleration(P, nbrs, P.U(), a);
            return a;
        };
        const label nLeft = nb*nb;
        for (const scalar p0 : {-1e4, 1e4})
        {
            const vectorField alone(accelerations(1, p0, "separate"));
            const vectorField sep(accelerations(2, p0, "separate"));
            const vectorField joined(accelerations(2, p0, "joined"));
            scalar dSep = 0, dJoined = 0, scale = 0, pushX = 0;
            vector momentum(Zero), total(Zero);
            for (label q = 0; q < nLeft; ++q)
            {
                dSep = max(dSep, mag(sep[q] - alone[q]));
                dJoined = max(dJoined, mag(joined[q] - alone[q]));
                scale = max(scale, mag(alone[q]));
                if (q % nb == nb - 1) pushX += sep[q].x() - alone[q].x();
            }
            // the right block alone is the mirror image of the left one
            for (label q = 0; q < sep.size(); ++q)
            {
                const label i = q % nb, j = q/nb;
                const vector aAlone
                (
                    j < nb ? alone[q]
                  : vector(-alone[(j - nb)*nb + nb - 1 - i].x(),
                           alone[(j - nb)*nb + nb - 1 - i].y(), 0)
                );
                momentum += sep[q] - aAlone;
                total += cmptMag(sep[q] - aAlone);
            }
            if (p0 < 0)
            {
                check(dSep < 1e-12*scale && dJoined > 1e-3*scale,
                    fmt("two bodies in tension: the left block as if alone "
                        "(change %.2g of %.3g m/s^2; joined %.3g)", dSep, scale, dJoined));
            }
            else
            {
                check(pushX < 0 && dSep > 1e-3*scale,
                    fmt("two bodies in compression: the facing column pushed "
                        "apart (summed change of a_x %.3g m/s^2, largest %.3g)", pushX, dSep));
            }
            // (in tension the changes are round-off themselves)
            check(mag(momentum) < 1e-9*cmptSum(total) + 1e-13*scale*sep.size(),
                fmt("two bodies, p %g: contact forces equal and opposite "
                    "(net %.2g of %.3g)", p0, mag(momentum), cmptSum(total)));
        }
        // The contact carries the normal traction -n.sigma.n, deviatoric
        // part included: at p = 0, S_xx = -1e4 (compressive along the
        // pairs across the gap) pushes the facing column apart, where the
        // pressure alone would give nothing
        {
            const symmTensor S0(-1e4, 0, 0, 1e4, 0, 0);
            const vectorField alone(accelerations(1, 0, "separate", S0));
            const vectorField sep(accelerations(2, 0, "separate", S0));
            scalar pushX = 0, scale = 0;
            for (label q = 0; q < nLeft; ++q)
            {
                scale = max(scale, mag(alone[q]));
                if (q % nb == nb - 1) pushX += sep[q].x() - alone[q].x();
            }
            check(pushX < -1e-3*scale,
                fmt("two bodies at p = 0 under S_xx = -1e4 Pa: the normal "
                    "stress pushes the facing column apart (summed change of "
                    "a_x %.3g m/s^2, of %.3g)", pushX, scale));
        }
    }

    // Any two of E, nu, K, G (issue 19): E = 4e7, nu = 0.3 from each pair,
    // a consistent third accepted
    {
        const scalar E = 4e7, nu = 0.3;
        const scalar K = E/(3*(1 - 2*nu)), Gs = E/(2*(1 + nu));
        const wordList names({"E", "nu", "K", "G"});
        const scalarList vals({E, nu, K, Gs});
        scalar worst = 0;
        label nPairs = 0;
        for (label a = 0; a < 4; ++a)
        for (label b = a + 1; b < 4; ++b)
        {
            dictionary d;
            d.add(names[a], vals[a]);
            d.add(names[b], vals[b]);
            const Pair<scalar> en =
                sphMaterials::hypoelasticSolid::elasticConstants("plate", d);
            worst = max(worst, max(mag(en.first() - E)/E, mag(en.second() - nu)/nu));
            ++nPairs;
        }
        check
        (
            nPairs == 6 && worst < 1e-12,
            fmt("E and nu from each of the 6 pairs of E, nu, K, G (worst relative %.2g)", worst)
        );
        dictionary d3;
        d3.add("E", E);
        d3.add("K", K);
        d3.add("G", Gs);
        const Pair<scalar> en3 =
            sphMaterials::hypoelasticSolid::elasticConstants("plate", d3);
        check
        (
            mag(en3.second() - nu) < 1e-12,
            "three consistent constants (E, K, G) are accepted"
        );
    }

    return finish("Test-hypoelasticSolid");
}
