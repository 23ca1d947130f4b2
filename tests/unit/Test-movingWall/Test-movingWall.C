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
    Test-movingWall

Description
    The movingWall boundary condition (x = x0 + d(t), u = d'(t)):
      - the particles of a shape are those the generator gave it: inside it
        and in no shape listed after it (a site of the piston also inside
        a later shape is not the piston's), of its material;
      - every hook puts them at x0 + d(t) with u = d'(t): for a sine
        d = A sin(2 pi f t), u = A 2 pi f cos(2 pi f t) within 1e-8 of A
        omega; for a table, the slope of its segment;
      - the water is left alone, and maxDeltaT = CFL h/abs(d'(t));
      - through sphBoundaryList: selection by material, and the hooks.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "movingWall.H"
#include "sphBoundaryList.H"
#include "neighbourList.H"
#include "sphKernel.H"
#include "IStringStream.H"
#include "point.H"
#include "DynamicList.H"
#include "mathematicalConstants.H"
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
    const scalar dx = 0.01;

    // Shapes: a wall block, the piston (x in (0, 0.03)), and a later wall
    // box that takes the piston's top row (y in (0.04, 0.05))
    const dictionary geometry(IStringStream(
        "block  { type box; min (-0.1 0 0); max (-0.05 0.05 0); material walls; }"
        "piston { type box; min (0 0 0); max (0.03 0.05 0); material walls; }"
        "lid    { type box; min (-0.1 0.04 0); max (0.1 0.05 0); material walls; }"
    )());

    // Particles: the lattice sites of the three shapes (walls) and a few
    // water particles inside the piston's box (water particles of the
    // piston's region are not its walls)
    sphParticles P(2, dx);
    DynamicList<point> pts;
    DynamicList<label> isWater;
    for (label j = 0; j < 5; ++j)
    for (label i = -10; i < 10; ++i)
    {
        const point p((i + 0.5)*dx, (j + 0.5)*dx, 0);
        const bool inBlock = p.x() < -0.05;
        const bool inPiston = p.x() > 0 && p.x() < 0.03;
        const bool inLid = p.y() > 0.04;
        if (inBlock || inPiston || inLid)
        {
            pts.append(p);
            isWater.append(0);
        }
        else if (p.x() > 0.03)
        {
            pts.append(p);
            isWater.append(1);
        }
    }
    P.setSize(pts.size());
    label nPiston = 0;
    forAll(pts, c)
    {
        P.x()[c] = pts[c];
        P.x0()[c] = pts[c];
        P.m()[c] = 0.1;
        P.rho()[c] = 1000;
        P.material()[c] = isWater[c] ? 0 : 1;
        P.kind()[c] = isWater[c] ? sphParticles::FLUID : sphParticles::WALL;
        if (!isWater[c] && pts[c].x() > 0 && pts[c].x() < 0.03 && pts[c].y() < 0.04)
        {
            ++nPiston;
        }
    }

    const scalar A = 0.02, f = 0.8, omega = constant::mathematical::twoPi*f;
    const dictionary bcDict(IStringStream(
        "type movingWall; shape piston; motion sine;"
        "motionCoeffs { frequency 0.8; amplitude 0.02; scale (1 0 0);"
        " level (0 0 0); }"
    )());
    sphBoundaries::movingWall wall("piston", bcDict, geometry, materials);
    wall.select(P, 3);
    check(wall.ids().size() == nPiston && nPiston == 12,
        fmt("shape piston: %g particles selected, %g expected (3 x 4: its top"
            " row is the lid's)", wall.ids().size(), nPiston));

    const vectorField xWater0(P.x());
    bool moved = true, velocity = true, water = true;
    for (const scalar t : {0.0, 0.1, 0.37, 1.0})
    {
        wall.beginStep(P, t);
        const vector d(A*std::sin(omega*t), 0, 0);
        const vector u(A*omega*std::cos(omega*t), 0, 0);
        for (const label i : wall.ids())
        {
            moved = moved && mag(P.x()[i] - P.x0()[i] - d) < 1e-15;
            velocity = velocity && mag(P.U()[i] - u) < 1e-8*A*omega;
        }
        forAll(P.x(), i)
        {
            if (isWater[i]) water = water && P.x()[i] == xWater0[i] && P.U()[i] == vector::zero;
        }
    }
    check(moved, "beginStep: x = x0 + A sin(omega t) at t = 0, 0.1, 0.37, 1 s");
    check(velocity, "beginStep: u = A omega cos(omega t) within 1e-8 A omega");
    check(water, "water particles left alone");

    dictionary kd;
    kd.add("type", "cubicSpline");
    autoPtr<sphKernel> k(sphKernel::New(kd, 2, 1.3*dx));
    neighbourList nbrs(*k);
    nbrs.build(P.x(), 2);
    {
        const scalar t = 0.6;
        vectorField U(P.size(), Zero), x(P.x());
        wall.constrainVelocity(P, nbrs, t, U);
        wall.constrainPositions(P, nbrs, t, x, U);
        const label i = wall.ids()[0];
        check(mag(U[i].x() - A*omega*std::cos(omega*t)) < 1e-8*A*omega
           && mag(x[i].x() - P.x0()[i].x() - A*std::sin(omega*t)) < 1e-15,
            "constrainVelocity, constrainPositions at t = 0.6 s");
        const scalar dtB = wall.maxDeltaT(P, k->h(), t);
        check(mag(dtB - 0.2*k->h()/mag(A*omega*std::cos(omega*t))) < 1e-9*dtB,
            fmt("maxDeltaT = 0.2 h/|d'| = %.4g s", dtB));
    }

    // A table: d' is the slope of the segment
    {
        const dictionary tDict(IStringStream(
            "type movingWall; material walls; motion table"
            " ((0 (0 0 0)) (1 (0.01 0.02 0)) (2 (0.01 0.02 0)));"
        )());
        sphBoundaryList list(dictionary(), geometry, materials);
        check
        (
            list.size() == 1 && list[0].type() == "wall",
            "an empty boundaryConditions: the walls' default wall condition only"
        );
        dictionary bcs;
        bcs.add("paddle", tDict);
        sphBoundaryList list2(bcs, geometry, materials);
        list2.select(P, 3);
        const label nWalls = P.size() - [&]{ label n = 0; for (const label w : isWater) n += w; return n; }();
        check(list2[0].ids().size() == nWalls,
            fmt("material walls: %g particles, %g walls", list2[0].ids().size(), nWalls));
        list2.beginStep(P, 0.5);
        const label i = list2[0].ids()[0];
        check(mag(P.U()[i] - vector(0.01, 0.02, 0)) < 1e-9
           && mag(P.x()[i] - P.x0()[i] - vector(0.005, 0.01, 0)) < 1e-15,
            "table: u = segment slope (0.01 0.02 0), x = x0 + d(0.5) through the list");
        list2.prescribeIntermediate(P, 1.5);
        check(mag(P.U()[i]) < 1e-9, "table: at rest on its flat segment");
        word limiter("none");
        const scalar dt = list2.maxDeltaT(P, k->h(), 0.5, 1.0, limiter);
        check(limiter == "paddle" && dt < 1.0, "the list names the limiting condition");
    }

    return finish("Test-movingWall");
}
