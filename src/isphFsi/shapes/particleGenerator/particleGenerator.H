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
    Foam::particleGenerator

Description
    Fills sphParticles from the 'geometry' sub-dictionary of sphProperties:
    every shape is painted onto one lattice of spacing dx with sites at

        x = latticeOrigin + (i + 1/2) dx,

    in the order the shapes are listed, so a site inside several shapes
    takes the last one (later shapes overwrite earlier ones: a baffle root
    listed after the tank replaces floor wall particles).  A site on a
    shape boundary is ambiguous and refused, and so is a shape that holds
    no site.  Each particle gets mass rho0 dx^d of its material.
    particleSpacing (dx) and latticeOrigin are read by the scene
    (sphScene).

See also
    Foam::sphShape
    Foam::sphParticles

SourceFiles
    particleGenerator.C

\*---------------------------------------------------------------------------*/

#ifndef particleGenerator_H
#define particleGenerator_H

#include "sphParticles.H"
#include "sphMaterialList.H"
#include "dictionary.H"
#include "point.H"
#include "PtrList.H"

namespace Foam
{

class sphShape;

class particleGenerator
{
    const dictionary& dict_;

    //- The initial velocity of each shape's moving particles and the
    //  initial pressure of all its particles (shapeOf: the shape of each
    //  particle), one evaluation per shape and field
    static void setInitialFields
    (
        const PtrList<sphShape>& shapes,
        const labelList& shapeOf,
        const sphMaterialList& materials,
        sphParticles& particles
    );

public:

    explicit particleGenerator(const dictionary& geometryDict);

    //- Generate; nLayers = wall layers the kernel needs, zPlane = z of 2D
    void generate
    (
        sphParticles& particles,
        const sphMaterialList& materials,
        const label nLayers,
        const point& latticeOrigin,
        const scalar zPlane
    ) const;
};

} // End namespace Foam

#endif
