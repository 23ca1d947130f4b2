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
#include "hypre.H"
#include "addToRunTimeSelectionTable.H"
#include "UPstream.H"

#include <mpi.h>
#include <HYPRE.h>
#include <HYPRE_utilities.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <fenv.h>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

namespace Foam
{
namespace ppeSolvers
{
    defineTypeNameAndDebug(hypre, 0);
    addToRunTimeSelectionTable(ppeSolver, hypre, dictionary);
}
}

const Foam::Enum<Foam::ppeSolvers::hypre::methodType>
Foam::ppeSolvers::hypre::methodNames
({
    { methodType::M_PCG, "PCG" },
    { methodType::M_GMRES, "GMRES" },
    { methodType::M_BiCGSTAB, "BiCGSTAB" },
    { methodType::M_BoomerAMG, "BoomerAMG" },
});

const Foam::Enum<Foam::ppeSolvers::hypre::preconditionerType>
Foam::ppeSolvers::hypre::preconditionerNames
({
    { preconditionerType::P_BoomerAMG, "BoomerAMG" },
    { preconditionerType::P_diagonal, "diagonal" },
    { preconditionerType::P_none, "none" },
});

const Foam::Enum<Foam::ppeSolvers::hypre::coarseningType>
Foam::ppeSolvers::hypre::coarseningNames
({
    { coarseningType::C_HMIS, "HMIS" },
    { coarseningType::C_PMIS, "PMIS" },
    { coarseningType::C_Falgout, "Falgout" },
    { coarseningType::C_RugeStueben, "RugeStueben" },
    { coarseningType::C_CLJP, "CLJP" },
});

const Foam::Enum<Foam::ppeSolvers::hypre::relaxationType>
Foam::ppeSolvers::hypre::relaxationNames
({
    { relaxationType::R_l1GaussSeidel, "l1GaussSeidel" },
    { relaxationType::R_hybridGaussSeidel, "hybridGaussSeidel" },
    {
        relaxationType::R_hybridSymmetricGaussSeidel,
        "hybridSymmetricGaussSeidel"
    },
    { relaxationType::R_l1Jacobi, "l1Jacobi" },
    { relaxationType::R_Chebyshev, "Chebyshev" },
});

const Foam::Enum<Foam::ppeSolvers::hypre::interpolationType>
Foam::ppeSolvers::hypre::interpolationNames
({
    { interpolationType::I_extendedI, "extendedI" },
    { interpolationType::I_classical, "classical" },
    { interpolationType::I_direct, "direct" },
    { interpolationType::I_multipass, "multipass" },
    { interpolationType::I_standard, "standard" },
    { interpolationType::I_extended, "extended" },
});

const Foam::Enum<Foam::ppeSolvers::hypre::cycleKind>
Foam::ppeSolvers::hypre::cycleNames
({
    { cycleKind::CY_V, "V" },
    { cycleKind::CY_W, "W" },
});


// * * * * * * * * * * * * * * MPI and hypre set-up  * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Did this library call MPI_Init itself (OpenFOAM could not)?
bool ourMpi = false;

//- Live hypre solvers: hypre is initialised with the first, finalised
//  with the last
label nLive = 0;

bool mpiFinalized()
{
    int flag = 0;
    MPI_Finalized(&flag);
    return flag;
}

//- At exit, if OpenFOAM did not finalise the MPI that we started
void finaliseMpiAtExit()
{
    if (ourMpi && !mpiFinalized()) MPI_Finalize();
}

//- MPI for hypre.  A serial run has not initialised it: OpenFOAM's
//  UPstream::initNull() does, marked as OpenFOAM's own, so that the
//  argList's exit finalises it as in a parallel run (MPI_Init here instead
//  makes that exit warn "Finalizing MPI, but was initialized elsewhere").
//  If the Pstream library is the dummy one, MPI is started here and
//  finalised at exit
void initialiseMpi()
{
    static bool done = false;
    if (done) return;
    done = true;

    if (mpiFinalized())
    {
        FatalErrorInFunction
            << "MPI is already finalised: hypre cannot be used"
            << Foam::exit(FatalError);
    }
    int flag = 0;
    MPI_Initialized(&flag);
    if (flag)
    {
        Info<< "hypre: one process on MPI_COMM_SELF" << endl;
        return;
    }
    UPstream::initNull();
    MPI_Initialized(&flag);
    if (!flag)
    {
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        ourMpi = true;
        std::atexit(finaliseMpiAtExit);
    }
    Info<< "hypre: MPI initialised for a serial run ("
        << (ourMpi ? "by hypre" : "UPstream::initNull")
        << "), one process on MPI_COMM_SELF" << endl;
}

