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
Function
    Foam::pointExpression

Description
    Evaluates an OpenFOAM field expression (Foam::expressions::fieldExpr,
    the parser of #eval) at points: the variables are the coordinates x,
    y, z (v1912's field expressions have no vector variables).  The result
    must be of the type asked for (a vector for a velocity, a scalar for a
    pressure); otherwise a FatalIOError names the expression, what it is
    for and what it gave.

Usage
    \verbatim
    tmp<vectorField> U =
        pointExpression<vector>(expr, x, dict, "initialVelocity of shape drop");
    \endverbatim

See also
    Foam::initialVelocities::expressionVelocity
    Foam::initialPressures::expressionPressure

SourceFiles
    pointExpression.C

\*---------------------------------------------------------------------------*/

#ifndef pointExpression_H
#define pointExpression_H

#include "dictionary.H"
#include "pointField.H"
#include "tmp.H"

namespace Foam
{

//- The expression's value at the points x (Type: scalar or vector)
template<class Type>
tmp<Field<Type>> pointExpression
(
    const string& expr,
    const vectorField& x,
    const dictionary& dict,
    const string& what
);

} // End namespace Foam

#endif

// ************************************************************************* //
