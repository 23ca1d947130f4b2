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
#include "sphKernel.H"
#include "error.H"

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dictionary);
}

Foam::sphKernel::sphKernel(const label nDim, const scalar h)
:
    nDim_(nDim),
    h_(h),
    norm_(0)
{
    if (nDim_ < 1 || nDim_ > 3)
    {
        FatalErrorInFunction
            << "Number of dimensions must be 1, 2 or 3, not " << nDim_
            << exit(FatalError);
    }
    if (h_ <= 0)
    {
        FatalErrorInFunction
            << "Smoothing length must be positive, not " << h_
            << exit(FatalError);
    }
}

void Foam::sphKernel::setNorm(const scalar s1, const scalar s2, const scalar s3)
{
    const scalar s = (nDim_ == 1 ? s1 : nDim_ == 2 ? s2 : s3);
    norm_ = s/pow(h_, nDim_);
}

Foam::scalar Foam::sphKernel::latticeSum(const scalar dx) const
{
    const label m = label(std::ceil(support()/dx));
    const label mz = nDim_ == 3 ? m : 0;
    scalar sum = 0;
    for (label i = -m; i <= m; ++i)
    {
        for (label j = -m; j <= m; ++j)
        {
            for (label k = -mz; k <= mz; ++k)
            {
                const scalar r = dx*std::sqrt(scalar(i*i + j*j + k*k));
                if (r < support()) sum += W(r);
            }
        }
    }
    return sum*pow(dx, nDim_);
}
