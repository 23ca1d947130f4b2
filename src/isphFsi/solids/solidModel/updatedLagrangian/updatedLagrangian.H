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
    Foam::solidModels::updatedLagrangian

Description
    Updated Lagrangian solid (solidStress { configuration current; }, the
    seed paper's): the pairs and kernel gradients of the current
    positions x, those of the caller,

        grad u_a = sum_b (u_b - u_a) (x) psi_ab(x).

    Artificial stress may counter the tensile instability of these pairs.
    The state update and the stress divergence are the base's
    (solidModel), over these pairs.

See also
    Foam::solidModel
    Foam::solidModels::totalLagrangian

SourceFiles
    updatedLagrangian.C

\*---------------------------------------------------------------------------*/

#ifndef solidModels_updatedLagrangian_H
#define solidModels_updatedLagrangian_H

#include "solidModel.H"

namespace Foam
{
namespace solidModels
{

/*---------------------------------------------------------------------------*\
                      Class updatedLagrangian Declaration
\*---------------------------------------------------------------------------*/

class updatedLagrangian
:
    public solidModel
{
public:

    //- Runtime type information
    TypeName("updatedLagrangian");


    // Constructors

        //- Construct from the solidStress dictionary and the materials
        updatedLagrangian
        (
            const dictionary& dict,
            const sphMaterialList& materials
        )
        :
            solidModel(dict, materials)
        {}


    //- Destructor
    virtual ~updatedLagrangian() = default;


    // Member Functions

        virtual word configuration() const { return "current"; }

        virtual bool artificialStressAllowed() const { return true; }

        virtual const neighbourList& pairs
        (
            const sphParticles&,
            const neighbourList& current
        ) const
        {
            return current;
        }

        virtual const vectorField& kernelPositions
        (
            const sphParticles& particles
        ) const
        {
            return particles.x();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidModels
} // End namespace Foam

#endif

// ************************************************************************* //