//- Floating-point traps off while hypre (and the BLAS/LAPACK and MPI under
//  it) runs: OpenFOAM traps FE_DIVBYZERO/FE_INVALID/FE_OVERFLOW
//  (trapFpe), for which those libraries are not written
class fpeGuard
{
    int saved_;

public:

    fpeGuard()
    :
        saved_(fegetexcept())
    {
        fedisableexcept(FE_ALL_EXCEPT);
    }

    ~fpeGuard()
    {
        feclearexcept(FE_ALL_EXCEPT);
        if (saved_ != -1) feenableexcept(saved_);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Private Data  * * * * * * * * * * * * * * //

struct Foam::ppeSolvers::hypre::impl
{
    MPI_Comm comm = MPI_COMM_SELF;

    //- Matrix of the current solve
    HYPRE_IJMatrix A = nullptr;

    //- Matrix the preconditioner was set up with (may be A), kept alive
    //  while the set-up is reused
    HYPRE_IJMatrix Asetup = nullptr;

    HYPRE_IJVector b = nullptr;
    HYPRE_IJVector x = nullptr;
    HYPRE_Solver krylov = nullptr;
    HYPRE_Solver amg = nullptr;

    //- Size of the vectors, of the last set-up; solves since that set-up
    label n = -1;
    label nSetupSize = -1;
    label sinceSetup = 0;
    label nSetups = 0;

    //- Iterations of the last solve with a fresh set-up
    label freshIterations = 0;

    //- Sparsity pattern of A (for updating its values in place)
    labelList rowStart;
    labelList col;

    //- Buffers in hypre's integer types
    std::vector<HYPRE_Int> rowLen;
    std::vector<HYPRE_BigInt> rows;
    std::vector<HYPRE_BigInt> cols;

    void destroyMatrix(HYPRE_IJMatrix& M)
    {
        if (M) HYPRE_IJMatrixDestroy(M);
        M = nullptr;
    }

    ~impl()
    {
        // Left to the end of the process if MPI is gone (FatalError exit)
        if (mpiFinalized()) return;
        if (Asetup != A) destroyMatrix(Asetup);
        destroyMatrix(A);
        if (b) HYPRE_IJVectorDestroy(b);
        if (x) HYPRE_IJVectorDestroy(x);
    }

    HYPRE_ParCSRMatrix parA() const
    {
        void* p = nullptr;
        HYPRE_IJMatrixGetObject(A, &p);
        return static_cast<HYPRE_ParCSRMatrix>(p);
    }

    static HYPRE_ParVector par(HYPRE_IJVector v)
    {
        void* p = nullptr;
        HYPRE_IJVectorGetObject(v, &p);
        return static_cast<HYPRE_ParVector>(p);
    }

    void makeVector(HYPRE_IJVector& v, const label size)
    {
        if (v) HYPRE_IJVectorDestroy(v);
        HYPRE_IJVectorCreate(comm, 0, size - 1, &v);
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(v);
        HYPRE_IJVectorAssemble(v);
    }

    void setVector(HYPRE_IJVector v, const scalarField& f)
    {
        HYPRE_IJVectorInitialize(v);
        HYPRE_IJVectorSetValues(v, f.size(), rows.data(), f.cdata());
        HYPRE_IJVectorAssemble(v);
    }

    //- Load the matrix: values in place if the pattern is that of A and A
    //  is not pinned by a reused set-up, else a new IJ matrix
    void loadMatrix(const ppeMatrix& M, const bool willSetup)
    {
        const label nRows = M.n();
        const label nnz = M.rowStart[nRows];
        const bool samePattern =
            A && rowStart.size() == nRows + 1 && col.size() == nnz
         && std::equal(rowStart.begin(), rowStart.end(), M.rowStart.begin())
         && std::equal(col.begin(), col.end(), M.col.begin());

        rowLen.resize(nRows);
        for (label r = 0; r < nRows; ++r)
        {
            rowLen[r] = M.rowStart[r + 1] - M.rowStart[r];
        }
        cols.resize(nnz);
        for (label k = 0; k < nnz; ++k) cols[k] = M.col[k];

        if (samePattern && (willSetup || A != Asetup))
        {
            HYPRE_IJMatrixInitialize(A);
        }
        else
        {
            if (A != Asetup) destroyMatrix(A);
            A = nullptr;
            HYPRE_IJMatrixCreate(comm, 0, nRows - 1, 0, nRows - 1, &A);
            HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
            // All entries in the diagonal block of the one process
            std::vector<HYPRE_Int> offd(nRows, 0);
            HYPRE_IJMatrixSetDiagOffdSizes(A, rowLen.data(), offd.data());
            HYPRE_IJMatrixInitialize(A);
            rowStart = M.rowStart;
            col = M.col;
        }
        HYPRE_IJMatrixSetValues
        (
            A, nRows, rowLen.data(), rows.data(), cols.data(), M.val.cdata()
        );
        HYPRE_IJMatrixAssemble(A);
    }
};


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ppeSolvers::hypre::amgControls::amgControls(const dictionary& d)
:
    coarsening(coarseningNames.getOrDefault("coarsening", d, C_HMIS)),
    relaxation(relaxationNames.getOrDefault("relaxation", d, R_l1GaussSeidel)),
    interpolation
    (
        interpolationNames.getOrDefault("interpolation", d, I_extendedI)
    ),
    strongThreshold(d.getOrDefault<scalar>("strongThreshold", 0.25)),
    cycles(d.getOrDefault<label>("cycles", 1)),
    cycleType(cycleNames.getOrDefault("cycleType", d, CY_V)),
    aggressiveLevels(d.getOrDefault<label>("aggressiveLevels", 1)),
    maxElements(d.getOrDefault<label>("maxElements", 4)),
    maxLevels(d.getOrDefault<label>("maxLevels", 25)),
    printLevel(d.getOrDefault<label>("printLevel", 0))
{
    checkKeys
    (
        d,
        {
            "coarsening", "relaxation", "interpolation", "strongThreshold",
            "cycles", "cycleType", "aggressiveLevels", "maxElements",
            "maxLevels", "printLevel"
        },
        "hypre's amg settings"
    );
    if (strongThreshold <= 0 || strongThreshold >= 1)
    {
        FatalIOErrorInFunction(d)
            << "hypre amg strongThreshold must be in (0, 1), not "
            << strongThreshold << exit(FatalIOError);
    }
    if (cycles < 1 || aggressiveLevels < 0 || maxElements < 0 || maxLevels < 2)
    {
        FatalIOErrorInFunction(d)
            << "hypre amg: cycles >= 1, aggressiveLevels >= 0, "
            << "maxElements >= 0 (0: no limit) and maxLevels >= 2 required"
            << exit(FatalIOError);
    }
}


Foam::ppeSolvers::hypre::hypre(const dictionary& dict)
:
    ppeSolver(dict),
    method_(methodNames.getOrDefault("method", dict, M_BiCGSTAB)),
    preconditioner_
    (
        preconditionerNames.getOrDefault("preconditioner", dict, P_BoomerAMG)
    ),
    kDim_(dict.getOrDefault<label>("kDim", 30)),
    reuseSetup_(dict.getOrDefault<label>("reuseSetup", 0)),
    amg_(dict.subOrEmptyDict("amg")),
    keepOnce_(false),
    impl_(new impl)
{
    if (kDim_ < 1 || reuseSetup_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "hypre: kDim >= 1 and reuseSetup >= 0 required"
            << exit(FatalIOError);
    }
    if (method_ == M_BoomerAMG)
    {
        preconditioner_ = P_none;
        reuseSetup_ = 0;
    }

    initialiseMpi();
    fpeGuard guard;
    if (nLive++ == 0) HYPRE_Init();
    impl& I = *impl_;

    if (usesAMG())
    {
        HYPRE_BoomerAMGCreate(&I.amg);
        HYPRE_BoomerAMGSetCoarsenType(I.amg, amg_.coarsening);
        HYPRE_BoomerAMGSetCycleRelaxType(I.amg, amg_.relaxation, 1);
        // Backward sweeps going up: a symmetric cycle for PCG
        const label up =
            amg_.relaxation == R_hybridGaussSeidel ? 4
          : amg_.relaxation == R_l1GaussSeidel ? 14
          : amg_.relaxation;
        HYPRE_BoomerAMGSetCycleRelaxType(I.amg, up, 2);
        HYPRE_BoomerAMGSetCycleRelaxType(I.amg, 9, 3);
        HYPRE_BoomerAMGSetInterpType(I.amg, amg_.interpolation);
        HYPRE_BoomerAMGSetStrongThreshold(I.amg, amg_.strongThreshold);
        HYPRE_BoomerAMGSetCycleType(I.amg, amg_.cycleType);
        HYPRE_BoomerAMGSetAggNumLevels(I.amg, amg_.aggressiveLevels);
        HYPRE_BoomerAMGSetPMaxElmts(I.amg, amg_.maxElements);
        HYPRE_BoomerAMGSetMaxLevels(I.amg, amg_.maxLevels);
        HYPRE_BoomerAMGSetPrintLevel(I.amg, amg_.printLevel);
        if (method_ == M_BoomerAMG)
        {
            HYPRE_BoomerAMGSetTol(I.amg, tolerance_);
            HYPRE_BoomerAMGSetMaxIter(I.amg, maxIter_);
        }
        else
        {
            HYPRE_BoomerAMGSetTol(I.amg, 0);
            HYPRE_BoomerAMGSetMaxIter(I.amg, amg_.cycles);
        }
    }

    makeKrylov();

    Info<< "hypre: method " << methodNames[method_];
    if (method_ != M_BoomerAMG)
    {
        Info<< ", preconditioner " << preconditionerNames[preconditioner_];
    }
    if (method_ == M_GMRES) Info<< ", kDim " << kDim_;
    Info<< ", tolerance " << tolerance_ << ", maxIter " << maxIter_;
    if (preconditioner_ == P_BoomerAMG) Info<< ", reuseSetup " << reuseSetup_;
    Info<< nl;
    if (usesAMG())
    {
        Info<< "    amg { coarsening " << coarseningNames[amg_.coarsening]
            << "; relaxation " << relaxationNames[amg_.relaxation]
            << "; interpolation " << interpolationNames[amg_.interpolation]
            << "; strongThreshold " << amg_.strongThreshold
            << "; cycles " << amg_.cycles
            << "; cycleType " << cycleNames[amg_.cycleType]
            << "; aggressiveLevels " << amg_.aggressiveLevels
            << "; maxElements " << amg_.maxElements
            << "; maxLevels " << amg_.maxLevels << "; }" << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::ppeSolvers::hypre::~hypre()
{
    if (mpiFinalized()) return;
    fpeGuard guard;
    impl& I = *impl_;
    destroyKrylov();
    if (I.amg) HYPRE_BoomerAMGDestroy(I.amg);
    impl_.reset();
    if (--nLive == 0) HYPRE_Finalize();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ppeSolvers::hypre::destroyKrylov()
{
    impl& I = *impl_;
    if (!I.krylov) return;
    switch (method_)
    {
        case M_PCG: HYPRE_ParCSRPCGDestroy(I.krylov); break;
        case M_GMRES: HYPRE_ParCSRGMRESDestroy(I.krylov); break;
        case M_BiCGSTAB: HYPRE_ParCSRBiCGSTABDestroy(I.krylov); break;
        default: break;
    }
    I.krylov = nullptr;
}


void Foam::ppeSolvers::hypre::makeKrylov()
{
    destroyKrylov();
    impl& I = *impl_;
    HYPRE_PtrToParSolverFcn pSolve = nullptr, pSetup = nullptr;
    if (preconditioner_ == P_BoomerAMG)
    {
        pSolve = HYPRE_BoomerAMGSolve;
        pSetup = HYPRE_BoomerAMGSetup;
    }
    else if (preconditioner_ == P_diagonal)
    {
        pSolve = HYPRE_ParCSRDiagScale;
        pSetup = HYPRE_ParCSRDiagScaleSetup;
    }

    switch (method_)
    {
        case M_PCG:
            HYPRE_ParCSRPCGCreate(I.comm, &I.krylov);
            HYPRE_ParCSRPCGSetTwoNorm(I.krylov, 1);
            HYPRE_ParCSRPCGSetTol(I.krylov, tolerance_);
            if (pSolve)
            {
                HYPRE_ParCSRPCGSetPrecond(I.krylov, pSolve, pSetup, I.amg);
            }
            break;
        case M_GMRES:
            HYPRE_ParCSRGMRESCreate(I.comm, &I.krylov);
            HYPRE_ParCSRGMRESSetKDim(I.krylov, kDim_);
            HYPRE_ParCSRGMRESSetTol(I.krylov, tolerance_);
            if (pSolve)
            {
                HYPRE_ParCSRGMRESSetPrecond(I.krylov, pSolve, pSetup, I.amg);
            }
            break;
        case M_BiCGSTAB:
            HYPRE_ParCSRBiCGSTABCreate(I.comm, &I.krylov);
            HYPRE_ParCSRBiCGSTABSetTol(I.krylov, tolerance_);
            if (pSolve)
            {
                HYPRE_ParCSRBiCGSTABSetPrecond
                (
                    I.krylov, pSolve, pSetup, I.amg
                );
            }
            break;
        default:
            break;
    }
}


Foam::label Foam::ppeSolvers::hypre::nSetups() const
{
    return impl_->nSetups;
}


void Foam::ppeSolvers::hypre::setUp(const label n)
{
    impl& I = *impl_;
    HYPRE_ParCSRMatrix pA = I.parA();
    HYPRE_ParVector pb = impl::par(I.b);
    HYPRE_ParVector px = impl::par(I.x);

    if (I.Asetup != I.A) I.destroyMatrix(I.Asetup);
    I.Asetup = I.A;
    I.nSetupSize = n;
    I.sinceSetup = 0;
    if (usesAMG()) ++I.nSetups;
    switch (method_)
    {
        case M_PCG: HYPRE_ParCSRPCGSetup(I.krylov, pA, pb, px); break;
        case M_GMRES: HYPRE_ParCSRGMRESSetup(I.krylov, pA, pb, px); break;
        case M_BiCGSTAB:
            HYPRE_ParCSRBiCGSTABSetup(I.krylov, pA, pb, px);
            break;
        case M_BoomerAMG: HYPRE_BoomerAMGSetup(I.amg, pA, pb, px); break;
    }
}


void Foam::ppeSolvers::hypre::iterate
(
    const ppeMatrix& A,
    const scalarField& b,
    scalarField& x,
    const label budget,
    ppeSolverPerformance& perf
)
{
    // Solve, and go on from the result while the true residual is above
    // the tolerance (a Krylov method's recursive residual can drift below
    // it first) and iterations are left
    impl& I = *impl_;
    const label n = A.n();
    HYPRE_ParCSRMatrix pA = I.parA();
    HYPRE_ParVector pb = impl::par(I.b);
    HYPRE_ParVector px = impl::par(I.x);

    I.setVector(I.x, x);
    perf.finalResidual = perf.initialResidual;
    label used = 0;
    for (label round = 0; round < 10 && used < budget; ++round)
    {
        const label left = budget - used;
        HYPRE_Int it = 0;
        switch (method_)
        {
            case M_PCG:
                HYPRE_ParCSRPCGSetMaxIter(I.krylov, left);
                HYPRE_ParCSRPCGSolve(I.krylov, pA, pb, px);
                HYPRE_ParCSRPCGGetNumIterations(I.krylov, &it);
                break;
            case M_GMRES:
                HYPRE_ParCSRGMRESSetMaxIter(I.krylov, left);
                HYPRE_ParCSRGMRESSolve(I.krylov, pA, pb, px);
                HYPRE_ParCSRGMRESGetNumIterations(I.krylov, &it);
                break;
            case M_BiCGSTAB:
                HYPRE_ParCSRBiCGSTABSetMaxIter(I.krylov, left);
                HYPRE_ParCSRBiCGSTABSolve(I.krylov, pA, pb, px);
                HYPRE_ParCSRBiCGSTABGetNumIterations(I.krylov, &it);
                break;
            case M_BoomerAMG:
                HYPRE_BoomerAMGSetMaxIter(I.amg, left);
                HYPRE_BoomerAMGSolve(I.amg, pA, pb, px);
                HYPRE_BoomerAMGGetNumIterations(I.amg, &it);
                break;
        }
        // Not converged (or a breakdown) is reported through perf
        HYPRE_ClearAllErrors();
        perf.nIterations += it;
        used += it;

        scalarField xNew(n);
        HYPRE_IJVectorGetValues(I.x, n, I.rows.data(), xNew.data());
        const scalar res = residual(A, b, xNew);
        if (!(res < perf.finalResidual)) break;
        x.transfer(xNew);
        perf.finalResidual = res;
        if (res <= tolerance_) break;
        if (debug)
        {
            Info<< "hypre: true residual " << res << " above the "
                << "tolerance after " << perf.nIterations
                << " iterations: going on" << endl;
        }
    }
}


// One flow (about 110 lines): the early returns, the set-up or reuse
// decision, the solve and its retry with a fresh set-up belong together
Foam::ppeSolverPerformance Foam::ppeSolvers::hypre::solve
(
    const ppeMatrix& A,
    const scalarField& b,
    scalarField& x
)
{
    ppeSolverPerformance perf;
    const label n = A.n();
    // (asked for this solve only)
    const bool keep = keepOnce_ && keepsPreconditioner();
    keepOnce_ = false;
    if (n == 0)
    {
        perf.converged = true;
        return perf;
    }
    if (sum(sqr(b)) == 0)
    {
        x = 0;
        perf.converged = true;
        return perf;
    }
    perf.initialResidual = residual(A, b, x);
    perf.finalResidual = perf.initialResidual;
    if (perf.initialResidual <= tolerance_)
    {
        perf.converged = true;
        return perf;
    }

    fpeGuard guard;
    impl& I = *impl_;
    typedef std::chrono::steady_clock clock;
    const clock::time_point t0 = clock::now();
    clock::time_point t1 = t0, t2 = t0;

    if (n != I.n)
    {
        makeKrylov();
        I.rows.resize(n);
        for (label r = 0; r < n; ++r) I.rows[r] = r;
        I.makeVector(I.b, n);
        I.makeVector(I.x, n);
        I.n = n;
    }

    // The tolerance of this solve (ppeSolver::solveTo may change it)
    switch (method_)
    {
        case M_PCG: HYPRE_ParCSRPCGSetTol(I.krylov, tolerance_); break;
        case M_GMRES: HYPRE_ParCSRGMRESSetTol(I.krylov, tolerance_); break;
        case M_BiCGSTAB: HYPRE_ParCSRBiCGSTABSetTol(I.krylov, tolerance_); break;
        case M_BoomerAMG: HYPRE_BoomerAMGSetTol(I.amg, tolerance_); break;
    }

    // A new set-up unless the AMG hierarchy is reused for this solve
    // (reuseSetup, or asked for this one solve: keep)
    bool setup =
        preconditioner_ != P_BoomerAMG
     || n != I.nSetupSize
     || (I.sinceSetup >= reuseSetup_ && !keep);

    I.loadMatrix(A, setup);
    I.setVector(I.b, b);

    t1 = clock::now();

    const scalarField x0(x);
    if (setup)
    {
        setUp(n);
    }
    else
    {
        ++I.sinceSetup;
    }
    t2 = clock::now();
    // A reused set-up gets a few times the iterations of the last fresh
    // one: when the unknowns were renumbered (the free surface moved) the
    // old hierarchy can be a poor or indefinite preconditioner, and a
    // fresh set-up is cheaper than hundreds of iterations
    iterate
    (
        A, b, x,
        setup ? maxIter_ : min(maxIter_, max(label(20), 3*I.freshIterations)),
        perf
    );
    if (setup) I.freshIterations = perf.nIterations;
    if (debug)
    {
        const clock::time_point t3 = clock::now();
        Info<< "hypre: " << n << " unknowns, load "
            << std::chrono::duration<double>(t1 - t0).count() << " s, "
            << (setup ? "set-up " : "reused set-up ")
            << std::chrono::duration<double>(t2 - t1).count() << " s, "
            << perf.nIterations << " iterations "
            << std::chrono::duration<double>(t3 - t2).count() << " s" << endl;
    }

    // A reused set-up too far from the new matrix can make the
    // preconditioner indefinite (PCG breaks down): set up and solve again
    if (!setup && !(perf.finalResidual <= tolerance_))
    {
        if (debug)
        {
            Info<< "hypre: the reused AMG set-up did not converge (residual "
                << perf.finalResidual << " after " << perf.nIterations
                << " iterations): setting up again" << endl;
        }
        x = x0;
        setUp(n);
        const label before = perf.nIterations;
        iterate(A, b, x, maxIter_, perf);
        I.freshIterations = perf.nIterations - before;
    }

    perf.converged =
        std::isfinite(perf.finalResidual) && perf.finalResidual <= tolerance_;
    return perf;
}


// ************************************************************************* //
