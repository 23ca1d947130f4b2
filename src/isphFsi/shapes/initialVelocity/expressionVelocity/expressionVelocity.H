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
    Foam::initialVelocities::expressionVelocity

Description
    An initial velocity given as an expression of the position, evaluated
    by OpenFOAM's field expressions (Foam::expressions::fieldExpr, the
    parser of #eval): the variables are the coordinates x, y, z (v1912's
    field expressions have no vector variables); the expression must give
    a vector, e.g. vector(-100*x, 100*y, 0).  Functions: those of OpenFOAM's field
    expressions (sin, cos, exp, sqrt, mag, pow, pi(), ...).

Usage
    \verbatim
    initialVelocity
    {
        type        expression;
        expression  "vector(-100*x, 100*y, 0)";     // [m/s]
    }
    \endverbatim

    \table
        Property   | Description                    | Required | Default
        type       | expression                     | yes      |
        expression | u0(x, y, z), a vector          | yes      |
    \endtable

See also
    Foam::initialVelocity
    Foam::expressions::fieldExpr::parseDriver

SourceFiles
    expressionVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef initialVelocities_expressionVelocity_H
#define initialVelocities_expressionVelocity_H

#include "initialVelocity.H"

namespace Foam
{
namespace initialVelocities
{

class expressionVelocity
:
    public initialVelocity
{
    //- The expression and the dictionary it came from (for messages)
    const string expr_;
    const dictionary dict_;

public:

    TypeName("expression");

    expressionVelocity(const word& shape, const dictionary& dict);

    virtual ~expressionVelocity() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialVelocity::keys(), {"expression"});
    }

    virtual tmp<vectorField> value(const vectorField& x) const;
};

} // End namespace initialVelocities
} // End namespace Foam

#endif

// ************************************************************************* //
