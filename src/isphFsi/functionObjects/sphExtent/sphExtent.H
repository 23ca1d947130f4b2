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
    Foam::functionObjects::sphExtent

Description
    Writes, one row per step, the extent of the particles of one material:
    the smallest and largest of each coordinate over them,

        xMin = min_i x_i,   xMax = max_i x_i   (and y, z),

    with the count n, to postProcessing/<name>/<startTime>/<name>.dat.  For
    a water column's front along the floor (xMax of the water: the
    dam-break front position of Martin & Moyce 1952) and the surge height
    (yMax) at every step rather than at the written times.  The header
    lines start with '#' (a title, then the column names Time n xMin xMax
    yMin yMax zMin zMax; numpy.loadtxt and gnuplot skip them).

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        front
        {
            type        sphExtent;
            libs        ("libisphFsi.so");
            material    water;
        }
    }
    \endverbatim

    \table
        Property | Description                     | Required | Default
        type     | Type name: sphExtent            | yes      |
        libs     | Library: libisphFsi.so          | yes      |
        material | the material measured           | yes      |
    \endtable

    and the entries of OpenFOAM's function objects (executeControl,
    timeStart, ...).

See also
    Foam::functionObjects::sphParticleProbe

SourceFiles
    sphExtent.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphExtent_H
#define functionObjects_sphExtent_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"

namespace Foam
{

class sphScene;

namespace functionObjects
{

class sphExtent
:
    public fvMeshFunctionObject,
    public writeFile
{
    //- The material measured
    word material_;

    //- Its dictionary (named by the message on an unknown material)
    dictionary dict_;

    //- The file (opened at the first step)
    autoPtr<OFstream> file_;

    //- The index of the material; FatalIOError naming the function
    //  object's entry and the known materials if there is none
    label materialIndex(const sphScene&) const;

public:

    TypeName("sphExtent");

    sphExtent
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~sphExtent() = default;

    virtual bool read(const dictionary& dict);

    //- Append the row of this step
    virtual bool execute();

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
