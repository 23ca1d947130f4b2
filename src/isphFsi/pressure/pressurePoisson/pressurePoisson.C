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
\*---------------------------------------------------------------------------*/
#include "pressurePoisson.H"
#include "surfaceConsistency.H"
#include "neighbourList.H"
#include "sphKernel.H"
#include "kernelCorrection.H"
#include <chrono>
#include <vector>

namespace
{
    //- Insertion sort of row r of A by column (rows are short), with the
    //  pair each entry came from
    void sortRow(Foam::ppeMatrix& A, const Foam::label r, std::vector<Foam::label>& from)
    {
        using Foam::label;
        const label start = A.rowStart[r];
        for (label a = start + 1; a < A.rowStart[r + 1]; ++a)
        {
            const label c = A.col[a];
            const Foam::scalar v = A.val[a];
            const label f = from[a - start];
            label q = a - 1;
            while (q >= start && A.col[q] > c)
            {
                A.col[q + 1] = A.col[q];
                A.val[q + 1] = A.val[q];
                from[q + 1 - start] = from[q - start];
                --q;
            }
            A.col[q + 1] = c;
            A.val[q + 1] = v;
            from[q + 1 - start] = f;
        }
    }
}

Foam::pressurePoisson::pressurePoisson
(
    const dictionary& dict,
    const label nDim,
    autoPtr<ppeTerm> levelTerm
)
:
    dict_(dict),
    solver_(ppeSolver::New(dict)),
    threshold_
    (
        dict.getOrDefault<scalar>
        (
            "freeSurfaceThreshold", nDim == 3 ? 2.4 : (nDim == 2 ? 1.5 : 0.75)
        )
    ),
    clampNegative_(dict.getOrDefault<bool>("clampNegative", true)),
    alpha_(dict.getOrDefault<scalar>("densityCorrection", 0)),
    dryWalls_(dict.getOrDefault<bool>("dryWalls", true)),
    dryTolerance_
    (
        dict.getOrDefault<scalar>
        (
            "dryWallTolerance", max(scalar(1e-3), solver_->tolerance())
        )
    ),
    surfaceOffset_(dict.getOrDefault<scalar>("freeSurfaceOffset", 0)),
    terms_(),
    solidRows_(false),
    assemblyTime_(0),
    solveTime_(0),
    lastSolveTime_(0),
    nResolves_(0),
    nSolves_(0),
    sys_
    {
        row_, pushed_, boundary_, rhoPushed_, pSurface_, pBoundary_, slot_,
        A_, b_
    }
{
    autoPtr<ppeTerm> consistency(ppeTerms::surfaceConsistency::New(dict));
    const bool hasConsistency = consistency.valid();
    const bool hasLevel = levelTerm.valid();
    if (hasConsistency) terms_.append(consistency.ptr());
    if (hasLevel) terms_.append(levelTerm.ptr());
    forAll(terms_, t) { terms_[t].checkSolver(solver_(), dict); }
    if (dryTolerance_ < solver_->tolerance() || dryTolerance_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "dryWallTolerance must be in [tolerance, 1), tolerance = "
            << solver_->tolerance() << " (it is that of the solves that look"
            << " for walls in suction), not " << dryTolerance_
            << exit(FatalIOError);
    }
    if (surfaceOffset_ < 0 || surfaceOffset_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "freeSurfaceOffset must be in [0, 1] (a share of the particle"
            << " spacing), not " << surfaceOffset_ << exit(FatalIOError);
    }
    Info<< "Pressure Poisson equation: freeSurfaceThreshold " << threshold_
        << ", clampNegative " << (clampNegative_ ? "on" : "off")
        << ", dryWalls " << (dryWalls_ ? "on" : "off");
    if (dryWalls_) Info<< " (dryWallTolerance " << dryTolerance_ << ")";
    Info
        << ", densityCorrection " << alpha_
        << ", ";
    if (hasConsistency) terms_[0].describe(Info);
    else Info<< "surfaceConsistency none";
    Info<< ", freeSurfaceOffset " << surfaceOffset_ << ", ";
    if (hasLevel) terms_.last().describe(Info);
    else Info<< "levelTerm none";
    Info<< endl;
}

