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
    Foam::checkKeys

Description
    Refuses the entries of a dictionary that its reader does not know: a
    misspelt key (configration for configuration) is an error naming the
    file, the line and the dictionary, with the keys that dictionary
    accepts, as a misspelt type name already is, instead of silently
    falling back to the default.  Every reader of an sphProperties
    dictionary lists its keys (keys() of the run-time selectable
    families: the base's and the type's own) and the check runs where the
    dictionary is read, before the first step.

    Function entries (#include, #includeIfPresent) are expanded by the
    parser and leave no key; macro references ($name) expand to entries
    that are checked like any other.

Usage
    \verbatim
    checkKeys(dict, kernel->keys(), "the kernel");
    \endverbatim

See also
    Foam::sphKernel::New
    doc/userGuide/sphProperties.md

SourceFiles
    dictionaryKeys.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryKeys_H
#define dictionaryKeys_H

#include "dictionary.H"
#include "wordList.H"
#include <initializer_list>
#include <utility>
#include "autoPtr.H"
#include "error.H"

namespace Foam
{

//- FatalIOError at the first entry of dict whose key is not in known,
//  naming every unknown key and listing the known ones; what names the
//  dictionary's reader for the message (e.g. "material water (a
//  newtonianFluid)")
void checkKeys
(
    const dictionary& dict,
    const wordList& known,
    const string& what
);

//- The keys of a base and those a derived class adds
wordList joinKeys(const wordList& base, std::initializer_list<word> more);

//- Construct the type typeName of a run-time selectable family Base from
//  its dictionary table with args: the one lookup of the families (a miss
//  lists the types, FatalIOErrorInLookup naming the entry 'family' of
//  dict).  For a family whose dictionary is shared with its owner (the
//  owner checks the keys)
template<class Base, class... Args>
autoPtr<Base> selectFrom
(
    const dictionary& dict,
    const word& typeName,
    const char* family,
    Args&&... args
)
{
    auto cstrIter = Base::dictionaryConstructorTablePtr_->cfind(typeName);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, family, typeName, *Base::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<Base>(cstrIter()(std::forward<Args>(args)...));
}

//- selectFrom, then check dict's keys against the object's keys(): the
//  selector of a family whose dictionary is its own (who names the object
//  in the key check's message, e.g. "shape water")
template<class Base, class... Args>
autoPtr<Base> selectChecked
(
    const dictionary& dict,
    const word& typeName,
    const char* family,
    const string& who,
    Args&&... args
)
{
    autoPtr<Base> object
    (
        selectFrom<Base>(dict, typeName, family, std::forward<Args>(args)...)
    );
    checkKeys(dict, object->keys(), who + " (a " + typeName + ")");
    return object;
}

//- The type of the entry name of a list of named entries (effects,
//  boundary conditions): its 'type' entry, else the entry's keyword
//  (effects { gravity { ... } })
word entryType(const word& name, const dictionary& dict);

//- The keyword of the first sub-dictionary of list whose entryType is
//  type, or an empty word
word findEntryOfType(const dictionary& list, const word& type);

//- The entries OpenFOAM's function-object framework reads (type, libs,
//  region, enabled, log, the execute/write controls, time window,
//  writeFile's) and those a function object adds
wordList functionObjectKeys(std::initializer_list<word> more);

} // End namespace Foam

#endif

// ************************************************************************* //
