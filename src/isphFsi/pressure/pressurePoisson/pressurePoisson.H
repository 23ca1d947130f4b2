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
Class
    Foam::pressurePoisson

Description
    The correction step's pressure Poisson equation (seed paper eqs. 30-32),
    one system for fluid, solid and wall particles at the intermediate
    positions (eq. 29):

        rho*_a = rho_a + dt rho_a sum_b V_b (u*_a - u*_b) . grad_a W_ab  (30)

        sum_b F_ab (lambda_a p_a - p_b) = (rho*_a - rho0_a)/(rho0_a dt^2)

        F_ab = 4 n_ab m_b / (rho_a + rho_b)^2 (-r_ab . grad_a W_ab)
               / (|r_ab|^2 + eta^2),   eta = 0.1 h                     (32)

    n_ab is the number of the pair's particles that move (2 between fluid
    or solid particles, giving the paper's factor 8; 1 for a fluid-wall
    pair; 0 between walls), lambda_a 1 on water and wall rows and on a
    solid's rows the ppeRelaxation of the solids' pressure model
    projection (sphMaterialList::lambda).  Rows are scaled by m_a, which
    makes the matrix symmetric (m_a F_ab = m_b F_ba) unless levelTerm full
    or surfaceConsistency implicit adds an unsymmetric part.  A
    hypoelastic solid under the solids' pressure model projection
    (solidPressureModel) adds its implicit equation of state
    dp/dt = -K div u to its rows, ... + m_a p_a/(K dt^2) = b_a +
    m_a p_a^n/(K dt^2); under equationOfState it is a moving boundary
    whose rows give the water's pressure on it (boundaryPressure).

    Particles are unknowns (fluid and solid inside the body, walls next to
    them), free surface (p = 0 where the divergence of position
    -sum_b V_b r_ab . grad_a W_ab is below freeSurfaceThreshold; Lind et
    al. 2012), inactive (walls with no fluid or solid neighbour) or dry
    walls (walls in suction, held at p = 0 and the system solved again).
    Negative pressures are cut to zero on fluid and wall particles after
    the solve; solids keep theirs.  Optional terms (theta = levelWeight;
    doc/theory/pressurePoisson.md, doc/theory/pressureGradient.md):

      levelTerm full:     + scale_a sum_b V_b (p_a h_a - p_b h_b) . grad W_ab,
                          h_a = 2 theta/rho_a sum_b V_b grad_a W_ab
                          (diagonal: the p_a h_a part only)
      surfaceConsistency: - c_a . G_a p,  c_a = sum_b F8_ab r_ab,
                          G_a the corrected gradient (Bonet & Lok)
      freeSurfaceOffset:  p_a = max(f dx n . (-G_a p^n), 0) on the surface,
                          f = freeSurfaceOffset, n the outward normal

Usage
    In constant/sphProperties, with the entries of the chosen ppeSolver:
    \verbatim
    pressure
    {
        solver               hypre;
        method               BiCGSTAB;
        tolerance            1e-6;
        freeSurfaceThreshold 1.5;   // default by dimension
        clampNegative        true;
        dryWalls             true;
        dryWallTolerance     1e-3;
        densityCorrection    0;
        surfaceConsistency   none;  // implicit, deferred
        freeSurfaceOffset    0;
        levelTerm            full;  // none, diagonal
        levelWeight          0.5;
    }
    \endverbatim

    \table
        Property             | Description              | Required | Default
        freeSurfaceThreshold | free surface below it    | no       | see below
        clampNegative        | cut p < 0 (fluid, walls) | no       | true
        dryWalls             | walls in suction are dry | no       | true
        dryWallTolerance     | of the dry-wall solves   | no       | see below
        densityCorrection    | kernel-sum share in rho* | no       | 0
        surfaceConsistency   | none, implicit, deferred | no       | none
        freeSurfaceOffset    | p = 0 this far out [dx]  | no       | 0
        levelTerm            | none, diagonal, full     | no       | see below
        levelWeight          | theta, in (0, 1]         | no       | 0.5
    \endtable
    freeSurfaceThreshold defaults to 1.5 in 2D and 2.4 in 3D.
    dryWallTolerance defaults to max(1e-3, tolerance) and must be in
    [tolerance, 1); freeSurfaceOffset is in [0, 1].  levelTerm defaults to
    full with pressure { gradient symmetric; } (the default gradient) and
    to none otherwise; full and diagonal need the symmetric gradient, and
    full (like surfaceConsistency implicit) needs a solver for unsymmetric
    matrices (hypre BiCGSTAB or GMRES, BiCGSTAB).
    What each choice costs: doc/developer/classNotes/pressurePoisson.md.

    References:
    \verbatim
        Amanifard, N., Hesan, M., Rahbar, B. (2011). An SPH approach for
            fluid-hypoelastic structure interactions with free surfaces.
            Conference paper, ISBN 978-988-19251-5-2 (the seed paper).
        Lind, S. J., Xu, R., Stansby, P. K., Rogers, B. D. (2012).
            Incompressible smoothed particle hydrodynamics for free-surface
            flows: a generalised diffusion-based algorithm for stability
            and validations for impulsive flows and propagating waves.
            J. Comput. Phys., 231, 1499-1523.
        Bonet, J., Lok, T.-S. L. (1999). Variational and momentum
            preservation aspects of Smooth Particle Hydrodynamic
            formulations. Comput. Methods Appl. Mech. Eng., 180, 97-115.
    \endverbatim