void Foam::pressurePoisson::classify
(
    const sphParticles& particles,
    const sphMaterialList& materials,
    const neighbourList& nbrs,
    const vectorField& U,
    const scalar dt
)
{
    const label n = particles.size();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    const scalar W0 = nbrs.kernel().W(0);
    // The kernel sum a lattice gives (at hByDx 1.3 in 2D: cubic spline
    // 0.99995, Wendland C2 1.0105): compression is measured against it,
    // or the density correction would push on water at rest (Wendland)
    // or wait for a compression the lattice's own deficit hides
    const scalar sigma0 =
        alpha_ > 0 ? nbrs.kernel().latticeSum(particles.dx()) : 1;

    divR_.setSize(n);
    rhoStar_.setSize(n);
    rhoPushed_.setSize(n);
    freeSurface_.setSize(n);
    row_.setSize(n);

    // Boundary particles (walls, and solids with their own equation of
    // state) take part as the water's moving boundary: the correction does
    // not push them.  The others are pushed unless fixed
    boundary_.setSize(n);
    pushed_.setSize(n);
    solidRows_ = false;
    for (label i = 0; i < n; ++i)
    {
        boundary_[i] =
            kind[i] == sphParticles::WALL || materials.ownPressure(particles, i);
        pushed_[i] = !boundary_[i] && particles.moves(i);
        solidRows_ = solidRows_ || (kind[i] == sphParticles::SOLID && !boundary_[i]);
    }

    // Divergence of position, intermediate density (eq. 30), free surface
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar divR = 0, drho = 0, rhoSum = m[i]*W0;
        scalar mW = 0, VW = 0;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            const vector& gW = nbrs.gradW(k);
            const scalar Vj = m[j]/rho[j];
            divR -= Vj*((x[i] - x[j]) & gW);
            // A boundary particle's row sees only the water's motion
            // relative to it, not the deformation of its own solid
            if (!boundary_[i] || pushed_[j])
            {
                drho += Vj*((U[i] - U[j]) & gW);
            }
            if (pushed_[j])
            {
                mW += m[j]*nbrs.W(k);
                VW += Vj*nbrs.W(k);
            }
            rhoSum += m[j]*nbrs.W(k);
        }
        divR_[i] = divR;
        rhoPushed_[i] = VW > 0 ? mW/VW : rho[i];
        // eq. 30, plus a share alpha of the compression found by kernel
        // summation (rho_sum > rho), which stops the drift of particles
        // towards each other that the velocity divergence cannot see
        rhoStar_[i] =
            rho[i]*(1 + dt*drho) + alpha_*max(rhoSum/sigma0 - rho[i], 0.0);
        // (a solid of pressureModel projection is marked, as the surface
        // state written with the cloud, but needs no condition: its rows
        // are the step's own equation of state, solidPressureRows)
        freeSurface_[i] = !boundary_[i] && divR < threshold_;
        row_.set
        (
            i,
            freeSurface_[i] && kind[i] != sphParticles::SOLID
          ? ppeRows::role::known : ppeRows::role::unknown
        );
    }

    classifyBoundaryRows(particles, nbrs);
}


void Foam::pressurePoisson::classifyBoundaryRows
(
    const sphParticles& particles,
    const neighbourList& nbrs
)
{
    const label n = particles.size();
    const scalarField& rho = particles.rho();

    // Boundary particles: unknown next to a pushed particle, else inactive
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (!boundary_[i]) continue;
        bool body = false;
        for (label k = nbrs.begin(i); k < nbrs.end(i) && !body; ++k)
        {
            body = pushed_[nbrs.nbr(k)];
        }
        // A wall dry at the last step starts dry unless water now presses
        // on it (compressed): that spares most re-solves below
        const bool wasDry = dryWalls_ && wasDry_.size() == n && wasDry_[i];
        row_.set
        (
            i,
            body
          ? ((wasDry && rhoStar_[i] <= rho[i])
              ? ppeRows::role::known : ppeRows::role::unknown)
          : ppeRows::role::inactive
        );
    }
}


