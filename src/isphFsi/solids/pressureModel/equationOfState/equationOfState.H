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
    Foam::solidPressureModels::equationOfState

Description
    The solids' pressure as their own explicit equation of state (Gray,
    Monaghan & Swift 2001), advanced with the deviatoric stress in the
    solid's state update (solidStress) from the same kernel-corrected
    velocity gradient,

        p^{n+1} = p^n - dt K tr(grad u),   K = E / (3 (1 - 2 nu)).

    The solid's particles enter the water's pressure Poisson equation as
    a moving boundary (their rows give the water's pressure on it,
    boundaryPressure), are sub-cycled within the fluid step
    (solidSubcycle), and the time step respects the bulk wave speed
    sqrt((K + 4 G/3)/rho).  An incompressible solid (nu = 0.5, K
    infinite) is refused: it needs pressureModel projection.

Usage
    In the solidStress dictionary:
    \verbatim
    pressureModel   equationOfState;
    \endverbatim
    ppeRelaxation is refused with this model (the solid's rows carry the
    water's pressure, which a relaxation would falsify).

See also
    Foam::solidPressureModel
    Foam::solidPressureModels::projection
    Foam::sphEffects::solidStress

SourceFiles
    equationOfState.C

\*---------------------------------------------------------------------------*/

#ifndef solidPressureModels_equationOfState_H
#define solidPressureModels_equationOfState_H

#include "solidPressureModel.H"

namespace Foam
{
namespace solidPressureModels
{

/*---------------------------------------------------------------------------*\
                      Class equationOfState Declaration
\*---------------------------------------------------------------------------*/

class equationOfState
:
    public solidPressureModel
{
public:

    //- Runtime type information
    TypeName("equationOfState");


    // Constructors

        //- Construct from the solidStress dictionary
        explicit equationOfState(const dictionary& dict);


    //- Destructor
    virtual ~equationOfState() = default;


    // Member Functions

        virtual bool explicitPressure() const { return true; }

        virtual scalar relaxation() const { return 1; }

        //- Refuse an incompressible solid (nu = 0.5)
        virtual void check(const sphMaterial& material) const;

        virtual void describe(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidPressureModels
} // End namespace Foam

#endif

// ************************************************************************* //
