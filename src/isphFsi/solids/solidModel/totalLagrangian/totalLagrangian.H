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
    Foam::solidModels::totalLagrangian

Description
    Total Lagrangian solid (solidStress { configuration reference; }): the
    pairs and kernel gradients of the initial positions x0, found once,
    with the correction matrix of the current ones,

        grad u_a = sum_b (u_b - u_a) (x) psi_ab(x0):

    the solid cannot tear or clump, and artificial stress is refused (the
    pairs of x0 have no tensile instability, and its pair force, of the
    x0 kernel and not derived from the strain, would feed the solid).
    The state update and the stress divergence are the base's
    (solidModel), over these pairs.

See also
    Foam::solidModel
    Foam::solidModels::updatedLagrangian

SourceFiles
    totalLagrangian.C

\*---------------------------------------------------------------------------*/

#ifndef solidModels_totalLagrangian_H
#define solidModels_totalLagrangian_H

#include "solidModel.H"

namespace Foam
{
namespace solidModels
{

/*---------------------------------------------------------------------------*\
                      Class totalLagrangian Declaration
\*---------------------------------------------------------------------------*/

class totalLagrangian
:
    public solidModel
{
    // Private Data

        //- The pairs of x0 (built once)
        mutable autoPtr<neighbourList> reference_;


public:

    //- Runtime type information
    TypeName("totalLagrangian");


    // Constructors

        //- Construct from the solidStress dictionary and the materials
        totalLagrangian
        (
            const dictionary& dict,
            const sphMaterialList& materials
        )
        :
            solidModel(dict, materials)
        {}


    //- Destructor
    virtual ~totalLagrangian() = default;


    // Member Functions

        virtual word configuration() const { return "reference"; }

        virtual bool artificialStressAllowed() const { return false; }

        virtual const neighbourList& pairs
        (
            const sphParticles& particles,
            const neighbourList& current
        ) const;

        virtual const vectorField& kernelPositions
        (
            const sphParticles& particles
        ) const
        {
            return particles.x0();
        }

        //- Write " (the solid's pairs and kernel gradients of x0)"
        virtual void describeConfiguration(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidModels
} // End namespace Foam

#endif

// ************************************************************************* //
