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
    Test-particleCollisions

Description
    The particle-collision effect (Kruisbrink et al. 2018):
      - a head-on pair closer than the collision distance leaves with its
        normal relative velocity reversed times e, its tangential part and
        its momentum kept; a separating pair and a pair beyond the
        distance are left alone;
      - a water particle approaching a wall particle closer than
        wallDistance dx rebounds with -e times its normal velocity;
      - on a jittered lattice of water with random velocities (many
        collisions at once): total momentum kept to round-off and kinetic
        energy not increased, also with a wall row 0.7 dx below the first
        water row (energy only).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "particleCollisions.H"
#include "sphKernel.H"
#include "neighbourList.H"
#include "sphMaterialList.H"
#include "Random.H"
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
    const scalar dx = 0.01, e = 0.5;
    dictionary kd;
    kd.add("type", "cubicSpline");
    autoPtr<sphKernel> k(sphKernel::New(kd, 2, 1.3*dx));
    dictionary cd;
    cd.add("restitution", e);
    sphEffects::particleCollisions coll("particleCollisions", cd, materials);

    auto particle = [&](sphParticles& P, const label c, const point& x,
                        const vector& U, const bool wall, const scalar m)
    {
        P.x()[c] = x;
        P.U()[c] = U;
        P.m()[c] = m;
        P.rho()[c] = 1000;
        P.material()[c] = wall ? 1 : 0;
        P.kind()[c] = wall ? sphParticles::WALL : sphParticles::FLUID;
        P.fixed()[c] = wall;
    };

    // Pairs: (0, 1) head-on at 0.3 dx, unequal masses, with a tangential
    // part; (2, 3) separating at 0.3 dx; (4, 5) approaching at 0.6 dx;
    // (6 water, 7 wall) approaching at 0.6 dx
    {
        sphParticles P(2, dx);
        P.setSize(8);
        const scalar m = 0.1;
        particle(P, 0, point(0, 0, 0), vector(1, 0.2, 0), false, m);
        particle(P, 1, point(0.3*dx, 0, 0), vector(-1, -0.1, 0), false, 3*m);
        particle(P, 2, point(1, 0, 0), vector(-1, 0, 0), false, m);
        particle(P, 3, point(1 + 0.3*dx, 0, 0), vector(1, 0, 0), false, m);
        particle(P, 4, point(2, 0, 0), vector(1, 0, 0), false, m);
        particle(P, 5, point(2 + 0.6*dx, 0, 0), vector(-1, 0, 0), false, m);
        particle(P, 6, point(3, 0.6*dx, 0), vector(0.3, -1, 0), false, m);
        particle(P, 7, point(3, 0, 0), vector::zero, true, m);
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        const vectorField U0(P.U());
        coll.correctVelocity(P, nbrs, P.U());
        const vectorField& U = P.U();
        const scalar vn0 = U0[0].x() - U0[1].x(), vn = U[0].x() - U[1].x();
        check(mag(vn + e*vn0) < 1e-12, fmt("head-on pair: normal relative velocity "
            "%.4f -> %.4f (-e times it)", vn0, vn));
        check(mag(U[0].y() - U0[0].y()) + mag(U[1].y() - U0[1].y()) < 1e-15,
            "head-on pair: tangential velocities kept");
        check(mag(m*U[0] + 3*m*U[1] - m*U0[0] - 3*m*U0[1]) < 1e-15,
            "head-on pair: momentum kept");
        check(U[2] == U0[2] && U[3] == U0[3], "separating pair left alone");
        check(U[4] == U0[4] && U[5] == U0[5], "pair at 0.6 dx (beyond 0.5 dx) left alone");
        check(mag(U[6].y() - e) < 1e-12 && mag(U[6].x() - 0.3) < 1e-15 && U[7] == U0[7],
            fmt("water on a wall at 0.6 dx (inside 0.75 dx): normal velocity -1 -> %.3f,"
                " tangential kept, wall unmoved", U[6].y()));
    }

    // Water on solid particles at 0.6 dx: a moving one (2 m) shares the
    // impulse, the pair's momentum kept; a clamped one is rigid
    {
        sphParticles P(2, dx);
        P.setSize(4);
        const scalar m = 0.1;
        particle(P, 0, point(0, 0.6*dx, 0), vector(0.3, -1, 0), false, m);
        particle(P, 1, point(0, 0, 0), vector(0, 0.5, 0), false, 2*m);
        particle(P, 2, point(1, 0.6*dx, 0), vector(0, -1, 0), false, m);
        particle(P, 3, point(1, 0, 0), vector::zero, false, m);
        P.kind()[1] = sphParticles::SOLID;
        P.kind()[3] = sphParticles::SOLID;
        P.fixed()[3] = true;
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        const vectorField U0(P.U());
        coll.correctVelocity(P, nbrs, P.U());
        const vectorField& U = P.U();
        const scalar vn0 = U0[0].y() - U0[1].y(), vn = U[0].y() - U[1].y();
        check(mag(vn + e*vn0) < 1e-12 && mag(U[0].x() - 0.3) < 1e-15,
            fmt("water on a moving solid: normal relative velocity %.3f -> %.3f", vn0, vn));
        check(mag(m*U[0] + 2*m*U[1] - m*U0[0] - 2*m*U0[1]) < 1e-15,
            "water on a moving solid: the pair's momentum kept (the solid takes the impulse)");
        check(mag(U[2].y() - e) < 1e-12 && U[3] == U0[3],
            "water on a clamped solid: rigid, -1 -> e, the clamp unmoved");
    }

    // Many at once: a jittered lattice, random velocities, a wall row below
    for (const bool withWall : {false, true})
    {
        const label nl = 20;
        sphParticles P(2, dx);
        P.setSize(nl*nl + (withWall ? nl : 0));
        Random rnd(7);
        label c = 0;
        for (label j = 0; j < nl; ++j)
        for (label i = 0; i < nl; ++i, ++c)
        {
            const vector jitter(0.45*dx*(2*rnd.sample01<scalar>() - 1),
                                0.45*dx*(2*rnd.sample01<scalar>() - 1), 0);
            const vector u(2*rnd.sample01<scalar>() - 1, 2*rnd.sample01<scalar>() - 1, 0);
            particle(P, c, point((i + 0.5)*dx, (j + 0.5)*dx, 0) + jitter, u, false,
                0.1*(1 + rnd.sample01<scalar>()));
        }
        for (label i = 0; withWall && i < nl; ++i, ++c)
        {
            particle(P, c, point((i + 0.5)*dx, -0.2*dx, 0), vector::zero, true, 0.1);
        }
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        auto momentum = [&]()
        {
            vector s(Zero);
            forAll(P.U(), q) { if (P.kind()[q] == sphParticles::FLUID) s += P.m()[q]*P.U()[q]; }
            return s;
        };
        auto energy = [&]()
        {
            scalar s = 0;
            forAll(P.U(), q) { s += 0.5*P.m()[q]*magSqr(P.U()[q]); }
            return s;
        };
        const vector M0 = momentum();
        const scalar E0 = energy();
        const label n0 = coll.nCollisions();
        coll.correctVelocity(P, nbrs, P.U());
        const label nc = coll.nCollisions() - n0;
        const scalar E1 = energy();
        check(nc > 10, std::string(withWall ? "jittered lattice with a wall: " : "jittered lattice: ")
            + fmt("%.0f collisions", nc));
        check(E1 <= E0, fmt("kinetic energy %.6f -> %.6f (not increased)", E0, E1));
        if (!withWall)
        {
            check(mag(momentum() - M0) < 1e-14*mag(M0) + 1e-15,
                fmt("momentum kept: change %.2e", mag(momentum() - M0)));
        }
    }

    // Position constraint: a floor of two wall rows (face at y = 0), water
    // inside it in front of a wall particle, between two, and clear of it;
    // the first two end wallDistance (0.75 dx) from every wall particle,
    // outside the face, their velocities kept; the third is not moved.
    // With constrainPositions false nothing moves
    for (const bool on : {true, false})
    {
        const label nw = 10;
        sphParticles P(2, dx);
        P.setSize(2*nw + 3);
        label c = 0;
        for (label r = 0; r < 2; ++r)
        for (label i = 0; i < nw; ++i, ++c)
        {
            particle(P, c, point((i + 0.5)*dx, -(r + 0.5)*dx, 0), vector::zero, true, 0.1);
        }
        const label w0 = c;
        particle(P, c++, point(4.5*dx, -0.2*dx, 0), vector(0.1, -1, 0), false, 0.1);
        particle(P, c++, point(6*dx, -0.1*dx, 0), vector(0, -1, 0), false, 0.1);
        particle(P, c++, point(2*dx, 0.6*dx, 0), vector(0, -1, 0), false, 0.1);
        const vectorField x0(P.x()), U0(P.U());
        dictionary pd;
        pd.add("constrainPositions", on);
        sphEffects::particleCollisions pc("particleCollisions", pd, materials);
        neighbourList nbrs(*k);
        nbrs.build(P.x(), 2);
        pc.constrainPositions(P, nbrs, P.x());
        scalar closest = GREAT, lowest = GREAT;
        for (label q = w0; q < w0 + 2; ++q)
        {
            lowest = min(lowest, P.x()[q].y());
            for (label j = 0; j < w0; ++j) closest = min(closest, mag(P.x()[q] - P.x()[j]));
        }
        bool untouched = true;
        for (label q = 0; q < P.size(); ++q)
        {
            untouched = untouched && P.U()[q] == U0[q] && (q < w0 + 2 || P.x()[q] == x0[q]);
        }
        if (on)
        {
            check(closest > 0.75*dx*(1 - 1e-12) && lowest >= 0,
                fmt("water inside a wall moved out: closest to a wall particle %.4f dx,"
                    " lowest centre %.3f dx above the face", closest/dx, lowest/dx));
            check(untouched, "velocities and the clear particle kept");
        }
        else
        {
            check(P.x() == x0, "constrainPositions false: nothing moved");
        }
    }

    return finish("Test-particleCollisions");
}