See also
    Foam::ppeSolver
    Foam::isphProjection
    Foam::sphMaterials::hypoelasticSolid

SourceFiles
    pressurePoisson.C

\*---------------------------------------------------------------------------*/

#ifndef pressurePoisson_H
#define pressurePoisson_H

#include "ppeSolver.H"
#include "dictionaryKeys.H"
#include "sphParticles.H"
#include "sphMaterialList.H"
#include "ppeRows.H"
#include "ppeTerm.H"
#include "solidPressureRows.H"
#include "PtrList.H"
#include "Enum.H"

namespace Foam
{

class neighbourList;

class pressurePoisson
{
public:

    //- A particle's surface state, as written with the cloud (its value
    //  is the written label)
    enum class surfaceType : label { interior = 0, freeSurface = 1, dryWall = 2 };

private:

    const dictionary& dict_;
    autoPtr<ppeSolver> solver_;
    scalar threshold_;
    bool clampNegative_;
    scalar alpha_;
    bool dryWalls_;
    //- Tolerance of the solves that look for the dry walls
    scalar dryTolerance_;
    scalar surfaceOffset_;
    scalarField pSurface_;
    //- The optional terms, added in this order: the free surface's
    //  consistency (surfaceConsistency), the gradient's level term
    PtrList<ppeTerm> terms_;

    //- The role (unknown, known, inactive) and row of each particle
    ppeRows row_;
    labelList freeSurface_;
    scalarField divR_;
    scalarField pGuess_;
    //- Walls and solids with their own equation of state
    boolList boundary_;
    //- Particles the pressure correction moves
    boolList pushed_;
    //- Are solids' rows unknowns of the equation (no own pressure)?
    bool solidRows_;
    //- Their rows, consistent with the step's correction
    solidPressureRows solidRowsOp_;
    //- The water's pressure at boundary solid particles
    scalarField pBoundary_;
    boolList wasDry_;
    scalarField rhoStar_;
    ppeMatrix A_;
    //- Entry in A_ of each neighbour pair (-1: none)
    labelList slot_;
    scalarField b_;
    scalarField x_;
    //- A re-solve in the numbering of the step's first pass (solveAgain)
    ppeRows row0_;
    scalarField diag0_;
    ppeMatrix Ae_;
    scalarField be_;
    scalarField xe_;
    ppeSolverPerformance perf_;
    scalar assemblyTime_;
    scalar solveTime_;
    //- Density of the pushed neighbours (the fluid) of each particle
    scalarField rhoPushed_;
    scalar lastSolveTime_;
    //- Extra solves after walls were found dry, over the run
    label nResolves_;
    //- Solves so far (for the periodic symmetry check)
    label nSolves_;

    //- The system under assembly as the terms see it (references to
    //  the members above: the rows, pushed and boundary particles, known
    //  pressures, matrix; its dry, pLast and rowScale are the ones used
    //  here too)
    ppeAssembly sys_;

    //- Pressure of the free-surface particles (pSurface_): zero at
    //  freeSurfaceOffset dx beyond them along the outward normal
    void setSurfacePressure
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const scalarField& pOld
    );

    //- Classify the particles: boundary (walls, solids with their own
    //  pressure) and pushed ones, divergence of position, intermediate
    //  density (eq. 30), free surface, the role of each in the equation
    void classify
    (
        const sphParticles& particles,
        const sphMaterialList& materials,
        const neighbourList& nbrs,
        const vectorField& U,
        const scalar dt
    );

    //- Boundary particles: unknown next to a pushed particle (known if a
    //  wall dry at the last step that water does not compress), else
    //  inactive
    void classifyBoundaryRows
    (
        const sphParticles& particles,
        const neighbourList& nbrs
    );

    //- With dry walls (air): water whose support they cut becomes free
    //  surface too
    void markAirSurface
    (
        const sphParticles& particles,
        const neighbourList& nbrs
    );

    //- Number the unknowns, assemble the operator and its terms and the
    //  source (eq. 30) with its initial guess for the given pass
    void assembleSystem
    (
        const sphParticles& particles,
        const sphMaterialList& materials,
        const neighbourList& nbrs,
        const scalarField& p,
        const scalar dt,
        const label pass
    );

    //- Stop if a symmetric solver gets an unsymmetric matrix (checked on
    //  the first solve and every 500th)
    void checkSymmetric();

    //- Solve the system of this pass to tol (a dry-wall pass keeps the
    //  first pass's preconditioner where the solver can)
    void solvePass
    (
        const sphParticles& particles,
        const label pass,
        const scalar tol
    );