void Foam::pressurePoisson::markAirSurface
(
    const sphParticles& particles,
    const neighbourList& nbrs
)
{
    const label n = particles.size();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();

    bool anyDry = false;
    for (label i = 0; i < n && !anyDry; ++i) anyDry = dry(particles, i);
    if (!anyDry) return;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        // (a solid's surface needs no condition: solidPressureRows)
        if
        (
            boundary_[i] || freeSurface_[i]
         || particles.kind()[i] == sphParticles::SOLID
        )
        {
            continue;
        }
        scalar divR = 0;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (dry(particles, j)) continue;
            divR -= m[j]/rho[j]*((x[i] - x[j]) & nbrs.gradW(k));
        }
        divR_[i] = divR;
        if (divR < threshold_)
        {
            freeSurface_[i] = 1;
            row_.set(i, ppeRows::role::known);
        }
    }
}


void Foam::pressurePoisson::assembleSystem
(
    const sphParticles& particles,
    const sphMaterialList& materials,
    const neighbourList& nbrs,
    const scalarField& p,
    const scalar dt,
    const label pass
)
{
    const label n = particles.size();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& mat = particles.material();
    const scalarList& rho0 = materials.rho0();
    const scalarList& bulk = materials.bulk();

    // Number the unknowns
    const label nRows = row_.number();

    if (surfaceOffset_ > 0) setSurfacePressure(particles, nbrs, p);
    assemble
    (
        particles, materials.lambda(), nbrs, row_, pSurface_, A_, b_,
        pushed_, &slot_
    );
    forAll(terms_, t) { terms_[t].add(particles, nbrs, p, sys_); }
    // The solids' rows: the step's own equation, replacing eq. 32's and
    // the terms' entries (slot_ is stale for the rest of this assembly)
    if (solidRows_)
    {
        solidRowsOp_.assemble(particles, materials.lambda(), nbrs, sys_);
    }

    x_.setSize(nRows);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (!row_.unknown(i)) continue;
        const label r = row_[i];
        const scalar r0 = rho0[mat[i]];
        // Row scale (rowScale): with m_a a solid of rho 7800 had its
        // source 7.8 times too strong against its operator, and came
        // out in suction under still water
        const scalar scale = sys_.rowScale(m, rho, i);
        b_[r] += scale*(rhoStar_[i] - r0)/(r0*dt*dt);
        x_[r] = pass ? pGuess_[i] : p[i];
        // A compressible material (a solid with bulk modulus K): the
        // implicit equation of state dp/dt = -K div u adds
        // m_a (p - p^n)/(K dt^2) to its row
        const scalar K = boundary_[i] ? 0 : bulk[mat[i]];
        if (K > 0)
        {
            const scalar c = m[i]/(K*dt*dt);
            A_.val[A_.find(r, r)] += c;
            b_[r] += c*p[i];
        }
    }
}


void Foam::pressurePoisson::checkSymmetric()
{
    // The symmetric solvers (CG, hypre PCG) rely on the matrix being
    // symmetric, which the assembly gives by construction (rows scaled
    // by m_a, solids with their own pressure as boundary rows): check
    // it on the first solve and every 500th, so that a change that
    // breaks it stops with a message instead of a silent wrong answer
    if (solver_->needsSymmetric() && nSolves_++ % 500 == 0)
    {
        const scalar asym = A_.asymmetry();
        if (asym > 1e-10)
        {
            FatalErrorInFunction
                << "The pressure matrix is not symmetric (max |a_ij -"
                << " a_ji| / max |a_ij| = " << asym << ") but solver "
                << solver_->type() << " needs a symmetric matrix: use"
                << " BiCGSTAB or hypre with method GMRES or BiCGSTAB"
                << exit(FatalError);
        }
    }
}


