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

#include "standard.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace schemePresets
{
    defineTypeNameAndDebug(standard, 0);
    addToRunTimeSelectionTable(schemePreset, standard, dictionary);
}
}


// ************************************************************************* //
