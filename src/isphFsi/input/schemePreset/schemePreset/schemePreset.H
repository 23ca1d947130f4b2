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
    Foam::schemePreset

Description
    A named set of scheme settings (top-level entry scheme of
    constant/sphProperties), run-time selectable: before anything reads
    the case, the preset writes its entries into the case's dictionaries
    wherever the case does not give them, so the case's own entries win.
    The start-up log lists what the preset set.  standard (the default)
    sets nothing: the solver's defaults.

Usage
    \verbatim
    scheme      seedPaper;      // standard
    \endverbatim

    \table
        Property | Description                          | Required | Default
        scheme   | standard, seedPaper                  | no       | standard
    \endtable

See also
    Foam::schemePresets::standard
    Foam::schemePresets::seedPaper
    doc/userGuide/sphProperties.md

SourceFiles
    schemePreset.C

\*---------------------------------------------------------------------------*/

#ifndef schemePreset_H
#define schemePreset_H

#include "dictionary.H"
#include "DynamicList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "OStringStream.H"

namespace Foam
{

class schemePreset
{
protected:

    // Protected Member Functions

        //- The sub-dictionary key of d, added empty if d has none
        static dictionary& subDictOrAdd(dictionary& d, const word& key);

        //- The effect of type effectType in effects (its type entry, or
        //  its name when it has none), added as an entry of that name if
        //  effects has none
        static dictionary& effectOrAdd
        (
            dictionary& effects,
            const word& effectType
        );

        //- Set key to value in d unless d has it; what is set goes into
        //  set as "where key value"
        template<class T>
        static void setDefault
        (
            dictionary& d,
            const word& key,
            const T& value,
            const string& where,
            DynamicList<string>& set
        )
        {
            if (d.found(key)) return;
            d.add(key, value);
            OStringStream os;
            os  << where.c_str() << key << ' ' << value;
            set.append(os.str());
        }


public:

    //- Runtime type information
    TypeName("schemePreset");

    declareRunTimeSelectionTable
    (
        autoPtr,
        schemePreset,
        dictionary,
        (const dictionary& sphDict),
        (sphDict)
    );


    // Constructors

        schemePreset() = default;

        schemePreset(const schemePreset&) = delete;
        void operator=(const schemePreset&) = delete;


    // Selectors

        //- The preset named by sphDict's scheme entry (standard if none)
        static autoPtr<schemePreset> New(const dictionary& sphDict);


    //- Destructor
    virtual ~schemePreset() = default;


    // Member Functions

        //- Write the preset's entries into sphDict where it has none; what
        //  was set goes into set
        virtual void apply(dictionary& sphDict, DynamicList<string>& set)
            const = 0;

        //- What the preset is, for the start-up log (one line)
        virtual string description() const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
