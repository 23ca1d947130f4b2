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
    Foam::sphMaterialList

Description
    The materials of a scene, read from the 'materials' sub-dictionary of
    sphProperties in the order given (one sub-dictionary per material,
    see sphMaterial); the index of a material is the 'material' field
    written with the particles.  Keeps per-material constants (rho0, mu,
    kind, bulk modulus K) in plain arrays for the particle loops, and
    with them what the solids' pressure model (solidPressureModel, one
    for all solids) makes of each material: its own explicit pressure or
    not, and the relaxation lambda of its rows in the pressure Poisson
    equation (eq. 32; the model's on solids, 1 on water and walls).

See also
    Foam::sphMaterial
    Foam::solidPressureModel

SourceFiles
    sphMaterialList.C

\*---------------------------------------------------------------------------*/

#ifndef sphMaterialList_H
#define sphMaterialList_H

#include "sphMaterial.H"
#include "solidPressureModel.H"
#include "PtrList.H"

namespace Foam
{

class sphMaterialList
:
    public PtrList<sphMaterial>
{
    const dictionary& dict_;
    scalarList rho0_;
    scalarList mu_;
    scalarList lambda_;
    scalarList bulk_;
    boolList explicitPressure_;
    labelList kind_;

public:

    //- The materials, with the solids' pressure given by solidPressure
    //  (which checks each material)
    sphMaterialList
    (
        const dictionary& materialsDict,
        const solidPressureModel& solidPressure
    );

    //- The materials, with the default solids' pressure model
    //  (equationOfState)
    explicit sphMaterialList(const dictionary& materialsDict);

    //- Index of a material by name; FatalIOError listing the valid names
    label index(const word& name, const dictionary& where) const;

    const scalarList& rho0() const { return rho0_; }
    const scalarList& mu() const { return mu_; }
    //- lambda of eq. 32 on the material's rows (the solids' pressure
    //  model's on solids, 1 on the others)
    const scalarList& lambda() const { return lambda_; }
    const scalarList& bulk() const { return bulk_; }
    //- Materials whose pressure is their own explicit equation of state
    //  (known values in the pressure Poisson equation)
    const boolList& explicitPressure() const { return explicitPressure_; }

    //- Does particle i carry its own pressure (a solid with its own
    //  equation of state: the water's moving boundary, sub-cycled)?
    bool ownPressure(const sphParticles& particles, const label i) const
    {
        return explicitPressure_[particles.material()[i]];
    }
    const labelList& kind() const { return kind_; }

    //- Is any material of this kind present?
    bool hasKind(const sphParticles::kindType k) const;
};

} // End namespace Foam

#endif
