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
    Foam::sphCloudIO

Description
    Writes the particles as an OpenFOAM lagrangian cloud on the background
    mesh, <time>/lagrangian/<cloudName>/, that ParaView's OpenFOAM reader
    and foamToVTK (the cloud by default) open: positions (and barycentric
    coordinates), origId (the particle's original index), and the fields

        U  p  rho  material  kind  fixed  D (displacement)
        freeSurface (1 free-surface particle, 2 dry wall, 0 otherwise)
        S  (deviatoric stress, when the scene has a solid)

    and reads them back for a restart, or as the initial state a user wrote
    at the start time (then positions and material are required, the other
    fields default to zero).  The particle's cell is found in
    the background mesh; a particle outside it is an error here, not the
    silent clamp of the particle class.  The cloud's name is the
    cloudName entry of constant/sphProperties (default sphCloud, read by
    the scene).

See also
    Foam::sphParticles
    Foam::functionObjects::sphFieldAverage

SourceFiles
    sphCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloudIO_H
#define sphCloudIO_H

#include "sphParticles.H"
#include "sphMaterialList.H"
#include "fvMesh.H"

namespace Foam
{

class sphCloudIO
{
    const fvMesh& mesh_;
    const word cloudName_;

public:

    sphCloudIO(const fvMesh& mesh, const word& cloudName);

    const word& cloudName() const { return cloudName_; }

    //- Is there a cloud in the current time directory?
    bool found() const;

    //- Index of the first particle outside the mesh bounds, or -1
    label findOutside(const sphParticles& particles) const;

    //- Write at the current time
    void write
    (
        const sphParticles& particles,
        const labelList& freeSurface,
        const bool withStress
    ) const;

    //- Read the cloud of the current time; masses from the materials.
    //  Returns the written surface state (freeSurface field) if present.
    //  A restart (initial false) needs every field the solver writes; an
    //  initial state (a cloud the user wrote at the start time, initial
    //  true) needs positions and material, and U, p, fixed and D default
    //  to zero (the log names those defaulted)
    labelList read
    (
        sphParticles& particles,
        const sphMaterialList& materials,
        const bool initial = false
    ) const;
};

} // End namespace Foam

#endif
