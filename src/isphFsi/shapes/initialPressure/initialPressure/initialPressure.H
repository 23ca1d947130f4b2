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
    Foam::initialPressure

Description
    Abstract base of the initial pressure fields of a shape (run-time
    selectable by 'type'): p0(x) of the shape's particles when they are
    generated (a restart reads the pressure back).  The pressure equation
    solves p at every step, so the initial pressure is its first guess and
    the written state at the start; a solid's pressure (its equation of
    state, or the projection model's p^n) starts from it.  The types:

        uniform      p0 = p
        hydrostatic  p0 = p + rho0 g . (x - level)   (rho0: the material's)
        expression   an expression of x, y, z (OpenFOAM's field expressions)

    Without the entry the pressure starts at zero.

Usage
    In a shape of the geometry sub-dictionary of constant/sphProperties:
    \verbatim
    water
    {
        type    box;  ...
        initialPressure
        {
            type        hydrostatic;
            g           (0 -9.81 0);    // m/s^2, as the gravity effect's
            level       (0 0.5 0);      // a point of the free surface
        }
    }
    \endverbatim

    \table
        Property | Description                            | Required | Default
        type     | uniform, hydrostatic, expression       | yes      |
    \endtable
    and the entries of the type.

See also
    Foam::sphShape
    Foam::initialVelocity

SourceFiles
    initialPressure.C

\*---------------------------------------------------------------------------*/

#ifndef initialPressure_H
#define initialPressure_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "pointField.H"
#include "dictionaryKeys.H"

namespace Foam
{

class initialPressure
{
protected:

    //- The name of the shape, for messages
    const word shape_;


public:

    //- Runtime type information
    TypeName("initialPressure");

    declareRunTimeSelectionTable
    (
        autoPtr,
        initialPressure,
        dictionary,
        (const word& shape, const dictionary& dict),
        (shape, dict)
    );


    // Constructors

        initialPressure(const word& shape) : shape_(shape) {}

        initialPressure(const initialPressure&) = delete;
        void operator=(const initialPressure&) = delete;


    // Selectors

        //- Select by 'type' and check the dictionary's keys
        static autoPtr<initialPressure> New
        (
            const word& shape,
            const dictionary& dict
        );


    virtual ~initialPressure() = default;


    // Member Functions

        //- The keys of its dictionary (the type adds its own)
        virtual wordList keys() const { return wordList({"type"}); }

        //- p0 at the points x of a material of density rho0
        virtual tmp<scalarField> value
        (
            const vectorField& x,
            const scalar rho0
        ) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
