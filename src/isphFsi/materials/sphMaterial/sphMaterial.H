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
    Foam::sphMaterial

Description
    Abstract base of the materials of a scene (run-time selectable): each
    has a name, a reference density rho0, a particle kind (fluid, solid or
    wall) and a dynamic viscosity mu (Morris viscous term, seed paper eq.
    26, Foam::sphEffects::viscosity).

    A material holds its law only: the solver's options (the solids'
    pressure model and the relaxation lambda of eq. 32) belong to
    Foam::solidPressureModel, and the entries they had in a material
    (pressureModel, ppeRelaxation) are refused there with a message naming
    their new place.

Usage
    In constant/sphProperties, one sub-dictionary per material:
    \verbatim
    materials
    {
        water { type newtonianFluid; rho 1000; mu 1e-3; }
        walls { type rigidWall; }
    }
    \endverbatim

    Entries common to every material:
    \table
        Property      | Description                     | Required | Default
        type          | Type name of the material       | yes      |
        rho           | reference density rho0 [kg/m^3] | yes      |
        mu            | dynamic viscosity [Pa s]        | no       | 0
    \endtable
    type is newtonianFluid, rigidWall or hypoelasticSolid; rho > 0,
    mu >= 0; rho is optional for rigidWall (default 1000).

See also
    Foam::sphMaterialList
    Foam::sphMaterials::newtonianFluid
    Foam::sphMaterials::rigidWall
    Foam::sphMaterials::hypoelasticSolid

SourceFiles
    sphMaterial.C
    sphMaterialNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphMaterial_H
#define sphMaterial_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"

namespace Foam
{

class sphMaterial
{
protected:

    // Protected Data

        const word name_;
        const dictionary dict_;
        scalar rho0_;
        scalar mu_;


    // Protected Member Functions

        //- Refuse the entries moved out of the materials (pressureModel,
        //  ppeRelaxation), naming where they live now
        void refuseMovedEntries() const;


public:

    TypeName("sphMaterial");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphMaterial,
        dictionary,
        (const word& name, const dictionary& dict),
        (name, dict)
    );


    // Constructors

        //- Read rho (required unless rhoDefault > 0) and mu; refuse the
        //  solver options a material no longer holds
        sphMaterial
        (
            const word& name,
            const dictionary& dict,
            const scalar rhoDefault
        );

        sphMaterial(const sphMaterial&) = delete;
        void operator=(const sphMaterial&) = delete;


    // Selectors

        static autoPtr<sphMaterial> New
        (
            const word& name,
            const dictionary& dict
        );


    virtual ~sphMaterial() = default;


    // Member Functions

        const word& name() const { return name_; }
        const dictionary& dict() const { return dict_; }
        scalar rho0() const { return rho0_; }
        scalar mu() const { return mu_; }

        //- Particle kind of this material
        virtual sphParticles::kindType kind() const = 0;

        //- Bulk modulus K of the pressure equation of state of a
        //  compressible material (0: incompressible, held at rho0); how
        //  dp/dt = -K div u is advanced is the solidPressureModel's
        virtual scalar bulkModulus() const { return 0; }

        //- Shear modulus G of the deviatoric stress (0: none)
        virtual scalar shearModulus() const { return 0; }

        //- One-line description for the start-up log
        virtual void describe(Ostream& os) const;

        //- The keys of its dictionary (the type adds its own)
        virtual wordList keys() const
        {
            return wordList({"type", "rho", "mu"});
        }
};

} // End namespace Foam

#endif