void Foam::pressurePoisson::solvePass
(
    const sphParticles& particles,
    const label pass,
    const scalar tol
)
{
    const bool keep = dryWalls_ && solver_->keepsPreconditioner();
    if (pass > 0 && keep)
    {
        solveAgain(particles, tol);
    }
    else
    {
        if (keep)
        {
            row0_ = row_;
            diag0_.setSize(A_.n());
            forAll(diag0_, r) { diag0_[r] = A_.val[A_.find(r, r)]; }
        }
        perf_ = solver_->solveTo(A_, b_, x_, tol);
    }
}


Foam::label Foam::pressurePoisson::findDryWalls(const sphParticles& particles)
{
    const label n = particles.size();
    label nDry = 0;
    pGuess_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        const bool u = row_.unknown(i);
        pGuess_[i] = u ? x_[row_[i]] : 0;
        if (boundary_[i] && u && x_[row_[i]] < 0)
        {
            row_.set(i, ppeRows::role::known);
            ++nDry;
        }
    }
    return nDry;
}


void Foam::pressurePoisson::setPressure
(
    const sphParticles& particles,
    scalarField& p
)
{
    const label n = particles.size();
    const labelList& kind = particles.kind();

    pBoundary_.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar pi =
            row_.unknown(i) ? x_[row_[i]]
          : (pSurface_.size() == n ? pSurface_[i] : 0);
        pBoundary_[i] = 0;
        if (boundary_[i] && kind[i] == sphParticles::SOLID)
        {
            // The water's pressure on the solid; its own p is its stress
            pBoundary_[i] = max(pi, 0.0);
            continue;
        }
        // Water and walls carry no tension (solids do)
        p[i] = clampNegative_ && kind[i] != sphParticles::SOLID ? max(pi, 0.0) : pi;
    }
}


const Foam::ppeSolverPerformance& Foam::pressurePoisson::solve
(
    const sphParticles& particles,
    const sphMaterialList& materials,
    const neighbourList& nbrs,
    const vectorField& U,
    const scalar dt,
    scalarField& p
)
{
    typedef std::chrono::steady_clock clock;
    clock::time_point t0 = clock::now();
    const label n = particles.size();

    classify(particles, materials, nbrs, U, dt);

    // Walls cannot pull on the water (unilateral contact): a wall row that
    // comes out in suction is dry, at the pressure of the air (p = 0) like
    // the free surface, and the system is solved again.  The dry set only
    // grows, so this ends.  At rest it is the wall above the waterline,
    // which the velocity divergence of eq. 30 otherwise puts in suction
    // (-100 to -400 Pa) so that it pulls the corner water up the wall.
    // Dry walls then count as air in the free-surface detection too.
    // Without the dry walls the support of the water next to them may be
    // cut, which makes that water free surface too
    markAirSurface(particles, nbrs);

    clock::time_point t1 = t0;
    label nIter = 0;
    lastSolveTime_ = 0;
    // The dry set is looked for with solves to dryWallTolerance; once it
    // is settled, its system is solved on to the tolerance
    bool loose = dryWalls_ && dryTolerance_ > solver_->tolerance();
    bool changed = true;
    for (label pass = 0; ; ++pass)
    {
        if (changed)
        {
            assembleSystem(particles, materials, nbrs, p, dt, pass);
        }
        t1 = clock::now();
        assemblyTime_ += std::chrono::duration<double>(t1 - t0).count();
        checkSymmetric();
        solvePass
        (
            particles, pass, loose ? dryTolerance_ : solver_->tolerance()
        );
        nIter += perf_.nIterations;
        t0 = clock::now();
        const scalar tSolve = std::chrono::duration<double>(t0 - t1).count();
        solveTime_ += tSolve;
        lastSolveTime_ += tSolve;
        if (!perf_.converged || !dryWalls_) break;

        if (findDryWalls(particles) == 0)
        {
            if (!loose) break;
            // Settled: the same system on to the tolerance, from here
            loose = false;
            changed = false;
            continue;
        }

        changed = true;
        ++nResolves_;
        markAirSurface(particles, nbrs);
    }
    perf_.nIterations = nIter;
    wasDry_.setSize(n);
    forAll(wasDry_, i) { wasDry_[i] = dry(particles, i); }

    setPressure(particles, p);

    return perf_;
}


