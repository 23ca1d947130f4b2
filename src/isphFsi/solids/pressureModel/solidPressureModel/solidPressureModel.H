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
    Foam::solidPressureModel

Description
    Abstract base of the solids' pressure models, run-time selectable by
    the solidStress entry pressureModel: how the pressure of a
    hypoelastic solid of bulk modulus K (the material's law,
    K = E / (3 (1 - 2 nu))),

        dp/dt = -K div u,

    is advanced in the step:

        equationOfState (default): explicitly in the solid's state update,
            the solid a moving boundary of the water's pressure Poisson
            equation (its rows give the water's pressure on it);
        projection: implicitly, the solid's rows unknowns of the pressure
            Poisson equation (eqs. 31-32), relaxed by lambda.

    An algorithm choice, not a material law: one model for all the solids
    of a scene.  The scene selects it before the materials and the list
    of materials keeps, per material, what the particle loops need (own
    explicit pressure or not, the lambda of its rows).

Usage
    In the solidStress dictionary (effects of constant/sphProperties):
    \verbatim
    effects
    {
        solidStress
        {
            pressureModel   equationOfState;    // or projection
        }
    }
    \endverbatim

    \table
        Property      | Description                   | Required | Default
        pressureModel | equationOfState or projection | no       | equationOfState
    \endtable
    The entries of each model are in its header.

See also
    Foam::solidPressureModels::equationOfState
    Foam::solidPressureModels::projection
    Foam::sphEffects::solidStress
    Foam::pressurePoisson

SourceFiles
    solidPressureModel.C
    solidPressureModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef solidPressureModel_H
#define solidPressureModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphMaterial.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class solidPressureModel Declaration
\*---------------------------------------------------------------------------*/

class solidPressureModel
{
public:

    //- Runtime type information
    TypeName("solidPressureModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidPressureModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit solidPressureModel(const dictionary&) {}

        solidPressureModel(const solidPressureModel&) = delete;
        void operator=(const solidPressureModel&) = delete;


    // Selectors

        //- Select by the entry pressureModel of the solidStress dictionary
        //  (default equationOfState).  The model reads its entries here
        //  and keeps no reference to the dictionary
        static autoPtr<solidPressureModel> New(const dictionary& dict);


    //- Destructor
    virtual ~solidPressureModel() = default;


    // Static Member Functions

        //- The entries of the solidStress dictionary the models read (the
        //  selection and projection's lambda)
        static wordList entryKeys()
        {
            return wordList({"pressureModel", "ppeRelaxation"});
        }


    // Member Functions

        //- Is the solids' pressure their own explicit equation of state,
        //  advanced in their state update (known in the pressure Poisson
        //  equation), rather than solved for?
        virtual bool explicitPressure() const = 0;

        //- lambda of eq. 32 on the solids' rows (1: none)
        virtual scalar relaxation() const = 0;

        //- Refuse a material this model cannot take (FatalIOError naming
        //  the material's dictionary); nothing by default
        virtual void check(const sphMaterial&) const {}

        //- One-line description for the start-up log
        virtual void describe(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
