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
    Test-wall

Description
    The wall boundary condition (no penetration on the wall's face), on
    the corner of a tank: a floor and a left wall of three layers
    (centres at -0.5, -1.5, -2.5 dx, faces at 0) and water on the lattice
    (i + 0.5, j + 0.5) dx.  With s_min = (0.5 + faceDistance) dx from the
    first layer's centres, i.e. faceDistance dx from the face:
      - the lattice is left exactly as it is, the corner's water too (the
        normals are the lattice's axes, not the colour gradient's lean
        next to the corner);
      - a water particle inside s_min is moved out to it along the
        normal, its tangential position kept, in front of a wall particle
        and between two; in the corner, out of both walls;
      - touching the face, an approach velocity loses its normal part, the
        tangential part kept; a leaving one, or one off the face, is kept;
      - faceDistance 0 holds the centre at the face itself, the default
        0.25 a quarter spacing off it; noPenetration false does nothing;
      - solids (the kinematic contact, at s_min = dx whatever
        faceDistance is): in a sub-step the approach that would pass
        s_min is cut to land on it, nothing pushes out; after
        the correction the approach of a touching solid is removed; a
        solid's position is never moved;
      - sphBoundaryList adds the condition for a rigidWall material that
        no wall condition holds, and not beside a user's.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "wall.H"
#include "sphBoundaryList.H"
#include "neighbourList.H"
#include "sphKernel.H"
#include "IStringStream.H"
#include "point.H"
#include "DynamicList.H"
#include "testTools.H"

using namespace Foam;
using namespace Foam::testTools;

namespace
{
    const scalar dx = 0.01;

    //- The tank's corner: walls, then water on the lattice, then extra
    //  water particles at the given points
    void build(sphParticles& P, const List<point>& extra)
    {
        DynamicList<point> pts;
        DynamicList<label> water;
        for (label j = -3; j < 8; ++j)
        for (label i = -3; i < 10; ++i)
        {
            if (i >= 0 && j >= 0) continue;
            pts.append(point((i + 0.5)*dx, (j + 0.5)*dx, 0));
            water.append(0);
        }
        for (label j = 0; j < 5; ++j)
        for (label i = 0; i < 6; ++i)
        {
            pts.append(point((i + 0.5)*dx, (j + 0.5)*dx, 0));
            water.append(1);
        }
        for (const point& p : extra) { pts.append(p); water.append(1); }
        P.setSize(pts.size());
        forAll(pts, c)
        {
            P.x()[c] = pts[c];
            P.x0()[c] = pts[c];
            P.U()[c] = Zero;
            P.m()[c] = 1000*dx*dx;
            P.rho()[c] = 1000;
            P.material()[c] = water[c] ? 0 : 1;
            P.kind()[c] = water[c] ? sphParticles::FLUID : sphParticles::WALL;
        }
    }

