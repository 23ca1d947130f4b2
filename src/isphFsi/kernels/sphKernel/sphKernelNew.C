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
#include "dictionaryKeys.H"

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const dictionary& dict,
    const label nDim,
    const scalar h
)
{
    const word modelType(dict.getOrDefault<word>("type", "cubicSpline"));

    Info<< "Selecting SPH kernel " << modelType << endl;

    // hByDx is read by the scene, which sizes h with it
    checkKeys(dict, {"type", "hByDx"}, "the kernel");
    return selectFrom<sphKernel>(dict, modelType, "kernel", dict, nDim, h);
}