void Foam::pressurePoisson::solveAgain
(
    const sphParticles& particles,
    const scalar tol
)
{
    const label n = particles.size();
    const bool known = pSurface_.size() == n;
    const label nRows = A_.n();
    const label nRows0 = diag0_.size();

    // Row of the first pass of each row now (the dry set and the free
    // surface only grow, so every unknown now was one then; both
    // numberings follow the particle order, so rows stay sorted)
    labelList old(nRows);
    for (label i = 0; i < n; ++i)
    {
        if (row_.unknown(i)) old[row_[i]] = row0_[i];
    }

    labelList len(nRows0, 1);
    for (label r = 0; r < nRows; ++r)
    {
        len[old[r]] = A_.rowStart[r + 1] - A_.rowStart[r];
    }
    Ae_.rowStart.setSize(nRows0 + 1);
    Ae_.rowStart[0] = 0;
    for (label r = 0; r < nRows0; ++r)
    {
        Ae_.rowStart[r + 1] = Ae_.rowStart[r] + len[r];
    }
    Ae_.col.setSize(Ae_.rowStart[nRows0]);
    Ae_.val.setSize(Ae_.rowStart[nRows0]);
    be_.setSize(nRows0);
    xe_.setSize(nRows0);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (!row0_.unknown(i)) continue;
        const label r0 = row0_[i];
        const label r = row_[i];
        label q = Ae_.rowStart[r0];
        if (!row_.unknown(i))
        {
            // Known since the first pass
            const scalar pk = known ? pSurface_[i] : 0;
            Ae_.col[q] = r0;
            Ae_.val[q] = diag0_[r0];
            be_[r0] = diag0_[r0]*pk;
            xe_[r0] = pk;
            continue;
        }
        for (label k = A_.rowStart[r]; k < A_.rowStart[r + 1]; ++k, ++q)
        {
            Ae_.col[q] = old[A_.col[k]];
            Ae_.val[q] = A_.val[k];
        }
        be_[r0] = b_[r];
        xe_[r0] = x_[r];
    }

    solver_->keepPreconditionerOnce();
    perf_ = solver_->solveTo(Ae_, be_, xe_, tol);
    for (label i = 0; i < n; ++i)
    {
        if (row_.unknown(i)) x_[row_[i]] = xe_[row0_[i]];
    }
}


void Foam::pressurePoisson::setSurfacePressure
(
    const sphParticles& particles,
    const neighbourList& nbrs,
    const scalarField& pOld
)
{
    const label n = particles.size();
    const label nDim = particles.nDim();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    const scalar delta = surfaceOffset_*particles.dx();
    pSurface_.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        pSurface_[i] = 0;
        if (!row_.known(i) || kind[i] != sphParticles::FLUID) continue;
        // Outward normal n = -grad C/|grad C| from the support (walls fill
        // it, air and dry walls do not), corrected gradient of the last
        // pressure
        vector gradC(Zero), gp(Zero);
        tensor M(Zero);
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (row_.inactive(j) || dry(particles, j)) continue;
            const scalar Vj = m[j]/rho[j];
            const vector& gW = nbrs.gradW(k);
            gradC += Vj*gW;
            gp += (Vj*(sys_.pLast(particles, pOld, j) - pOld[i]))*gW;
            M += Vj*(gW*(x[j] - x[i]));
        }
        const scalar g = mag(gradC);
        if (g < VSMALL) continue;
        // p = 0 at delta beyond the particle: p_a = delta n . (-grad p)
        pSurface_[i] =
            max(delta*((gradC/g) & (kernelCorrection(M, nDim) & gp)), 0.0);
    }
}


