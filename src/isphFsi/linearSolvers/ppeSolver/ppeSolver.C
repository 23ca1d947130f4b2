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
#include "ppeSolver.H"
#include "dictionaryKeys.H"

namespace Foam
{
    defineTypeNameAndDebug(ppeSolver, 0);
    defineRunTimeSelectionTable(ppeSolver, dictionary);
}

Foam::ppeSolver::ppeSolver(const dictionary& dict)
:
    dict_(dict),
    tolerance_(dict.getOrDefault<scalar>("tolerance", 1e-6)),
    maxIter_(dict.getOrDefault<label>("maxIter", 2000))
{
    if (tolerance_ <= 0 || tolerance_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "Pressure solver tolerance must be in (0, 1), not "
            << tolerance_ << exit(FatalIOError);
    }
    if (maxIter_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Pressure solver maxIter must be at least 1"
            << exit(FatalIOError);
    }
}

Foam::ppeSolverPerformance Foam::ppeSolver::solveTo
(
    const ppeMatrix& A,
    const scalarField& b,
    scalarField& x,
    const scalar tol
)
{
    const scalar own = tolerance_;
    tolerance_ = tol;
    const ppeSolverPerformance perf = solve(A, b, x);
    tolerance_ = own;
    return perf;
}


Foam::autoPtr<Foam::ppeSolver> Foam::ppeSolver::New(const dictionary& dict)
{
    // hypre (BiCGSTAB + BoomerAMG) by default: on the 2D dam break it
    // takes 5-9 iterations per step at 7k-337k particles where CG takes
    // 156-1842, and from 24k on the least CPU time per step of all
    // (README, Performance); it solves the unsymmetric matrix of
    // levelTerm full (the default).  CG, BiCGSTAB and relaxedJacobi
    // stay selectable
    const word solverType(dict.getOrDefault<word>("solver", "hypre"));

    Info<< "Selecting pressure solver " << solverType << endl;

    return selectFrom<ppeSolver>(dict, solverType, "solver", dict);
}

Foam::scalar Foam::ppeSolver::residual
(
    const ppeMatrix& A,
    const scalarField& b,
    const scalarField& x
)
{
    scalar r2 = 0, b2 = 0;
    const label n = A.n();
    #pragma omp parallel for reduction(+:r2, b2) schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar Ax = 0;
        for (label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k)
        {
            Ax += A.val[k]*x[A.col[k]];
        }
        r2 += sqr(b[i] - Ax);
        b2 += sqr(b[i]);
    }
    if (b2 == 0) return (r2 == 0 ? 0 : 1);
    return Foam::sqrt(r2/b2);
}
