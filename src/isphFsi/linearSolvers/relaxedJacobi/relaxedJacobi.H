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
    Foam::ppeSolvers::relaxedJacobi

Description
    The seed paper's pressure iteration (eq. 32): repeated Jacobi sweeps

        p_a <- (b_a - sum_{b != a} A_ab p_b) / A_aa

    where the diagonal A_aa already carries the relaxation weight lambda of
    the material's rows; an optional extra under-relaxation omega blends
    the update,

        p_a <- (1 - omega) p_a + omega p_a(Jacobi).

    Kept for comparison with the Krylov solvers; it converges slowly
    (iterations grow like N).

Usage
    \verbatim
    pressure
    {
        solver          relaxedJacobi;
        omega           1;
        checkInterval   10;
    }
    \endverbatim

    \table
        Property      | Description                    | Required | Default
        solver        | Type name: relaxedJacobi       | yes      |
        omega         | under-relaxation, in (0, 1]    | no       | 1
        checkInterval | sweeps between residual checks | no       | 10
    \endtable
    with tolerance and maxIter of ppeSolver.

See also
    Foam::ppeSolver

SourceFiles
    relaxedJacobi.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_relaxedJacobi_H
#define ppeSolvers_relaxedJacobi_H

#include "ppeSolver.H"
#include "dictionaryKeys.H"

namespace Foam
{
namespace ppeSolvers
{

class relaxedJacobi
:
    public ppeSolver
{
    scalar omega_;
    label checkInterval_;
    scalarField xNew_;

public:

    TypeName("relaxedJacobi");

    explicit relaxedJacobi(const dictionary& dict);

    virtual ~relaxedJacobi() = default;

    virtual bool needsSymmetric() const { return false; }

    virtual wordList keys() const
    {
        return joinKeys(ppeSolver::keys(), {"omega", "checkInterval"});
    }

    virtual ppeSolverPerformance solve
    (
        const ppeMatrix& A,
        const scalarField& b,
        scalarField& x
    );
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif
