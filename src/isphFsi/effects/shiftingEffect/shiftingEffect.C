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
#include "shiftingEffect.H"

Foam::sphEffects::shiftingEffect::shiftingEffect
(
    const word& name,
    const dictionary& dict,
    const sphMaterialList& materials,
    const scalar defaultCoefficient
)
:
    sphEffect(name, dict, materials),
    coefficient_(dict.getOrDefault<scalar>("coefficient", defaultCoefficient)),
    maxShift_(dict.getOrDefault<scalar>("maxShift", 0.1))
{
    if (coefficient_ < 0 || maxShift_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << name << ": coefficient must be >= 0 and maxShift > 0"
            << exit(FatalIOError);
    }
}

// ************************************************************************* //
