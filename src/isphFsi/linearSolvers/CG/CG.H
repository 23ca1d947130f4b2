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
    Foam::ppeSolvers::CG

Description
    Conjugate gradients (Hestenes & Stiefel 1952; Eigen's
    ConjugateGradient) for the symmetric positive definite pressure system
    A p = b, using both triangles so that the matrix-vector product runs on
    all threads.  Refused where pressurePoisson makes the matrix
    unsymmetric (levelTerm full, the default with the symmetric gradient,
    or surfaceConsistency implicit).

Usage
    \verbatim
    pressure
    {
        solver          CG;
        preconditioner  diagonal;   // none, incompleteCholesky
        levelTerm       diagonal;   // or none: CG needs a symmetric matrix
    }
    \endverbatim

    \table
        Property       | Description                | Required | Default
        solver         | Type name: CG              | yes      |
        preconditioner | preconditioner (see above) | no       | diagonal
    \endtable
    with tolerance and maxIter of ppeSolver.

    References:
    \verbatim
        Hestenes, M. R., Stiefel, E. (1952). Methods of conjugate gradients
            for solving linear systems. J. Res. Natl. Bur. Stand., 49,
            409-436.
    \endverbatim

See also
    Foam::ppeSolver
    Foam::pressurePoisson

SourceFiles
    CG.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_CG_H
#define ppeSolvers_CG_H

#include "ppeSolver.H"
#include "dictionaryKeys.H"
#include "Enum.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class CG
:
    public ppeSolver
{
public:

    enum preconditionerType { P_diagonal, P_none, P_incompleteCholesky };

    static const Enum<preconditionerType> preconditionerNames;

private:

    preconditionerType preconditioner_;

    //- Eigen objects, kept between solves (defined in CG.C)
    struct impl;
    std::unique_ptr<impl> impl_;

public:

    TypeName("CG");

    explicit CG(const dictionary& dict);

    virtual ~CG();

    virtual bool needsSymmetric() const { return true; }

    virtual wordList keys() const
    {
        return joinKeys(ppeSolver::keys(), {"preconditioner"});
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