// About 105 lines: the row lengths, the fill and the slots share the row
// numbering and the pushed test; apart they would pass six arrays about
void Foam::pressurePoisson::assemble
(
    const sphParticles& particles,
    const scalarList& lambda,
    const neighbourList& nbrs,
    const ppeRows& row,
    const scalarField& pKnown,
    ppeMatrix& A,
    scalarField& b,
    const boolList& pushedList,
    labelList* slot
)
{
    const label n = particles.size();
    const vectorField& x = particles.x();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& mat = particles.material();
    const scalar eta2 = sqr(0.1*nbrs.kernel().h());
    const bool known = pKnown.size() == n;
    const bool given = pushedList.size() == n;
    auto pushed = [&](const label i)
    {
        return given ? bool(pushedList[i]) : particles.moves(i);
    };

    const label nRows = row.nRows();
    labelList particleOf(nRows);
    for (label i = 0; i < n; ++i)
    {
        if (row.unknown(i)) particleOf[row[i]] = i;
    }

    // Row lengths: the diagonal plus the unknown neighbours
    A.rowStart.setSize(nRows + 1);
    A.rowStart[0] = 0;
    labelList len(nRows);
    #pragma omp parallel for schedule(static)
    for (label r = 0; r < nRows; ++r)
    {
        const label i = particleOf[r];
        label c = 1;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (row.unknown(j) && (pushed(i) || pushed(j))) ++c;
        }
        len[r] = c;
    }
    for (label r = 0; r < nRows; ++r) A.rowStart[r+1] = A.rowStart[r] + len[r];
    A.col.setSize(A.rowStart[nRows]);
    A.val.setSize(A.rowStart[nRows]);
    b.setSize(nRows);

    // Fill, then sort each row by column (with the pair each entry came
    // from, for slot)
    if (slot)
    {
        slot->setSize(nbrs.nPairs());
        *slot = -1;
    }
    #pragma omp parallel
    {
    std::vector<label> from;
    #pragma omp for schedule(static)
    for (label r = 0; r < nRows; ++r)
    {
        const label i = particleOf[r];
        const label start = A.rowStart[r];
        label k0 = start + 1;
        from.resize(A.rowStart[r + 1] - start);
        scalar diag = 0, bKnown = 0;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k)
        {
            const label j = nbrs.nbr(k);
            if (row.inactive(j)) continue;
            // The operator is the divergence of the pressure correction,
            // to which each end of the pair that it moves adds half of the
            // weight of eq. 32: half for fluid-wall pairs, none wall-wall
            // (else hydrostatic pressure does not solve the wall rows)
            const label nMove = pushed(i) + pushed(j);
            if (nMove == 0) continue;
            const scalar F =
                nMove
               *pairWeight
                (
                    m[i], m[j], rho[i], rho[j], x[i] - x[j], nbrs.gradW(k),
                    eta2
                );
            diag += F;
            if (row.unknown(j))
            {
                A.col[k0] = row[j];
                A.val[k0] = -F;
                from[k0 - start] = k;
                ++k0;
            }
            else if (known)
            {
                bKnown += F*pKnown[j];
            }
        }
        A.col[start] = r;
        A.val[start] = lambda[mat[i]]*diag;
        b[r] = bKnown;

        from[0] = -1;
        sortRow(A, r, from);
        if (slot)
        {
            for (label q = start; q < A.rowStart[r + 1]; ++q)
            {
                if (from[q - start] >= 0) (*slot)[from[q - start]] = q;
            }
        }
    }
    }
}


Foam::labelList Foam::pressurePoisson::surfaceState
(
    const sphParticles& particles
) const
{
    labelList s(freeSurface_);
    if (s.size() != particles.size()) return labelList(particles.size(), 0);
    forAll(s, i)
    {
        if (dry(particles, i)) s[i] = label(surfaceType::dryWall);
    }
    return s;
}


void Foam::pressurePoisson::restoreDry(const labelList& surfaceState)
{
    wasDry_.setSize(surfaceState.size());
    forAll(surfaceState, i)
    {
        wasDry_[i] = (surfaceState[i] == label(surfaceType::dryWall));
    }
}
