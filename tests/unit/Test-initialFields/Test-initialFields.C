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
    Test-initialFields

Description
    The initial fields of the shapes (Foam::initialVelocity,
    Foam::initialPressure), at random points, against their formulas
    computed here.  Velocity:
      - uniform: u0 = U;
      - linearStrain: u0 = U + G (x - origin), and Monaghan's stretched
        drop field u = -A0 x, v = A0 y (divergence-free);
      - rigidRotation: u0 = U + omega ^ (x - origin), |u0 - U| = |omega| r
        in the plane and u0 . (x - origin) = 0;
      - expression: vector(-100*x, 100*y, 0) equals linearStrain with
        G = diag(-100, 100, 0), vector(2*y, -2*x, 0) rigidRotation with
        omega (0 0 -2), to round-off;
      - cantileverMode: v(root) = 0 and v(root + L axis) = tipVelocity;
      - every type's keys are checked (a misspelt key is refused: see
        tests/cases/badInput).
    Pressure:
      - uniform: p0 = p;
      - hydrostatic: p0 = p + rho0 g . (x - level), i.e. rho0 |g| depth
        below the level with g along -y, and zero at the level;
      - expression 1000*9.81*(0.25 - y) equals hydrostatic with rho0 1000,
        g (0 -9.81 0), level (0 0.25 0).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "initialVelocity.H"
#include "initialPressure.H"
#include "Random.H"
#include "testTools.H"

using namespace Foam;
using namespace Foam::testTools;

namespace
{

autoPtr<initialVelocity> make(const string& entries)
{
    IStringStream is("{" + entries + "}");
    const dictionary d(is);
    return initialVelocity::New("test", d);
}

autoPtr<initialPressure> makeP(const string& entries)
{
    IStringStream is("{" + entries + "}");
    const dictionary d(is);
    return initialPressure::New("test", d);
}

scalar worst(const vectorField& a, const vectorField& b)
{
    scalar w = 0;
    forAll(a, i)
    {
        const scalar d = mag(a[i] - b[i]);
        if (!(d <= w)) w = d;   // keeps a NaN
    }
    return w;
}

}

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    Random rnd(4321);
    vectorField x(500);
    forAll(x, i)
    {
        x[i] = vector
        (
            rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5,
            rnd.sample01<scalar>() - 0.5
        );
    }
    const vector U(0.3, -0.2, 0.1);
    const point o(0.1, 0.2, -0.1);

    {
        const vectorField u(make("type uniform; U (0.3 -0.2 0.1);")->value(x));
        check(worst(u, vectorField(x.size(), U)) == 0, "uniform: u0 = U");
    }
    {
        const tensor G(1, 2, 3, 4, 5, 6, 7, 8, -6);
        const vectorField u
        (
            make
            (
                "type linearStrain; gradient (1 2 3 4 5 6 7 8 -6);"
                " origin (0.1 0.2 -0.1); U (0.3 -0.2 0.1);"
            )->value(x)
        );
        vectorField ex(x.size());
        forAll(x, i) { ex[i] = U + (G & (x[i] - o)); }
        check(worst(u, ex) < 1e-14, fmt("linearStrain: u0 = U + G (x - x0)"
            " (%.1e)", worst(u, ex)));
    }
    {
        const vectorField u
        (
            make("type linearStrain; gradient (-100 0 0 0 100 0 0 0 0);")
                ->value(x)
        );
        vectorField ex(x.size());
        forAll(x, i) { ex[i] = vector(-100*x[i].x(), 100*x[i].y(), 0); }
        check(worst(u, ex) < 1e-12, fmt("linearStrain: the stretched drop"
            " u = -A0 x, v = A0 y (%.1e)", worst(u, ex)));
        const vectorField e
        (
            make("type expression; expression \"vector(-100*x, 100*y, 0)\";")
                ->value(x)
        );
        check(worst(e, ex) < 1e-12, fmt("expression vector(-100*x, 100*y,"
            " 0) = the stretched drop (%.1e)", worst(e, ex)));
    }
    {
        const vector omega(0, 0, 2);
        const vectorField u
        (
            make
            (
                "type rigidRotation; omega (0 0 2); origin (0.1 0.2 -0.1);"
                " U (0.3 -0.2 0.1);"
            )->value(x)
        );
        scalar worstR = 0, worstN = 0;
        forAll(x, i)
        {
            vector r(x[i] - o);
            r.z() = 0;
            const scalar dR = mag(mag(u[i] - U) - mag(omega)*mag(r));
            const scalar dN = mag((u[i] - U) & r);
            if (!(dR <= worstR)) worstR = dR;
            if (!(dN <= worstN)) worstN = dN;
        }
        check(worstR < 1e-14 && worstN < 1e-14, fmt("rigidRotation: |u0 - U|"
            " = omega r (%.1e), u0 - U normal to r (%.1e)", worstR, worstN));
        const vectorField e
        (
            make("type expression; expression \"vector(2*y, -2*x, 0)\";")
                ->value(x)
        );
        const vectorField r
        (
            make("type rigidRotation; omega (0 0 -2);")->value(x)
        );
        check(worst(e, r) < 1e-14, fmt("expression vector(2*y, -2*x, 0) ="
            " rigidRotation omega (0 0 -2) (%.1e)", worst(e, r)));

    }
    {
        autoPtr<initialVelocity> c
        (
            make
            (
                "type cantileverMode; root (0 0 0); axis (1 0 0);"
                " direction (0 1 0); length 0.2; tipVelocity 2.5;"
            )
        );
        const vectorField ends
        (
            c->value(vectorField({vector(0, 0, 0), vector(0.2, 0, 0)}))
        );
        check(mag(ends[0]) == 0 && mag(ends[1] - vector(0, 2.5, 0)) < 1e-12,
            fmt("cantileverMode: v(root) = %.1e, v(L) = %.6f (2.5)",
            mag(ends[0]), ends[1].y()));
    }

    // Pressure
    {
        const scalarField p(makeP("type uniform; p 2e5;")->value(x, 1000));
        check(max(mag(p - 2e5)) == 0, "uniform pressure: p0 = p");
    }
    {
        const scalarField p
        (
            makeP("type hydrostatic; g (0 -9.81 0); level (0 0.25 0); p 100;")
                ->value(x, 1000)
        );
        scalar w = 0;
        forAll(x, i)
        {
            const scalar d = mag(p[i] - (100 + 1000*9.81*(0.25 - x[i].y())));
            if (!(d <= w)) w = d;
        }
        const scalarField atLevel
        (
            makeP("type hydrostatic; g (0 -9.81 0); level (0 0.25 0);")
                ->value(vectorField(1, vector(0.3, 0.25, 0.1)), 1000)
        );
        check(w < 1e-9 && mag(atLevel[0]) < 1e-12, fmt("hydrostatic: p0 ="
            " p + rho0 g depth (%.1e Pa), 0 at the level", w));
        const scalarField e
        (
            makeP("type expression; expression \"1000*9.81*(0.25 - y)\";")
                ->value(x, 1)
        );
        const scalarField h
        (
            makeP("type hydrostatic; g (0 -9.81 0); level (0 0.25 0);")
                ->value(x, 1000)
        );
        check(max(mag(e - h)) < 1e-9, fmt("pressure expression"
            " 1000*9.81*(0.25 - y) = hydrostatic (%.1e Pa)", max(mag(e - h))));
    }

    return finish("Test-initialFields");
}

// ************************************************************************* //
