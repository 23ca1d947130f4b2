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

#include "dictionaryKeys.H"
#include "error.H"
#include "DynamicList.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

void Foam::checkKeys
(
    const dictionary& dict,
    const wordList& known,
    const string& what
)
{
    DynamicList<word> unknown;
    const entry* first = nullptr;
    forAllConstIters(dict, iter)
    {
        const word& key = iter().keyword();
        if (!known.found(key))
        {
            unknown.append(key);
            if (!first) first = &iter();
        }
    }
    if (!first) return;

    wordList sorted(known);
    Foam::sort(sorted);
    OStringStream unknownList, knownList;
    forAll(unknown, k) { unknownList << (k ? ", " : "") << unknown[k]; }
    forAll(sorted, k) { knownList << (k ? " " : "") << sorted[k]; }
    FatalIOError
    (
        FUNCTION_NAME, __FILE__, __LINE__, dict.name(),
        first->startLineNumber(), first->endLineNumber()
    )
        << "Unknown " << (unknown.size() == 1 ? "entry " : "entries ")
        << unknownList.str().c_str() << " in " << what.c_str()
        << " (a misspelt key would otherwise be ignored)." << nl
        << "    The entries it accepts: " << knownList.str().c_str()
        << exit(FatalIOError);
}


Foam::wordList Foam::joinKeys
(
    const wordList& base,
    std::initializer_list<word> more
)
{
    wordList keys(base.size() + label(more.size()));
    label k = 0;
    for (const word& w : base) keys[k++] = w;
    for (const word& w : more) keys[k++] = w;
    return keys;
}


Foam::word Foam::entryType(const word& name, const dictionary& dict)
{
    return dict.getOrDefault<word>("type", name);
}


Foam::word Foam::findEntryOfType
(
    const dictionary& list,
    const word& type
)
{
    for (const word& name : list.toc())
    {
        if (list.isDict(name) && entryType(name, list.subDict(name)) == type)
        {
            return name;
        }
    }
    return word::null;
}


Foam::wordList Foam::functionObjectKeys(std::initializer_list<word> more)
{
    // functionObject, timeFunctionObject, timeControl, regionFunctionObject
    // and writeFile of OpenFOAM v1912
    return joinKeys
    (
        wordList
        ({
            "type", "libs", "functionObjectLibs", "region", "subRegion",
            "enabled", "log", "timeStart", "timeEnd", "executeControl",
            "executeInterval", "writeControl", "writeInterval",
            "outputControl", "outputInterval", "controlMode", "deltaTCoeff",
            "nStepsToStartTimeChange", "triggerStart", "triggerEnd",
            "writePrecision", "writeToFile", "useUserTime"
        }),
        more
    );
}


// ************************************************************************* //
