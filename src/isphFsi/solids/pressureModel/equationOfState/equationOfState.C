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

#include "equationOfState.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace solidPressureModels
{
    defineTypeNameAndDebug(equationOfState, 0);
    addToRunTimeSelectionTable
    (
        solidPressureModel,
        equationOfState,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidPressureModels::equationOfState::equationOfState
(
    const dictionary& dict
)
:
    solidPressureModel(dict)
{
    if (dict.found("ppeRelaxation"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry ppeRelaxation in " << dict.name() << " applies to"
            << " pressureModel projection only (the solid's rows in the"
            << " pressure Poisson equation); with pressureModel"
            << " equationOfState the solid's pressure is its own explicit"
            << " equation of state: remove ppeRelaxation, or set"
            << " pressureModel projection;" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidPressureModels::equationOfState::check
(
    const sphMaterial& material
) const
{
    if (material.kind() == sphParticles::SOLID && material.bulkModulus() <= 0)
    {
        FatalIOErrorInFunction(material.dict())
            << "Material " << material.name() << " in "
            << material.dict().name() << " is incompressible (nu 0.5, no"
            << " finite bulk modulus), which the solids' pressure model"
            << " equationOfState cannot advance: set nu < 0.5, or"
            << " effects { solidStress { pressureModel projection; } }"
            << exit(FatalIOError);
    }
}


void Foam::solidPressureModels::equationOfState::describe(Ostream& os) const
{
    os  << "equationOfState: p^{n+1} = p^n - dt K tr(grad u) in the solid's"
        << " state update, the solid a moving boundary of the water's"
        << " pressure Poisson equation";
}


// ************************************************************************* //
