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
    Foam::sphScene

Description
    The SPH scene of a case: reads constant/sphProperties, builds only what
    the scene names (kernel, materials, effects, pressure solver), generates
    the particles from the shapes or reads them back at a restart, and
    advances them with isphProjection, one step per call of evolve().
    Input that cannot work is refused before step one.  The step size and
    progress log are sphTimeControl's, the last-good-state guard runGuard's,
    the end-of-run cost summary runReport's.  Registered on the mesh as
    "sphScene" so that function objects can find it.

    Dictionary constant/sphProperties:
    \verbatim
    particleSpacing  0.002;              // [m]
    kernel       { type cubicSpline; hByDx 1.3; }
    materials    { water { type newtonianFluid; rho 1000; mu 1e-3; } ... }
    geometry     { column { type box; min (...); max (...); material water; } ... }
    effects      { gravity { g (0 -9.81 0); } viscosity {} }
    boundaryConditions { piston { type movingWall; shape piston; ... } }
    pressure     { solver CG; tolerance 1e-6; }
    timeControl  { CFL 0.2; maxDeltaT 1e-3; }
    \endverbatim

See also
    Foam::isphProjection
    Foam::sphEffectList
    Foam::sphBoundaryList
    Foam::sphTimeControl
    Foam::runGuard
    Foam::runReport

SourceFiles
    sphScene.C

\*---------------------------------------------------------------------------*/

#ifndef sphScene_H
#define sphScene_H

#include "regIOobject.H"
#include "IOdictionary.H"
#include "fvMesh.H"
#include "sphParticles.H"
#include "sphMaterialList.H"
#include "solidPressureModel.H"
#include "sphKernel.H"
#include "sphEffectList.H"
#include "sphBoundaryList.H"
#include "isphProjection.H"
#include "sphCloudIO.H"
#include "sphTimeControl.H"
#include "runGuard.H"

namespace Foam
{

class sphScene
:
    public regIOobject
{
    const fvMesh& mesh_;
    IOdictionary dict_;
    //- The scheme preset (entry scheme), applied to dict_ before anything
    //  reads it
    word scheme_;
    label nDim_;
    scalar dx_;
    //- The solids' pressure model (solidStress { pressureModel ...; }),
    //  selected before the materials, which it checks
    autoPtr<solidPressureModel> solidPressure_;
    sphMaterialList materials_;
    autoPtr<sphKernel> kernel_;
    //- Built after the kernel and materials are logged
    autoPtr<sphEffectList> effects_;
    //- Built with the effects, their particles selected once they exist
    autoPtr<sphBoundaryList> boundaries_;
    sphParticles particles_;

    sphCloudIO cloudIO_;
    autoPtr<isphProjection> projection_;
    bool hasSolid_;
    sphTimeControl timeControl_;
    //- Built once the particles are
    autoPtr<runGuard> guard_;

    //- Read a positive dimensioned scalar (FatalIOError naming the entry)
    static scalar readPositive
    (
        const dictionary& dict, const word& key, const dimensionSet& dims
    );

    //- The dictionary of the solidStress effect in the effects of
    //  sphDict (named solidStress or of that type), else an empty one
    static const dictionary& solidStressDict(const dictionary& sphDict);

    //- Apply the scheme preset of sphDict to it, log what it set; its name
    static word applyScheme(dictionary& sphDict);

    // Construction, in this order

        //- Refuse a parallel run and a mesh of unsupported dimension
        void checkRun() const;

        //- Add the sections of sphProperties whose entries all have
        //  defaults (pressure, timeControl) where the case leaves them out
        void addOptionalSections();

        //- Build the kernel of the kernel sub-dictionary; log the scene
        //  and the kernel
        void readKernel();

        //- Log the materials (and the solids' pressure model if the
        //  scene has a solid)
        void logMaterials() const;

        //- Build the effects, the boundary conditions and the projection
        //  step (each logs what it built)
        void buildModels();

        //- Read the particles back at a restart, else generate them from
        //  the geometry; returns the wall layers (support/dx, rounded up)
        label buildParticles();

        //- Refuse a scene without fluid or solid particles
        void checkParticles() const;

        //- Refuse a read cloud whose spacing is not particleSpacing
        void checkReadSpacing() const;

        //- Select the boundary conditions' particles (within nLayers of
        //  their shapes) and set them to their state of the start time
        void startBoundaries(const label nLayers);

        //- Refuse particles outside the background mesh
        void checkDomain() const;

        //- Log the numbers of fluid, solid and wall particles
        void logParticles() const;

public:

    TypeName("sphScene");

    explicit sphScene(const fvMesh& mesh);

    sphScene(const sphScene&) = delete;
    void operator=(const sphScene&) = delete;

    virtual ~sphScene();

    // Access

        const fvMesh& mesh() const { return mesh_; }
        const dictionary& dict() const { return dict_; }
        const sphParticles& particles() const { return particles_; }
        const sphMaterialList& materials() const { return materials_; }
        const solidPressureModel& solidPressure() const
        {
            return solidPressure_();
        }
        const sphKernel& kernel() const { return kernel_(); }
        const isphProjection& projection() const { return projection_(); }
        label nDim() const { return nDim_; }
        scalar dx() const { return dx_; }
        bool hasSolid() const { return hasSolid_; }

    // Evolution

        //- Set the time step for the next step (stability bounds, write
        //  times and endTime); logs the limiting criterion
        void setDeltaT();

        //- Advance one step at the current time
        void evolve();

        //- Write the cloud if this is a write time (or always if force)
        void writeCloud(const bool force = false) const;

        //- Print the cost summary of the run
        void report() const;

        //- Write the last good state at its time and log why; returns the
        //  message (also used from the floating-point trap)
        string writeLastGood(const string& reason)
        {
            return guard_->writeLastGood(reason);
        }

    //- Nothing to write through the registry
    virtual bool writeData(Ostream&) const { return true; }
};

} // End namespace Foam

#endif
