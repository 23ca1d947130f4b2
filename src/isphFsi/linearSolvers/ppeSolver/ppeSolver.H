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
    Foam::ppeSolver

Description
    Abstract base of linear solvers for the assembled pressure Poisson
    equation (seed paper eqs. 31-32, assembled by pressurePoisson),

        A p = b,   converged when |b - A p| / |b| < tolerance,

    run-time selectable.  The matrix comes in compressed rows of Foam
    lists; solvers built on Eigen keep Eigen behind their own source files.
    hypre adds multigrid: BoomerAMG, alone or as the preconditioner of PCG,
    GMRES or BiCGSTAB.

Usage
    In the pressure sub-dictionary of constant/sphProperties, with the
    entries of the chosen solver:
    \verbatim
    pressure
    {
        solver          hypre;      // CG, BiCGSTAB, relaxedJacobi
        tolerance       1e-6;
        maxIter         2000;
    }
    \endverbatim

    \table
        Property  | Description                        | Required | Default
        solver    | hypre, CG, BiCGSTAB, relaxedJacobi | no       | hypre
        tolerance | on the relative residual, (0, 1)   | no       | 1e-6
        maxIter   | iterations per solve, >= 1         | no       | 2000
    \endtable

See also
    Foam::pressurePoisson
    Foam::ppeSolvers::hypre
    Foam::ppeSolvers::CG
    Foam::ppeSolvers::BiCGSTAB
    Foam::ppeSolvers::relaxedJacobi

SourceFiles
    ppeSolver.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolver_H
#define ppeSolver_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "scalarField.H"
#include "labelList.H"

namespace Foam
{

//- A square sparse matrix in compressed rows (0-based)
struct ppeMatrix
{
    labelList rowStart;
    DynamicList<label> col;
    DynamicList<scalar> val;
    label n() const { return rowStart.size() - 1; }

    //- Index of entry (r, c) in a row sorted by column (c must be there)
    label find(const label r, const label c) const
    {
        label lo = rowStart[r], hi = rowStart[r + 1] - 1;
        while (lo < hi)
        {
            const label mid = (lo + hi)/2;
            if (col[mid] < c) lo = mid + 1; else hi = mid;
        }
        return lo;
    }

    //- max |a_ij - a_ji| / max |a_ij| (0: symmetric); O(nnz x row length)
    scalar asymmetry() const
    {
        scalar d = 0, big = 0;
        for (label r = 0; r < n(); ++r)
        {
            for (label q = rowStart[r]; q < rowStart[r + 1]; ++q)
            {
                const label c = col[q];
                big = max(big, mag(val[q]));
                scalar t = 0;
                for (label s = rowStart[c]; s < rowStart[c + 1]; ++s)
                {
                    if (col[s] == r) { t = val[s]; break; }
                }
                d = max(d, mag(val[q] - t));
            }
        }
        return big > 0 ? d/big : 0;
    }
};

//- What a solve did
struct ppeSolverPerformance
{
    label nIterations = 0;
    scalar initialResidual = 0;
    scalar finalResidual = 0;
    bool converged = false;
};

class ppeSolver
{
protected:

    const dictionary dict_;
    scalar tolerance_;
    label maxIter_;

    //- Relative residual |b - A x| / |b| (1 if |b| = 0 and x != 0)
    static scalar residual
    (
        const ppeMatrix& A, const scalarField& b, const scalarField& x
    );

public:

    TypeName("ppeSolver");

    declareRunTimeSelectionTable
    (
        autoPtr,
        ppeSolver,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit ppeSolver(const dictionary& dict);

    ppeSolver(const ppeSolver&) = delete;
    void operator=(const ppeSolver&) = delete;

    static autoPtr<ppeSolver> New(const dictionary& dict);

    virtual ~ppeSolver() = default;

    scalar tolerance() const { return tolerance_; }
    label maxIter() const { return maxIter_; }

    //- Is the matrix required to be symmetric?
    virtual bool needsSymmetric() const = 0;

    //- The keys it reads from the pressure dictionary (the type adds its
    //  own)
    virtual wordList keys() const
    {
        return wordList({"solver", "tolerance", "maxIter"});
    }

    //- Would the solver gain by keeping its preconditioner for a next
    //  matrix with the same unknowns and a few rows changed?
    virtual bool keepsPreconditioner() const { return false; }

    //- The next solve's matrix has the unknowns of the last one and
    //  differs in a few rows: keep the preconditioner for it
    virtual void keepPreconditionerOnce() {}

    //- Solve A x = b from the initial guess in x
    virtual ppeSolverPerformance solve
    (
        const ppeMatrix& A,
        const scalarField& b,
        scalarField& x
    ) = 0;

    //- Solve to the relative tolerance tol instead of the dictionary's
    ppeSolverPerformance solveTo
    (
        const ppeMatrix& A,
        const scalarField& b,
        scalarField& x,
        const scalar tol
    );
};

} // End namespace Foam

#endif
