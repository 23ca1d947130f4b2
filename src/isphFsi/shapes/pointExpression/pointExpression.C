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
\*---------------------------------------------------------------------------*/

#include "pointExpression.H"
#include "fieldExprDriver.H"

namespace
{

//- OpenFOAM's field-expression driver with the points as its variables
class pointDriver
:
    public Foam::expressions::fieldExpr::parseDriver
{
public:

    explicit pointDriver(const Foam::vectorField& x)
    :
        parseDriver(x.size())
    {
        using Foam::expressions::exprResult;
        variables_.set("x", exprResult(Foam::scalarField(x.component(0))));
        variables_.set("y", exprResult(Foam::scalarField(x.component(1))));
        variables_.set("z", exprResult(Foam::scalarField(x.component(2))));
    }
};

} // End anonymous namespace


template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::pointExpression
(
    const string& expr,
    const vectorField& x,
    const dictionary& dict,
    const string& what
)
{
    if (x.empty()) return tmp<Field<Type>>::New();
    pointDriver driver(x);
    driver.parse(expr);
    const expressions::exprResult& r = driver.result();
    if (!r.isType<Type>() || r.size() != x.size())
    {
        FatalIOErrorInFunction(dict)
            << what.c_str() << ": the expression " << expr.c_str()
            << " gives a " << r.valueType() << ", not a "
            << pTraits<Type>::typeName << " field (the variables are x, y, z;"
            << " e.g. vector(-100*x, 100*y, 0) or 1000*9.81*(0.5 - y))"
            << exit(FatalIOError);
    }
    return tmp<Field<Type>>::New(r.cref<Type>());
}


// Explicit instantiations: the types the shapes' initial fields use
template Foam::tmp<Foam::scalarField> Foam::pointExpression<Foam::scalar>
(
    const string&, const vectorField&, const dictionary&, const string&
);
template Foam::tmp<Foam::vectorField> Foam::pointExpression<Foam::vector>
(
    const string&, const vectorField&, const dictionary&, const string&
);

// ************************************************************************* //
