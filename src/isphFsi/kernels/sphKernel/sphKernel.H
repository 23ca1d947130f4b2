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
    Foam::sphKernel

Description
    Abstract base of SPH smoothing kernels W(r, h) with compact support
    kappa h (seed paper eq. 12).  A kernel is defined by its shape function
    w(q), q = r/h, so that

        W(r, h)     = sigma_d / h^d  w(q)
        dW/dr       = sigma_d / h^(d+1)  w'(q)
        grad_a W_ab = dW/dr  r_ab/|r_ab|            (eq. 16, corrected)

    with the normalisation constant sigma_d for d = 1, 2, 3 dimensions.

    Kernels are evaluated once per pair and step into the neighbour list,
    so the virtual call stays out of the particle loops; the list's fill
    makes one call per particle (evaluate).

Usage
    In constant/sphProperties:
    \verbatim
    kernel
    {
        type        cubicSpline;    // wendlandC2, quinticSpline
        hByDx       1.3;            // h / particle spacing
    }
    \endverbatim

    \table
        Property | Description                     | Required | Default
        type     | kernel type name                | no       | cubicSpline
        hByDx    | smoothing length h over dx, > 0 | yes      |
    \endtable
    hByDx is read by the scene (sphScene), which builds the kernel with
    h = hByDx particleSpacing.

See also
    Foam::sphKernels::cubicSpline
    Foam::sphKernels::wendlandC2
    Foam::sphKernels::quinticSpline
    Foam::neighbourList

SourceFiles
    sphKernel.C
    sphKernelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "vector.H"

namespace Foam
{

class sphKernel
{
protected:

    // Protected Data

        //- Number of dimensions (1, 2, 3)
        const label nDim_;

        //- Smoothing length h
        const scalar h_;

        //- sigma_d / h^d
        scalar norm_;


    // Protected Member Functions

        //- Set norm_ from the dimensionless constants sigma_1, sigma_2, sigma_3
        void setNorm(const scalar s1, const scalar s2, const scalar s3);

        //- evaluate() with the shape functions of Shape called directly
        //  (inlined where Shape's are defined), as W() and gradW() do it
        template<class Shape>
        static void evaluateShape
        (
            const Shape& k,
            const label n,
            scalar* W,
            vector* gradW
        )
        {
            for (label q = 0; q < n; ++q)
            {
                const scalar r = W[q];
                W[q] = k.norm_*k.Shape::w(r/k.h_);
                // r = 0 (coincident particles): grad W -> W''(0) r_ab = 0
                gradW[q] =
                    r > 0
                  ? ((k.norm_*k.Shape::dwdq(r/k.h_)/k.h_)/r)*gradW[q]
                  : vector::zero;
            }
        }


public:

    //- Runtime type information
    TypeName("sphKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphKernel,
        dictionary,
        (const dictionary& dict, const label nDim, const scalar h),
        (dict, nDim, h)
    );


    // Constructors

        sphKernel(const label nDim, const scalar h);

        //- No copy construct or assignment
        sphKernel(const sphKernel&) = delete;
        void operator=(const sphKernel&) = delete;


    // Selectors

        //- Select from the "kernel" sub-dictionary: dict.get<word>("type")
        static autoPtr<sphKernel> New
        (
            const dictionary& dict,
            const label nDim,
            const scalar h
        );


    virtual ~sphKernel() = default;


    // Member Functions

        //- Support radius in units of h (kappa of eq. 12)
        virtual scalar kappa() const = 0;

        //- Shape function w(q)
        virtual scalar w(const scalar q) const = 0;

        //- Shape function derivative dw/dq
        virtual scalar dwdq(const scalar q) const = 0;

        //- W and grad W of the n pairs of one particle, in place: on entry
        //  W[k] = |r_ab| >= 0 and gradW[k] = r_ab (grad W = 0 at r = 0).  One virtual call per
        //  particle in the neighbour list's fill instead of two per pair
        virtual void evaluate(const label n, scalar* W, vector* gradW) const = 0;

        label nDim() const { return nDim_; }
        scalar h() const { return h_; }
        scalar support() const { return kappa()*h_; }

        //- W(r, h)
        scalar W(const scalar r) const { return norm_*w(r/h_); }

        //- The kernel sum of a square (cubic) lattice of spacing dx about
        //  one of its points, dx^d sum_b W(|x_b|) (self included): what a
        //  particle inside a lattice sums; 1 within a few per mille
        scalar latticeSum(const scalar dx) const;

        //- dW/dr
        scalar dWdr(const scalar r) const { return norm_*dwdq(r/h_)/h_; }

        //- grad_a W_ab for r_ab = x_a - x_b, r = |r_ab|; zero at r = 0,
        //  its limit (dW/dr -> 0 as r -> 0, so dW/dr / r -> W''(0))
        vector gradW(const vector& rab, const scalar r) const
        {
            return r > 0 ? (dWdr(r)/r)*rab : vector::zero;
        }
};

} // End namespace Foam

#endif
