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
    Test-solidPressureRows

Description
    The rows of the solids whose pressure is an unknown of the pressure
    Poisson equation (Foam::solidPressureRows, pressureModel projection),
    on a 2D lattice: a solid block (a clamped column at its left) under
    water, walls below, the top water layer at known pressures:

      - each solid row is the step's own equation: for a random pressure,
        A p - b of the row equals m_a div(a(p))_a evaluated here directly
        from eq. 30's divergence of eq. 33's symmetric-gradient
        acceleration of every particle the correction moves (to 1e-12 of
        the row's scale), the known pressures on the right side; eq. 32's
        row (the control) misses it by more than 1 %;
      - the solids' rows span their neighbours' neighbours (the stencil of
        div a), eq. 32's only their neighbours;
      - lambda (eq. 32's relaxation, the projection model's
        ppeRelaxation) multiplies the solids' diagonal and leaves every
        water and wall row as it is (the seed paper's lambda is on the
        solid's rows only);
      - the water's and walls' rows are eq. 32's, untouched.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphKernel.H"
#include "neighbourList.H"
#include "pressurePoisson.H"
#include "solidPressureRows.H"
#include "Random.H"
#include "point.H"
#include "testTools.H"

using namespace Foam;
using namespace Foam::testTools;

namespace
{

//- The lattice and its roles
struct scene
{
    sphParticles particles;
    ppeRows row;
    boolList pushed, boundary;
    scalarField rhoPushed, pSurface, pBoundary;
    labelList slot;

    explicit scene(const scalar dx)
    :
        particles(2, dx)
    {
        // x in [0, 20 dx), y in [-6 dx, 10 dx): walls y < -4 dx, solid
        // -4 dx <= y < 0 (clamped x < 2 dx), water above, its top two
        // layers known
        DynamicList<point> pts;
        DynamicList<label> kinds, fixed, roles;
        for (label j = -6; j < 10; ++j)
        for (label i = 0; i < 20; ++i)
        {
            pts.append(point((i + 0.5)*dx, (j + 0.5)*dx, 0));
            const bool wall = j < -4;
            const bool solid = !wall && j < 0;
            kinds.append
            (
                wall ? sphParticles::WALL
              : (solid ? sphParticles::SOLID : sphParticles::FLUID)
            );
            fixed.append(solid && i < 2);
            roles.append(j >= 8 ? 1 : 0);
        }
        const label n = pts.size();
        particles.setSize(n);
        row.setSize(n);
        pushed.setSize(n);
        boundary.setSize(n);
        rhoPushed.setSize(n);
        pSurface.setSize(n);
        Random rnd(7);
        forAll(pts, p)
        {
            // A little disorder, so that no symmetry hides an error
            particles.x()[p] =
                pts[p] + 0.1*dx*vector(rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5, 0);
            particles.kind()[p] = kinds[p];
            particles.fixed()[p] = fixed[p];
            const bool solid = kinds[p] == sphParticles::SOLID;
            particles.rho()[p] = solid ? 1200 : 1000;
            particles.m()[p] = particles.rho()[p]*dx*dx;
            particles.material()[p] = solid ? 1 : 0;
            row.set(p, roles[p] ? ppeRows::role::known : ppeRows::role::unknown);
            pushed[p] = particles.moves(p);
            boundary[p] = kinds[p] == sphParticles::WALL;
            rhoPushed[p] = particles.rho()[p];
            pSurface[p] = roles[p] ? 100*rnd.sample01<scalar>() : 0;
        }
        row.number();
    }
};

//- Eq. 32's rows, then the solids' rows, with lambda of the solid
void assembleAll
(
    scene& s,
    const neighbourList& nbrs,
    const scalar lambdaSolid,
    ppeMatrix& A,
    scalarField& b,
    label& nSolidRows
)
{
    const scalarList lambda({1.0, lambdaSolid});
    pressurePoisson::assemble
    (
        s.particles, lambda, nbrs, s.row, s.pSurface, A, b, s.pushed, &s.slot
    );
    ppeAssembly sys
    {
        s.row, s.pushed, s.boundary, s.rhoPushed, s.pSurface, s.pBoundary,
        s.slot, A, b
    };
    solidPressureRows rows;
    nSolidRows = rows.assemble(s.particles, lambda, nbrs, sys);
}

} // End namespace


int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    const scalar dx = 0.01;
    scene s(dx);
    const sphParticles& P = s.particles;
    const label n = P.size();
    dictionary kd;
    kd.add("type", "cubicSpline");
    autoPtr<sphKernel> kernel(sphKernel::New(kd, 2, 1.3*dx));
    neighbourList nbrs(*kernel);
    nbrs.build(P.x(), 2);

    ppeMatrix A0, A;
    scalarField b0, b;
    label nSolid = 0;
    // Eq. 32 alone, for the comparisons
    pressurePoisson::assemble
    (
        s.particles, scalarList({1.0, 1.0}), nbrs, s.row, s.pSurface, A0, b0,
        s.pushed, &s.slot
    );
    assembleAll(s, nbrs, 1.0, A, b, nSolid);
    label nSolidUnknown = 0;
    forAll(s.row, i)
    {
        nSolidUnknown += P.kind()[i] == sphParticles::SOLID && s.row.unknown(i);
    }
    check(nSolid == nSolidUnknown && nSolid > 0, "every unknown solid particle's row is rebuilt");

    // A random pressure: the unknowns' values, the known ones' pSurface
    Random rnd(11);
    scalarField p(n, 0.0), x(A.n(), 0.0);
    forAll(p, i)
    {
        if (s.row.unknown(i))
        {
            p[i] = 1000*(rnd.sample01<scalar>() - 0.3);
            x[s.row[i]] = p[i];
        }
        else if (s.row.known(i))
        {
            p[i] = s.pSurface[i];
        }
    }

    // a_b(p) of eq. 33 of every moving particle, and m_a div(a)_a of
    // eq. 30, directly
    const scalarField& m = P.m();
    const scalarField& rho = P.rho();
    vectorField a(n, Zero);
    forAll(a, i)
    {
        if (!s.pushed[i]) continue;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            a[i] -= (m[j]*(p[i] + p[j])/(rho[i]*rho[j]))*nbrs.gradW(k);
        }
    }
    scalar worst = 0, worst32 = 0;
    label nWider = 0;
    forAll(p, i)
    {
        if (P.kind()[i] != sphParticles::SOLID || !s.row.unknown(i)) continue;
        scalar divA = 0, scale = 0;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            divA += (m[j]/rho[j])*((a[j] - a[i]) & nbrs.gradW(k));
            scale += mag(m[j]/rho[j]*nbrs.gradW(k))*(mag(a[j]) + mag(a[i]));
        }
        const label r = s.row[i];
        scalar Ap = 0;
        for (label q = A.rowStart[r]; q < A.rowStart[r + 1]; ++q)
        {
            Ap += A.val[q]*x[A.col[q]];
        }
        worst = max(worst, mag((Ap - b[r]) - m[i]*divA)/(m[i]*scale));
        // The control: eq. 32's row (its known part in b0) is not it
        scalar Ap0 = 0;
        for (label q = A0.rowStart[r]; q < A0.rowStart[r + 1]; ++q)
        {
            Ap0 += A0.val[q]*x[A0.col[q]];
        }
        worst32 = max(worst32, mag((Ap0 - b0[r]) - m[i]*divA)/(m[i]*scale));
        nWider +=
            (A.rowStart[r + 1] - A.rowStart[r])
          > (A0.rowStart[r + 1] - A0.rowStart[r]);
    }
    check
    (
        worst < 1e-12,
        fmt("a solid row's A p - b is m_a div(a(p)) of eqs. 30 and 33 (worst relative %.2g)", worst)
    );
    check
    (
        worst32 > 1e-2,
        fmt("control: eq. 32's Laplacian row is not the step's equation (worst relative %.2g)", worst32)
    );
    check(nWider == nSolid, "each solid row spans its neighbours' neighbours, wider than eq. 32's");

    // The water's and walls' rows: eq. 32's, untouched
    bool same = true;
    forAll(s.row, i)
    {
        if (!s.row.unknown(i) || P.kind()[i] == sphParticles::SOLID) continue;
        const label r = s.row[i];
        same = same && b[r] == b0[r]
            && A.rowStart[r + 1] - A.rowStart[r] == A0.rowStart[r + 1] - A0.rowStart[r];
        for (label q = 0; same && q < A.rowStart[r + 1] - A.rowStart[r]; ++q)
        {
            same =
                A.col[A.rowStart[r] + q] == A0.col[A0.rowStart[r] + q]
             && A.val[A.rowStart[r] + q] == A0.val[A0.rowStart[r] + q];
        }
    }
    check(same, "the water's and walls' rows are eq. 32's, bitwise");

    // lambda on the solids' diagonal only
    ppeMatrix Al;
    scalarField bl;
    assembleAll(s, nbrs, 1.1, Al, bl, nSolid);
    bool solidScaled = true, othersSame = true;
    forAll(s.row, i)
    {
        if (!s.row.unknown(i)) continue;
        const label r = s.row[i];
        for (label q = A.rowStart[r]; q < A.rowStart[r + 1]; ++q)
        {
            const bool diag = A.col[q] == r;
            if (P.kind()[i] == sphParticles::SOLID)
            {
                const scalar want = diag ? 1.1*A.val[q] : A.val[q];
                solidScaled = solidScaled && mag(Al.val[q] - want) <= 1e-14*mag(want);
            }
            else
            {
                othersSame = othersSame && Al.val[q] == A.val[q];
            }
        }
    }
    check(solidScaled, "lambda = 1.1 multiplies each solid row's diagonal, nothing else");
    check(othersSame, "lambda of the solid leaves every water and wall row as it is");

    return finish("Test-solidPressureRows");
}


// ************************************************************************* //
