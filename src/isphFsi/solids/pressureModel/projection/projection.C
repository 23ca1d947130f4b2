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

#include "projection.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace solidPressureModels
{
    defineTypeNameAndDebug(projection, 0);
    addToRunTimeSelectionTable(solidPressureModel, projection, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidPressureModels::projection::projection(const dictionary& dict)
:
    solidPressureModel(dict),
    lambda_(dict.getOrDefault<scalar>("ppeRelaxation", 1))
{
    if (!(lambda_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry ppeRelaxation in " << dict.name() << " (lambda of"
            << " eq. 32 on the solids' rows) must be positive, not "
            << lambda_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidPressureModels::projection::describe(Ostream& os) const
{
    os  << "projection: the solid's rows unknowns of the pressure Poisson"
        << " equation (eqs. 31-32) with the implicit equation of state"
        << " p_a/(K dt^2), traction-free on its free surface (p = n.S.n)";
    if (lambda_ != 1) os << ", ppeRelaxation " << lambda_;
}


// ************************************************************************* //
