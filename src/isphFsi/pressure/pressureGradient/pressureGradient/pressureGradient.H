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
    Foam::pressureGradient

Description
    Abstract base of the pressure gradient of the correction step (seed
    paper eqs. 33-34), run-time selectable: the acceleration
        a_a = -(grad p)_a / rho_a
    of every moving particle from the pressure of the Poisson equation.
    The pairs it sums over: a wall found dry (in suction: air) is left out;
    a solid with its own equation of state takes the water's pressure on
    it (the PPE's boundary pressure) and exchanges nothing with its own
    kind or with walls (solidStress carries its own pairs, the clamp holds
    it).  Each variant says whether the pressure equation carries its
    own term of the pressure equation (newPPETerm): the symmetric form is
    the difference form plus p_a h_a, and its levelTerm is the divergence
    of that part.

Usage
    \verbatim
    pressure
    {
        gradient    symmetric;    // corrected, difference
    }
    \endverbatim
    \table
        Property  | Description                         | Required | Default
        gradient  | the variant: symmetric, corrected or difference | no | symmetric
    \endtable

See also
    Foam::pressureGradients::symmetric
    Foam::pressureGradients::difference
    Foam::pressureGradients::corrected
    Foam::pressurePoisson

SourceFiles
    pressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradient_H
#define pressureGradient_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"
#include "sphMaterialList.H"
#include "pressurePoisson.H"
#include "neighbourList.H"
#include "levelTerm.H"

namespace Foam
{

class pressureGradient
{
protected:

    // Protected Member Functions

        //- Is particle i a solid with its own equation of state?
        static bool ownPressure
        (
            const sphParticles& particles,
            const sphMaterialList& materials,
            const label i
        )
        {
            return materials.ownPressure(particles, i);
        }

        //- Does the pair (i, j) stay out of i's gradient?  A dry wall or
        //  solid is air, to both sides of the pair (a dry solid particle
        //  is not pushed by the water that does not feel it: the pair's
        //  forces stay equal and opposite, so the momentum of water and
        //  solids is kept); a solid with its own pressure exchanges
        //  nothing with its own kind or walls
        static bool skip
        (
            const sphParticles& particles,
            const sphMaterialList& materials,
            const pressurePoisson& ppe,
            const label i,
            const label j
        )
        {
            return
                ppe.dry(particles, j)
             || ppe.dry(particles, i)
             || (
                    ownPressure(particles, materials, i)
                 && (
                        ownPressure(particles, materials, j)
                     || particles.kind()[j] == sphParticles::WALL
                    )
                );
        }

        //- The pressure of i as the gradient sees it: the water's pressure
        //  on a solid with its own equation of state, else p
        static scalar pOf
        (
            const sphParticles& particles,
            const sphMaterialList& materials,
            const pressurePoisson& ppe,
            const scalarField& p,
            const label i
        )
        {
            return
                ownPressure(particles, materials, i)
              ? ppe.boundaryPressure()[i] : p[i];
        }

public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            pressureGradient,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit pressureGradient(const dictionary&) {}

        pressureGradient(const pressureGradient&) = delete;
        void operator=(const pressureGradient&) = delete;


    // Selectors

        //- Select by the pressure dictionary's 'gradient' entry
        static autoPtr<pressureGradient> New(const dictionary& pressureDict);


    //- Destructor
    virtual ~pressureGradient() = default;


    // Member Functions

        //- This gradient's term of the pressure equation (null if none):
        //  here none, and a levelTerm named in the dictionary is refused
        virtual autoPtr<ppeTerm> newPPETerm(const dictionary& pressureDict) const
        {
            return ppeTerms::levelTerm::New(pressureDict, false);
        }

        //- a_a = -(grad p)_a / rho_a of each moving particle a (the others'
        //  a is left as it is), with the pressure p of the solve of ppe
        virtual void acceleration
        (
            const sphParticles& particles,
            const sphMaterialList& materials,
            const neighbourList& nbrs,
            const pressurePoisson& ppe,
            const scalarField& p,
            vectorField& a
        ) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
