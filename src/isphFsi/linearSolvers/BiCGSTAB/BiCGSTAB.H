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
    Foam::ppeSolvers::BiCGSTAB

Description
    Stabilised bi-conjugate gradients (van der Vorst 1992; Eigen's
    BiCGSTAB) for the pressure system A p = b, for matrices that need not
    be symmetric (pressurePoisson with levelTerm full or surfaceConsistency
    implicit).

Usage
    \verbatim
    pressure
    {
        solver          BiCGSTAB;
        preconditioner  diagonal;   // none, ILUT
        dropTolerance   1e-3;       // ILUT
        fillFactor      10;         // ILUT
    }
    \endverbatim

    \table
        Property       | Description            | Required | Default
        solver         | Type name: BiCGSTAB    | yes      |
        preconditioner | diagonal, none or ILUT | no       | diagonal
        dropTolerance  | ILUT's drop tolerance  | no       | 1e-3
        fillFactor     | ILUT's fill factor     | no       | 10
    \endtable
    with tolerance and maxIter of ppeSolver.

    References:
    \verbatim
        van der Vorst, H. A. (1992). Bi-CGSTAB: a fast and smoothly
            converging variant of Bi-CG for the solution of nonsymmetric
            linear systems. SIAM J. Sci. Stat. Comput., 13, 631-644.
    \endverbatim

See also
    Foam::ppeSolver
    Foam::ppeSolvers::hypre

SourceFiles
    BiCGSTAB.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_BiCGSTAB_H
#define ppeSolvers_BiCGSTAB_H

#include "ppeSolver.H"
#include "dictionaryKeys.H"
#include "Enum.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class BiCGSTAB
:
    public ppeSolver
{
public:

    enum preconditionerType { P_diagonal, P_none, P_ILUT };

    static const Enum<preconditionerType> preconditionerNames;

private:

    preconditionerType preconditioner_;

    //- Eigen objects, kept between solves (defined in BiCGSTAB.C)
    struct impl;
    std::unique_ptr<impl> impl_;

public:

    TypeName("BiCGSTAB");

    explicit BiCGSTAB(const dictionary& dict);

    virtual ~BiCGSTAB();

    virtual bool needsSymmetric() const { return false; }

    virtual wordList keys() const
    {
        return joinKeys(ppeSolver::keys(), {"preconditioner", "dropTolerance", "fillFactor"});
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
