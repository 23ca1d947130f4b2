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
    Foam::schemePresets::standard

Description
    The solver's own defaults: the preset sets nothing.

Usage
    \verbatim
    scheme      standard;       // or no entry
    \endverbatim

See also
    Foam::schemePreset
    Foam::schemePresets::seedPaper

SourceFiles
    standard.C

\*---------------------------------------------------------------------------*/

#ifndef schemePresets_standard_H
#define schemePresets_standard_H

#include "schemePreset.H"

namespace Foam
{
namespace schemePresets
{

class standard
:
    public schemePreset
{
public:

    //- Runtime type information
    TypeName("standard");

    explicit standard(const dictionary&) {}

    virtual ~standard() = default;

    virtual void apply(dictionary&, DynamicList<string>&) const {}

    virtual string description() const
    {
        return "the solver's defaults";
    }
};

} // End namespace schemePresets
} // End namespace Foam

#endif

// ************************************************************************* //
