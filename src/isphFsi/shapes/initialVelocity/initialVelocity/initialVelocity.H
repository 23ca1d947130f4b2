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
    Foam::initialVelocity

Description
    Abstract base of the initial velocity fields of a shape (run-time
    selectable by 'type'): u0(x) at the positions of the shape's moving
    particles, evaluated once when the particles are generated (a restart
    reads the velocity back).  The types:

        uniform         u0 = U
        linearStrain    u0 = U + G . (x - origin)      (G = grad u, a tensor)
        rigidRotation   u0 = U + omega ^ (x - origin)
        cantileverMode  the first bending mode of a cantilever
        expression      an expression of x, y, z (OpenFOAM's field
                        expressions)

    The shape's entry U (a vector) is short for initialVelocity { type
    uniform; U ...; }.

Usage
    In a shape of the geometry sub-dictionary of constant/sphProperties:
    \verbatim
    drop
    {
        type    annulus;  ...
        initialVelocity
        {
            type        linearStrain;
            gradient    (-100 0 0  0 100 0  0 0 0);   // 1/s
        }
    }
    \endverbatim

    \table
        Property | Description                               | Required | Default
        type     | uniform, linearStrain, rigidRotation, cantileverMode, expression | yes |
    \endtable
    and the entries of the type.

See also
    Foam::sphShape
    Foam::initialVelocities::uniformVelocity
    Foam::initialVelocities::linearStrain
    Foam::initialVelocities::rigidRotation
    Foam::initialVelocities::cantileverMode
    Foam::initialVelocities::expressionVelocity

SourceFiles
    initialVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef initialVelocity_H
#define initialVelocity_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "pointField.H"
#include "tensor.H"
#include "dictionaryKeys.H"

namespace Foam
{

class initialVelocity
{
protected:

    //- The name of the shape, for messages
    const word shape_;


public:

    //- Runtime type information
    TypeName("initialVelocity");

    declareRunTimeSelectionTable
    (
        autoPtr,
        initialVelocity,
        dictionary,
        (const word& shape, const dictionary& dict),
        (shape, dict)
    );


    // Constructors

        initialVelocity(const word& shape) : shape_(shape) {}

        initialVelocity(const initialVelocity&) = delete;
        void operator=(const initialVelocity&) = delete;


    // Selectors

        //- Select by 'type' and check the dictionary's keys
        static autoPtr<initialVelocity> New
        (
            const word& shape,
            const dictionary& dict
        );


    virtual ~initialVelocity() = default;


    // Member Functions

        //- The keys of its dictionary (the type adds its own)
        virtual wordList keys() const { return wordList({"type"}); }

        //- u0 at the points x
        virtual tmp<vectorField> value(const vectorField& x) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
