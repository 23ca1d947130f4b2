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
    Foam::initialPressures::uniformPressure

Description
    A uniform initial pressure, p0 = p.

Usage
    \verbatim
    initialPressure { type uniform; p 1e5; }
    \endverbatim

    \table
        Property | Description                            | Required | Default
        type     | uniform                                  | yes      |
        p        | the pressure [Pa]                      | yes      |
    \endtable

See also
    Foam::initialPressure

SourceFiles
    uniformPressure.C

\*---------------------------------------------------------------------------*/

#ifndef initialPressures_uniformPressure_H
#define initialPressures_uniformPressure_H

#include "initialPressure.H"

namespace Foam
{
namespace initialPressures
{

class uniformPressure
:
    public initialPressure
{
    const scalar p_;

public:

    TypeName("uniform");

    uniformPressure(const word& shape, const dictionary& dict);

    virtual ~uniformPressure() = default;

    virtual wordList keys() const
    {
        return joinKeys(initialPressure::keys(), {"p"});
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
