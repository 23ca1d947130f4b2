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
    Test-sphKernel

Description
    Each registered kernel, in 2D and 3D:
      - normalisation: the integral of W over its support is 1 (radial
        quadrature, 1e-6), which checks the constants sigma_d;
      - dW/dr agrees with a central difference of W (1e-6 relative);
      - on a lattice of spacing dx: sum_b V_b W_ab = 1 within 2 % at
        h = 1.3 dx (the solver's default), sum_b V_b grad W_ab = 0 (1e-12),
        and the first moment sum_b V_b (x_b - x_a) grad W_ab = I within 1 %
        at h = 2 dx (at 1.3 dx the lattice itself leaves 1-3 %: cubic
        1.05 %, Wendland C2 2.6 % in 2D, computed independently);
        sphKernel::latticeSum(dx) gives the same sum of V W (1e-12).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphKernel.H"
#include "mathematicalConstants.H"
#include "tensor.H"
#include "testTools.H"
#include <cmath>

using namespace Foam;
using namespace Foam::testTools;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    const wordList kernels
    (
        sphKernel::dictionaryConstructorTablePtr_->sortedToc()
    );
    Info<< "Kernels: " << kernels << nl;
    check(kernels.size() >= 3, "at least three kernels are registered");

    for (const word& kName : kernels)
    {
        for (label nDim = 2; nDim <= 3; ++nDim)
        {
            dictionary d;
            d.add("type", kName);
            const scalar h = 0.37;
            autoPtr<sphKernel> k(sphKernel::New(d, nDim, h));
            const scalar R = k->support();

            // Radial quadrature of the normalisation (midpoint, fine)
            const label nq = 200000;
            scalar I = 0;
            for (label q = 0; q < nq; ++q)
            {
                const scalar r = (q + 0.5)*R/nq;
                const scalar shell =
                    nDim == 2 ? 2*constant::mathematical::pi*r
                  : 4*constant::mathematical::pi*r*r;
                I += k->W(r)*shell*R/nq;
            }
            // At r = 0 (coincident particles) grad W is its limit, zero;
            // NaN fails both tests (every comparison with NaN is false)
            {
                const vector g0 = k->gradW(vector::zero, 0);
                scalar W1[1] = {0};
                vector G1[1] = {vector::zero};
                k->evaluate(1, W1, G1);
                check
                (
                    std::isfinite(mag(g0)) && mag(g0) == 0
                 && std::isfinite(mag(G1[0])) && mag(G1[0]) == 0
                 && std::isfinite(W1[0]) && W1[0] > 0,
                    kName + " " + std::to_string(nDim)
                  + "D: grad W = 0 and W = W(0) at r = 0"
                );
            }
            check(mag(I - 1) < 1e-6, kName + " " + std::to_string(nDim)
                + "D: integral of W = " + std::to_string(I));

            // Derivative against a central difference
            scalar worst = 0;
            for (label q = 1; q < 50; ++q)
            {
                const scalar r = q*R/50, e = 1e-6*h;
                const scalar fd = (k->W(r + e) - k->W(r - e))/(2*e);
                worst = max(worst, mag(fd - k->dWdr(r))/(mag(k->dWdr(0.5*h)) + VSMALL));
            }
            check(worst < 1e-6, kName + " " + std::to_string(nDim)
                + "D: dW/dr matches finite differences (" + std::to_string(worst) + ")");

            // Lattice sums at h = 1.3 dx (sum of W) and h = 2 dx (moment)
            for (const scalar hByDx : {1.3, 2.0})
            {
            const scalar dx = h/hByDx;
            const label nl = label(R/dx) + 2;
            const scalar V = pow(dx, nDim);
            scalar sumW = k->W(0)*V;
            vector sumG(Zero);
            tensor M(Zero);
            for (label i = -nl; i <= nl; ++i)
            for (label j = -nl; j <= nl; ++j)
            for (label l = (nDim == 3 ? -nl : 0); l <= (nDim == 3 ? nl : 0); ++l)
            {
                if (i == 0 && j == 0 && l == 0) continue;
                const vector xb(i*dx, j*dx, l*dx);   // x_b - x_a, a at origin
                const scalar r = mag(xb);
                if (r >= R) continue;
                sumW += k->W(r)*V;
                const vector g = k->gradW(-xb, r);   // r_ab = x_a - x_b
                sumG += V*g;
                M += V*(xb*g);
            }
            tensor Id(Zero);
            for (label c = 0; c < nDim; ++c) Id(c, c) = 1;
            if (hByDx < 1.5)
            check(mag(sumW - 1) < 0.02, kName + " " + std::to_string(nDim)
                + "D: lattice sum of V W = " + std::to_string(sumW));
            check(mag(k->latticeSum(dx) - sumW) < 1e-12, kName + " "
                + std::to_string(nDim) + "D: latticeSum(dx) is that sum at h = "
                + std::to_string(hByDx) + " dx");
            check(mag(sumG) < 1e-12/h, kName + " " + std::to_string(nDim)
                + "D: lattice sum of V grad W vanishes");
            if (hByDx > 1.5)
            check(mag(M - Id) < 0.01, kName + " " + std::to_string(nDim)
                + "D: lattice first moment = I within 1 % at h = 2 dx ("
                + std::to_string(mag(M - Id)) + ")");
            }
        }
    }

    // A misspelt kernel is refused (tested by the solver tests); the
    // selector lists the valid ones through FatalIOErrorInLookup.

    return finish("Test-sphKernel");
}
