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
    Foam::ppeSolvers::hypre

Description
    The pressure system A p = b solved with hypre (LLNL): a Krylov method
    (PCG, GMRES, BiCGSTAB) preconditioned by BoomerAMG algebraic multigrid,
    or BoomerAMG on its own.  The default pressure solver, with method
    BiCGSTAB, because the matrix with pressurePoisson's default levelTerm
    full is unsymmetric.  Methods:
      - PCG       conjugate gradients; needs a symmetric positive definite
                  matrix (and a symmetric preconditioner: the default
                  smoother l1GaussSeidel is forward going down and backward
                  going up, a symmetric V-cycle);
      - GMRES     restarted GMRES (kDim), right preconditioned: any matrix;
      - BiCGSTAB  any matrix;
      - BoomerAMG multigrid cycles alone (no Krylov acceleration).
    Convergence is on the true relative residual |b - A x|/|b|, as for the
    other pressure solvers: a solve whose recursive residual drifted above
    the tolerance is continued from where it stopped.

    The whole matrix is on one process, on MPI_COMM_SELF (the system is
    serial); MPI is initialised here when nobody did, and finalised at exit
    only in that case.  With reuseSetup N > 0 the AMG hierarchy is kept for
    up to N further solves while the number of unknowns is unchanged (not
    for BoomerAMG alone); a reused set-up gets at most three times the
    iterations of the last fresh one (at least 20), else the solve is set
    up afresh and repeated.  The same holds for one solve after
    keepPreconditionerOnce (pressurePoisson's dry-wall re-solve).

Usage
    In constant/sphProperties, with the defaults:
    \verbatim
    pressure
    {
        solver          hypre;
        method          BiCGSTAB;   // PCG, GMRES, BoomerAMG
        preconditioner  BoomerAMG;  // diagonal, none (Krylov methods)
        tolerance       1e-6;
        maxIter         2000;
        kDim            30;         // GMRES restart length
        reuseSetup      0;          // keep the AMG set-up for N more solves
        amg
        {
            coarsening      HMIS;   // CLJP, RugeStueben, Falgout, PMIS
            relaxation      l1GaussSeidel;  // hybridGaussSeidel,
                                    // hybridSymmetricGaussSeidel, l1Jacobi,
                                    // Chebyshev
            interpolation   extendedI;  // classical, direct, multipass,
                                    // standard, extended
            strongThreshold 0.25;
            cycles          1;      // cycles per preconditioner application
            cycleType       V;      // W
            aggressiveLevels 1;     // levels of aggressive coarsening
            maxElements     4;      // interpolation entries per row
            maxLevels       25;
            printLevel      0;      // hypre's own statistics (1..3)
        }
    }
    \endverbatim

    \table
        Property       | Description                     | Required | Default
        solver         | Type name: hypre                | no       | hypre
        method         | PCG, GMRES, BiCGSTAB, BoomerAMG | no       | BiCGSTAB
        preconditioner | BoomerAMG, diagonal, none       | no       | BoomerAMG
        kDim           | GMRES restart length, >= 1      | no       | 30
        reuseSetup     | solves reusing the AMG set-up   | no       | 0
        amg            | BoomerAMG settings (below)      | no       | {}
    \endtable
    with tolerance and maxIter of ppeSolver; preconditioner and reuseSetup
    are ignored with method BoomerAMG.  In amg:
    \table
        Property         | Description               | Required | Default
        coarsening       | coarsening algorithm      | no       | HMIS
        relaxation       | smoother                  | no       | l1GaussSeidel
        interpolation    | interpolation operator    | no       | extendedI
        strongThreshold  | strong threshold, (0, 1)  | no       | 0.25
        cycles           | cycles per use, >= 1      | no       | 1
        cycleType        | V or W                    | no       | V
        aggressiveLevels | aggressive levels, >= 0   | no       | 1
        maxElements      | P entries per row, 0: all | no       | 4
        maxLevels        | multigrid levels, >= 2    | no       | 25
        printLevel       | hypre's statistics, 0..3  | no       | 0
    \endtable

    References:
    \verbatim
        Falgout, R. D., Yang, U. M. (2002). hypre: a library of high
            performance preconditioners. In: Computational Science - ICCS
            2002, Lecture Notes in Computer Science 2331, 632-641.
    \endverbatim

    Measurements behind the defaults: doc/developer/classNotes/hypre.md.

See also
    Foam::ppeSolver
    Foam::pressurePoisson

SourceFiles
    hypre.C

\*---------------------------------------------------------------------------*/

#ifndef ppeSolvers_hypre_H
#define ppeSolvers_hypre_H

#include "ppeSolver.H"
#include "dictionaryKeys.H"
#include "Enum.H"
#include <memory>

namespace Foam
{
namespace ppeSolvers
{

class hypre
:
    public ppeSolver
{
public:

    enum methodType { M_PCG, M_GMRES, M_BiCGSTAB, M_BoomerAMG };
    enum preconditionerType { P_BoomerAMG, P_diagonal, P_none };
    enum coarseningType
    {
        C_CLJP = 0, C_RugeStueben = 3, C_Falgout = 6, C_PMIS = 8, C_HMIS = 10
    };
    enum relaxationType
    {
        R_hybridGaussSeidel = 3,
        R_hybridSymmetricGaussSeidel = 6,
        R_l1GaussSeidel = 13,
        R_Chebyshev = 16,
        R_l1Jacobi = 18
    };
    enum interpolationType
    {
        I_classical = 0, I_direct = 3, I_multipass = 4, I_extendedI = 6,
        I_standard = 8, I_extended = 14
    };
    enum cycleKind { CY_V = 1, CY_W = 2 };

    static const Enum<methodType> methodNames;
    static const Enum<preconditionerType> preconditionerNames;
    static const Enum<coarseningType> coarseningNames;
    static const Enum<relaxationType> relaxationNames;
    static const Enum<interpolationType> interpolationNames;
    static const Enum<cycleKind> cycleNames;

    //- BoomerAMG settings
    struct amgControls
    {
        coarseningType coarsening;
        relaxationType relaxation;
        interpolationType interpolation;
        scalar strongThreshold;
        label cycles;
        cycleKind cycleType;
        label aggressiveLevels;
        label maxElements;
        label maxLevels;
        label printLevel;

        explicit amgControls(const dictionary& dict);
    };

private:

    methodType method_;
    preconditionerType preconditioner_;
    label kDim_;
    label reuseSetup_;
    amgControls amg_;

    //- The next solve keeps the AMG set-up (keepPreconditionerOnce)
    bool keepOnce_;

    //- hypre objects, kept between solves (defined in hypre.C)
    struct impl;
    std::unique_ptr<impl> impl_;

    //- Does the method use a BoomerAMG hierarchy?
    bool usesAMG() const
    {
        return method_ == M_BoomerAMG || preconditioner_ == P_BoomerAMG;
    }

    //- (Re)create the Krylov solver object with its settings.  hypre's
    //  GMRES and BiCGSTAB allocate their work vectors at the first set-up
    //  only, so a solve of another size needs a new object (measured: with
    //  the old one BiCGSTAB made no progress in 2,000 iterations on the dam
    //  break's second pass, whose walls had dried)
    void makeKrylov();

    //- Set up the method (and the AMG hierarchy) for the loaded matrix of
    //  n unknowns
    void setUp(const label n);

    //- Iterate from x for at most budget iterations, going on while the
    //  true residual is above the tolerance; counts into perf
    void iterate
    (
        const ppeMatrix& A,
        const scalarField& b,
        scalarField& x,
        const label budget,
        ppeSolverPerformance& perf
    );
    void destroyKrylov();

public:

    TypeName("hypre");

    explicit hypre(const dictionary& dict);

    virtual ~hypre();

    //- PCG needs a symmetric matrix; GMRES and BiCGSTAB do not; BoomerAMG
    //  alone converges on the nonsymmetric M-matrices of this problem too
    virtual bool needsSymmetric() const { return method_ == M_PCG; }

    virtual wordList keys() const
    {
        return joinKeys
        (
            ppeSolver::keys(),
            {"method", "preconditioner", "kDim", "reuseSetup", "amg"}
        );
    }

    //- A Krylov method with BoomerAMG: the hierarchy of the last set-up
    //  preconditions the next matrix (its finest level's smoothing sees
    //  the new matrix); BoomerAMG alone must see the current matrix
    virtual bool keepsPreconditioner() const
    {
        return method_ != M_BoomerAMG && preconditioner_ == P_BoomerAMG;
    }

    virtual void keepPreconditionerOnce() { keepOnce_ = true; }

    virtual ppeSolverPerformance solve
    (
        const ppeMatrix& A,
        const scalarField& b,
        scalarField& x
    );

    //- Number of AMG set-ups done so far
    label nSetups() const;
};

} // End namespace ppeSolvers
} // End namespace Foam

#endif