    const dictionary geometry(IStringStream(
        "tank { type box; min (-0.03 -0.03 0); max (0.1 0.08 0); material walls; }"
    )());
}

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    dictionary mDict;
    addWater(mDict);
    addWalls(mDict);
    sphMaterialList materials(mDict);
    dictionary kd;
    kd.add("type", "cubicSpline");
    autoPtr<sphKernel> k(sphKernel::New(kd, 2, 1.3*dx));

    const dictionary on
    (
        IStringStream("type wall; material walls; faceDistance 0.5;")()
    );

    // The lattice, untouched
    {
        sphParticles P(2, dx);
        build(P, List<point>());
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        sphBoundaries::wall wall("walls", on, geometry, materials);
        wall.select(P, 3);
        vectorField x(P.x()), U(P.size(), Zero);
        forAll(U, i)
        {
            if (P.kind()[i] == sphParticles::FLUID) U[i] = vector(0.3, -0.2, 0);
        }
        const vectorField U0(U);
        wall.constrainPositions(P, nbrs, 0, x, U);
        bool same = true;
        forAll(x, i) { same = same && x[i] == P.x()[i]; }
        check(same && wall.nMoved() == 0,
            "the lattice (its corner too) is left exactly where it is");
        // The first row touches the floor: its approach goes; the rest
        // keep theirs
        sphParticles& Q = P;
        U = U0;
        wall.constrainVelocity(Q, nbrs, 0, U);
        bool touch = true, off = true;
        forAll(U, i)
        {
            if (P.kind()[i] != sphParticles::FLUID) continue;
            const scalar y = P.x()[i].y();
            if (y < dx) touch = touch && U[i] == vector(0.3, 0, 0);
            else off = off && U[i] == U0[i];
        }
        check(touch, "touching the floor: the approach removed, (0.3 -0.2) -> (0.3 0)");
        check(off, "off the face: the velocity kept");
    }

    // Particles inside s_min
    {
        const List<point> extra
        ({
            point(8.5*dx, 0.3*dx, 0),   // in front of a floor particle
            point(8.0*dx, 0.2*dx, 0),   // between two
            point(0.2*dx, 3.7*dx, 0),   // at the left wall
            point(0.2*dx, 0.3*dx, 0)    // in the corner
        });
        sphParticles P(2, dx);
        build(P, extra);
        const label n0 = P.size() - extra.size();
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        sphBoundaries::wall wall("walls", on, geometry, materials);
        wall.select(P, 3);
        vectorField x(P.x()), U(P.size(), Zero);
        U[n0] = vector(0.4, -1, 0);
        U[n0 + 1] = vector(0.4, 1, 0);
        vectorField Uv(U);
        wall.constrainVelocity(P, nbrs, 0, Uv);
        check(Uv[n0] == vector(0.4, 0, 0) && Uv[n0 + 1] == vector(0.4, 1, 0),
            "inside: approach (0.4 -1) -> (0.4 0), leaving (0.4 1) kept");
        wall.constrainPositions(P, nbrs, 0, x, U);
        const scalar e = 1e-15;
        check(mag(x[n0] - point(8.5*dx, 0.5*dx, 0)) < e,
            "in front of a floor particle: y 0.3 dx -> 0.5 dx, x kept");
        check(mag(x[n0 + 1] - point(8.0*dx, 0.5*dx, 0)) < e,
            "between two floor particles: y 0.2 dx -> 0.5 dx");
        check(mag(x[n0 + 2] - point(0.5*dx, 3.7*dx, 0)) < e,
            "at the left wall: x 0.2 dx -> 0.5 dx");
        check(mag(x[n0 + 3] - point(0.5*dx, 0.5*dx, 0)) < e,
            "in the corner: (0.2 0.3) dx -> (0.5 0.5) dx, off both walls");
        check(U[n0] == vector(0.4, 0, 0),
            "constrainPositions removes the approach of what it moves");
        check(wall.nMoved() == 5,
            fmt("5 corrections, the corner's counted per wall (%g)", wall.nMoved()));

        // faceDistance 0: the centre held at the face
        const dictionary zero(IStringStream
        (
            "type wall; material walls; faceDistance 0;"
        )());
        sphBoundaries::wall atFace("walls", zero, geometry, materials);
        atFace.select(P, 3);
        vectorField x0(P.x());
        x0[n0 + 1] = point(8.0*dx, -0.2*dx, 0);
        atFace.constrainPositions(P, nbrs, 0, x0, U);
        check
        (
            x0[n0] == P.x()[n0] && mag(x0[n0 + 1] - point(8.0*dx, 0, 0)) < e,
            "faceDistance 0: 0.3 dx off the face kept, -0.2 dx -> 0"
        );

        // The default faceDistance, 0.25: 0.3 dx off the face kept,
        // -0.2 dx -> 0.25 dx
        const dictionary byDefault(IStringStream("type wall; material walls;")());
        sphBoundaries::wall quarter("walls", byDefault, geometry, materials);
        quarter.select(P, 3);
        vectorField xq(P.x());
        xq[n0 + 1] = point(8.0*dx, -0.2*dx, 0);
        quarter.constrainPositions(P, nbrs, 0, xq, U);
        check
        (
            xq[n0] == P.x()[n0]
         && mag(xq[n0 + 1] - point(8.0*dx, 0.25*dx, 0)) < e,
            "by default faceDistance 0.25: 0.3 dx off the face kept, -0.2 dx -> 0.25 dx"
        );

        const dictionary off(IStringStream
        (
            "type wall; material walls; noPenetration false;"
        )());
        sphBoundaries::wall none("walls", off, geometry, materials);
        none.select(P, 3);
        vectorField x1(P.x()), U1(U);
        U1[n0 + 2] = vector(-1, 0, 0);
        const vectorField U1c(U1);
        none.constrainVelocity(P, nbrs, 0, U1);
        none.constrainPositions(P, nbrs, 0, x1, U1);
        bool same = true;
        forAll(x1, i) { same = same && x1[i] == P.x()[i] && U1[i] == U1c[i]; }
        check(same, "noPenetration false: nothing changed");
    }

    // Solids in their sub-steps (constrainSolidVelocity, the sub-cloud of
    // map): the approach that would take a particle past s_min = dx (its
    // volume's edge on the face) in one sub-step dt is cut to land on it;
    // nothing pushes out
    {
        const List<point> extra
        ({
            point(8.5*dx, 0.6*dx, 0),   // 0.1 dx outside s_min
            point(6.5*dx, 0.6*dx, 0),   // the same, slow
            point(7.5*dx, 0.4*dx, 0),   // 0.1 dx inside
            point(0.6*dx, 3.5*dx, 0)    // at the left wall, leaving
        });
        sphParticles P(2, dx);
        build(P, extra);
        const label n0 = P.size() - extra.size();
        labelList map(extra.size());
        forAll(map, q)
        {
            map[q] = n0 + q;
            P.kind()[n0 + q] = sphParticles::SOLID;
        }
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        // (faceDistance, the water's, left at its default: solids touch at
        // their volume's edge, s_min = dx, whatever it is)
        const dictionary byDefault(IStringStream("type wall; material walls;")());
        sphBoundaries::wall wall("walls", byDefault, geometry, materials);
        wall.select(P, 3);
        const scalar dt = 0.002;    // 0.1 dx in dt: 0.5 m/s
        vectorField xs(extra.size());
        forAll(xs, q) { xs[q] = P.x()[map[q]]; }
        vectorField Us(extra.size());
        Us[0] = vector(0.2, -1, 0);
        Us[1] = vector(0.2, -0.3, 0);
        Us[2] = vector(0.2, -1, 0);
        Us[3] = vector(1, 0.1, 0);
        const vectorField Us0(Us);
        wall.constrainSolidVelocity(P, nbrs, map, dt, xs, Us);
        const scalar e = 1e-12;
        check(mag(Us[0] - vector(0.2, -0.5, 0)) < e,
            "a solid 0.1 dx off s_min: approach -1 -> -0.5 m/s (lands on it in dt)");
        check(Us[1] == Us0[1], "a slow approach that stays off: kept");
        check(Us[2] == vector(0.2, 0, 0),
            "a solid inside s_min: the approach removed, nothing pushes it out");
        check(Us[3] == Us0[3], "leaving the left wall: kept");
        vectorField Uf(P.size(), Zero);
        Uf[n0 + 2] = vector(0.2, -1, 0);
        wall.constrainVelocity(P, nbrs, 0, Uf);
        check(Uf[n0 + 2] == vector(0.2, 0, 0),
            "after the correction a moving solid touching the face: approach removed");
        vectorField xc(P.x()), Uc(Uf);
        wall.constrainPositions(P, nbrs, 0, xc, Uc);
        check(xc[n0 + 2] == P.x()[n0 + 2], "a solid's position is never moved");
    }

    // The list's default: one wall condition per rigidWall material that no
    // wall condition holds
    {
        sphBoundaryList none(dictionary(), geometry, materials);
        check
        (
            none.size() == 1 && none[0].type() == "wall"
         && none[0].name() == "walls" && none[0].material() == 1,
            "no boundaryConditions: the default wall condition of material walls"
        );
        dictionary bcs;
        bcs.add("tankWalls", dictionary(IStringStream
        (
            "type wall; shape tank; faceDistance 0.25;"
        )()));
        sphBoundaryList user(bcs, geometry, materials);
        check
        (
            user.size() == 1 && user[0].name() == "tankWalls",
            "a user's wall condition on the walls' shape: no default beside it"
        );
    }

    return finish("Test-wall");
}


// ************************************************************************* //