    //- Walls that came out in suction become dry (known, p = 0); keeps
    //  the solution as the next pass's guess; returns how many
    label findDryWalls(const sphParticles& particles);

    //- The pressure of every particle from the solution (the water's
    //  pressure on boundary solids to pBoundary_)
    void setPressure(const sphParticles& particles, scalarField& p);

    //- Solve the re-assembled system of a dry-wall pass in the unknowns
    //  of the step's first pass, the particles known since (dry walls,
    //  new free surface) as rows d p = d p_known (d the first pass's
    //  diagonal), so that the solver keeps the first pass's
    //  preconditioner: the same solution, without a new AMG set-up
    void solveAgain(const sphParticles& particles, const scalar tol);

public:

    //- levelTerm: the pressure gradient's term (null for none)
    pressurePoisson
    (
        const dictionary& dict,
        const label nDim,
        autoPtr<ppeTerm> levelTerm
    );

    pressurePoisson(const pressurePoisson&) = delete;
    void operator=(const pressurePoisson&) = delete;

    const ppeSolver& solver() const { return solver_(); }

    //- The keys it, its solver and its terms read from the pressure
    //  dictionary
    wordList keys() const
    {
        return joinKeys
        (
            solver_->keys(),
            {
                "freeSurfaceThreshold", "clampNegative", "densityCorrection",
                "dryWalls", "dryWallTolerance", "freeSurfaceOffset",
                "surfaceConsistency", "levelTerm", "levelWeight"
            }
        );
    }

    //- Classify, assemble and solve; p is updated for every particle
    const ppeSolverPerformance& solve
    (
        const sphParticles& particles,
        const sphMaterialList& materials,
        const neighbourList& nbrs,
        const vectorField& Ustar,
        const scalar dt,
        scalarField& p
    );

    //- Half the Laplacian weight of eq. 32 for the pair (a, b) of one
    //  moving end, F_ab = -m_a m_b/(rho_a rho_b) (r_ab . grad W_ab)/
    //  (r_ab^2 + eta^2): the pair weight V_a V_b matches the pressure
    //  gradient's (p_a + p_b)/(rho_a rho_b) across a density jump too;
    //  eq. 32's 4 m_a m_b/(rho_a + rho_b)^2 is the same for equal densities
    //  but couples water to a solid of rho 7800 only 0.40 times as strongly
    //  as the gradient then pushes (the water beside a submerged bar blew
    //  up within 0.007 s)
    static scalar pairWeight
    (
        const scalar ma, const scalar mb,
        const scalar rhoa, const scalar rhob,
        const vector& rab, const vector& gradW, const scalar eta2
    )
    {
        return -ma*mb/(rhoa*rhob)*(rab & gradW)/(magSqr(rab) + eta2);
    }

    //- Assemble the rows of eq. 32 (scaled by m_a):
    //      m_a sum_b F_ab (lambda_a p_a - p_b) = b_a
    //  row: an unknown's number, or a known value pKnown[i] (moved to b;
    //  zero if pKnown is empty), or left out of its neighbours' rows.
    //  pushed: the particles the correction moves (default: those that
    //  move at all), which set n_ab.  slot (if given): the entry of each
    //  pair of the neighbour list in A, -1 if none
    static void assemble
    (
        const sphParticles& particles,
        const scalarList& lambda,
        const neighbourList& nbrs,
        const ppeRows& row,
        const scalarField& pKnown,
        ppeMatrix& A,
        scalarField& b,
        const boolList& pushed = boolList::null(),
        labelList* slot = nullptr
    );

    //- Is particle i a wall found dry (in suction, so at the air's p = 0)
    //  in the last solve?
    bool dry(const sphParticles&, const label i) const
    {
        return sys_.dry(i);
    }

    //- Is particle i a boundary (wall, or solid with its own equation of
    //  state) in the last solve?
    bool boundary(const label i) const
    {
        return i < boundary_.size() && boundary_[i];
    }

    //- The water's pressure on boundary solid particles (0 elsewhere)
    const scalarField& boundaryPressure() const { return pBoundary_; }

    //- Surface state of the last solve, as written with the cloud (the
    //  labels of surfaceType)
    labelList surfaceState(const sphParticles& particles) const;

    //- Restore the dry walls of a written surface state (at a restart)
    void restoreDry(const labelList& surfaceState);

    //- 1 for free-surface particles of the last solve
    const labelList& freeSurface() const { return freeSurface_; }

    //- Divergence of position of the last solve
    const scalarField& divR() const { return divR_; }

    //- Intermediate density of the last solve (eq. 30)
    const scalarField& rhoStar() const { return rhoStar_; }

    label nUnknowns() const { return A_.n(); }

    //- Accumulated wall-clock seconds in classification + assembly, solve
    scalar assemblyTime() const { return assemblyTime_; }
    scalar solveTime() const { return solveTime_; }

    //- Wall-clock seconds in the solver in the last step (all passes)
    scalar lastSolveTime() const { return lastSolveTime_; }

    //- Extra solves after walls were found dry, over the run
    label nResolves() const { return nResolves_; }
};

} // End namespace Foam

#endif
