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
    Test-repulsiveShifting

Description
    The inverse-square particle shifting (Xu et al. 2009):
      - inside a water lattice in motion nothing moves (the sum is zero by
        symmetry), and nothing moves at rest (alpha = max |u| dt = 0);
      - a pair at 0.3 dx inside the lattice is pushed apart along its
        line, each shift at most maxShift dx;
      - a surface particle on the lattice's top row is not moved (no
        neighbour closer than dx), but one with a partner 0.3 dx above it
        is pushed away from it, along the surface normal (pairs closer than
        dx/2 are pushed in full);
      - a lone water particle dx above a wall row is not pushed, one 0.6 dx
        above it is pushed up.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "repulsiveShifting.H"
#include "sphKernel.H"
#include "neighbourList.H"
#include "sphMaterialList.H"
#include "point.H"
#include "testTools.H"

using namespace Foam;
using namespace Foam::testTools;

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    dictionary mDict;
    addWater(mDict);
    addWalls(mDict);
    sphMaterialList materials(mDict);
    const scalar dx = 0.01, dt = 1e-3, cap = 0.1;
    dictionary kd;
    kd.add("type", "cubicSpline");
    autoPtr<sphKernel> k(sphKernel::New(kd, 2, 1.3*dx));
    dictionary sd;
    sd.add("coefficient", 0.1);
    sd.add("maxShift", cap);
    sphEffects::repulsiveShifting shifting("repulsiveShifting", sd, materials);

    // A water lattice nl x nl (spacing dx), velocity u, with an optional
    // wall row below it; returns the index of particle (i, j)
    const label nl = 11;
    auto lattice = [&](sphParticles& P, const vector& u)
    {
        P.setSize(nl*nl);
        for (label j = 0; j < nl; ++j)
        for (label i = 0; i < nl; ++i)
        {
            const label c = j*nl + i;
            P.x()[c] = point(i*dx, j*dx, 0);
            P.U()[c] = u;
            P.m()[c] = 1000*dx*dx;
            P.rho()[c] = 1000;
            P.material()[c] = 0;
            P.kind()[c] = sphParticles::FLUID;
            P.fixed()[c] = false;
        }
    };
    auto at = [&](const label i, const label j) { return j*nl + i; };
    auto shiftOf = [&](const sphParticles& P, const labelList& fs)
    {
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        vectorField s(P.size(), Zero);
        shifting.shiftPositions(P, nbrs, fs, dt, s);
        return s;
    };
    const label c = at(nl/2, nl/2);

    {
        sphParticles P(2, dx);
        lattice(P, vector(1, 0, 0));
        const vectorField s(shiftOf(P, labelList(P.size(), 0)));
        check(mag(s[c]) < 1e-12*dx, fmt("lattice in motion: centre shift %.1e dx", mag(s[c])/dx));
        lattice(P, Zero);
        P.x()[at(nl/2 + 1, nl/2)] = P.x()[c] + vector(0.3*dx, 0, 0);
        const vectorField s0(shiftOf(P, labelList(P.size(), 0)));
        check(max(mag(s0)) == 0, "water at rest: nothing moves, even a close pair");
    }
    {
        sphParticles P(2, dx);
        lattice(P, vector(1, 0, 0));
        const label p = at(nl/2 + 1, nl/2);
        P.x()[p] = P.x()[c] + vector(0.3*dx, 0, 0);
        const vectorField s(shiftOf(P, labelList(P.size(), 0)));
        check(s[c].x() < 0 && s[p].x() > 0,
            fmt("pair at 0.3 dx pushed apart: %.3f dx and %.3f dx", s[c].x()/dx, s[p].x()/dx));
        check(mag(s[c].y()) < 1e-12*dx && mag(s[p].y()) < 1e-12*dx, "along its line");
        check(max(mag(s)) <= cap*dx*(1 + 1e-12),
            fmt("largest shift %.3f dx (maxShift %.1f dx)", max(mag(s))/dx, cap));
    }
    {
        sphParticles P(2, dx);
        lattice(P, vector(1, 0, 0));
        labelList fs(P.size(), 0);
        for (label i = 0; i < nl; ++i) fs[at(i, nl - 1)] = 1;
        const label t = at(nl/2, nl - 1);
        const vectorField s(shiftOf(P, fs));
        check(mag(s[t]) < 1e-12*dx, fmt("surface particle on the top row: shift %.1e dx", mag(s[t])/dx));
        // a partner 0.3 dx above it, on the surface too
        P.setSize(nl*nl + 1);
        const label q = nl*nl;
        P.x()[q] = P.x()[t] + vector(0, 0.3*dx, 0);
        P.U()[q] = vector(1, 0, 0);
        P.m()[q] = P.m()[t];
        P.rho()[q] = 1000;
        P.material()[q] = 0;
        P.kind()[q] = sphParticles::FLUID;
        P.fixed()[q] = false;
        fs.setSize(P.size());
        fs[q] = 1;
        const vectorField s2(shiftOf(P, fs));
        check(s2[q].y() > 0 && s2[t].y() < 0,
            fmt("surface pair at 0.3 dx along the normal pushed apart: %.3f dx and %.3f dx",
                s2[q].y()/dx, s2[t].y()/dx));
    }
    for (const scalar gap : {1.0, 0.6})
    {
        sphParticles P(2, dx);
        const label nw = 11;
        P.setSize(nw + 1);
        for (label i = 0; i < nw; ++i)
        {
            P.x()[i] = point(i*dx, 0, 0);
            P.U()[i] = Zero;
            P.m()[i] = 1000*dx*dx;
            P.rho()[i] = 1000;
            P.material()[i] = 1;
            P.kind()[i] = sphParticles::WALL;
            P.fixed()[i] = true;
        }
        const label w = nw;
        P.x()[w] = point(nw/2*dx, gap*dx, 0);
        P.U()[w] = vector(1, 0, 0);
        P.m()[w] = 1000*dx*dx;
        P.rho()[w] = 1000;
        P.material()[w] = 0;
        P.kind()[w] = sphParticles::FLUID;
        P.fixed()[w] = false;
        const vectorField s(shiftOf(P, labelList(P.size(), 0)));
        if (gap == 1.0)
        {
            check(mag(s[w]) < 1e-12*dx, fmt("water dx above a wall row: shift %.1e dx", mag(s[w])/dx));
        }
        else
        {
            check(s[w].y() > 0 && mag(s[w].x()) < 1e-12*dx,
                fmt("water 0.6 dx above a wall row: pushed up %.3f dx", s[w].y()/dx));
        }
    }

    return finish("Test-repulsiveShifting");
}
