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
    Test-neighbourList

Description
    The cell-linked neighbour list against a brute-force O(N^2) search on
    random particles in 2D and 3D: the same pairs (as sets per particle),
    the same cached W and grad W (each kernel), and no self pairs.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphKernel.H"
#include "neighbourList.H"
#include "Random.H"
#include "testTools.H"
#include <cmath>
#include <map>

using namespace Foam;
using namespace Foam::testTools;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    Random rnd(1234);
    for (const word kernelType : {"cubicSpline", "wendlandC2", "quinticSpline"})
    for (label nDim = 2; nDim <= 3; ++nDim)
    {
        dictionary d;
        d.add("type", kernelType);
        const scalar dx = 0.01;
        autoPtr<sphKernel> k(sphKernel::New(d, nDim, 1.3*dx));

        const label n = (nDim == 2 ? 3000 : 4000);
        const scalar L = (nDim == 2 ? 0.5 : 0.15);
        vectorField x(n);
        forAll(x, i)
        {
            x[i] = vector
            (
                L*rnd.sample01<scalar>(), L*rnd.sample01<scalar>(),
                nDim == 3 ? L*rnd.sample01<scalar>() : 0
            );
        }
        // a few exact duplicates and pairs at exactly the support radius
        x[1] = x[0];
        x[3] = x[2] + vector(k->support(), 0, 0);

        neighbourList fast(*k), brute(*k);
        fast.build(x, nDim);
        brute.buildBruteForce(x);

        check(fast.nPairs() == brute.nPairs(), std::to_string(nDim)
            + "D: same number of pairs (" + std::to_string(fast.nPairs())
            + " vs " + std::to_string(brute.nPairs()) + ")");

        label nBadRow = 0, nSelf = 0, nNaN = 0;
        scalar worstW = 0, worstG = 0;
        for (label a = 0; a < n; ++a)
        {
            std::map<label, label> bk;
            for (label q = brute.begin(a); q < brute.end(a); ++q) bk[brute.nbr(q)] = q;
            if (label(bk.size()) != fast.end(a) - fast.begin(a)) ++nBadRow;
            for (label q = fast.begin(a); q < fast.end(a); ++q)
            {
                const label b = fast.nbr(q);
                if (b == a) ++nSelf;
                auto it = bk.find(b);
                if (it == bk.end()) { ++nBadRow; continue; }
                // NaN-aware: a NaN difference is kept (max() would drop it)
                const scalar dW = mag(fast.W(q) - brute.W(it->second));
                const scalar dG = mag(fast.gradW(q) - brute.gradW(it->second));
                if (!(dW <= worstW)) worstW = dW;
                if (!(dG <= worstG)) worstG = dG;
                if (!std::isfinite(mag(fast.gradW(q)))) ++nNaN;
            }
        }
        check(nBadRow == 0, std::to_string(nDim) + "D: every row holds the brute-force neighbours");
        check(nSelf == 0, std::to_string(nDim) + "D: no self pairs");
        // (the list's fill evaluates a row at once, sphKernel::evaluate;
        // the brute force pair by pair)
        check(worstW == 0 && worstG == 0, kernelType + " " + std::to_string(nDim) + "D: identical W and grad W");
        check(fast.end(0) - fast.begin(0) > 0, std::to_string(nDim) + "D: duplicate particles are neighbours");
        check(nNaN == 0, kernelType + " " + std::to_string(nDim) + "D: every grad W finite (duplicates: r = 0)");

        // Rebuilding after a move gives the same result as a fresh list
        x += vector(0.3*dx, -0.2*dx, 0);
        fast.build(x, nDim);
        brute.buildBruteForce(x);
        check(fast.nPairs() == brute.nPairs(), std::to_string(nDim) + "D: rebuild after a move");
    }

    return finish("Test-neighbourList");
}
