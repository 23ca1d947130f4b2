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
    Foam::initialPressures::expressionPressure

Description
    An initial pressure given as an expression of the coordinates x, y, z
    (OpenFOAM's field expressions, Foam::pointExpression), in Pa; e.g.
    1000*9.81*(0.5 - y).

Usage
    \verbatim
    initialPressure
    {
        type        expression;
        expression  "1000*9.81*(0.5 - y)";
    }
    \endverbatim

    \table
        Property | Description                            | Required | Default
        type     | expression                                  | yes      |
        expression | p0(x, y, z), a scalar [Pa]           | yes      |
    \endtable

See also
    Foam::initialPressure

SourceFiles
    expressionPressure.C

\*---------------------------------------------------------------------------*/

#ifndef initialPressures_expressionPressure_H
#define initialPressures_expressionPressure_H

#include "initialPressure.H"

namespace Foam
{
namespace initialPressures
{

class expressionPressure
:
    public initialPressure
{
    //- The expression and the dictionary it came from (for messages)
    const string expr_;
    const dictionary dict_;

public:

    TypeName("expression");

    expressionPressure(const word& shape, const dictionary& dict);

    virtual ~expressionPressure() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialPressure::keys(), {"expression"});
    }

    virtual tmp<scalarField> value
    (
        const vectorField& x,
        const scalar rho0
    ) const;
};

} // End namespace initialPressures
} // End namespace Foam

#endif

// ************************************************************************* //
