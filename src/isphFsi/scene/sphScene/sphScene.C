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
#include "sphScene.H"
#include "neighbourList.H"
#include "dictionaryKeys.H"
#include "schemePreset.H"
#include "particleGenerator.H"
#include "runReport.H"
#include "Time.H"
#include <algorithm>

namespace Foam
{
    defineTypeNameAndDebug(sphScene, 0);
}

Foam::scalar Foam::sphScene::readPositive
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims
)
{
    const scalar v = dimensionedScalar(key, dims, dict).value();
    if (!(v > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " in " << dict.name()
            << " must be positive, not " << v << exit(FatalIOError);
    }
    return v;
}

const Foam::dictionary& Foam::sphScene::solidStressDict
(
    const dictionary& sphDict
)
{
    if (!sphDict.isDict("effects")) return dictionary::null;
    const dictionary& effects = sphDict.subDict("effects");
    const word name(findEntryOfType(effects, "solidStress"));
    return name.empty() ? dictionary::null : effects.subDict(name);
}

Foam::word Foam::sphScene::applyScheme(dictionary& sphDict)
{
    autoPtr<schemePreset> preset(schemePreset::New(sphDict));
    DynamicList<string> set;
    preset->apply(sphDict, set);
    Info<< "Scheme " << preset->type() << ": "
        << preset->description().c_str();
    if (set.size())
    {
        Info<< "; it sets, where the case does not:" << nl;
        for (const string& s : set) Info<< "    " << s.c_str() << nl;
    }
    else
    {
        Info<< nl;
    }
    return preset->type();
}

Foam::sphScene::sphScene(const fvMesh& mesh)
:
    regIOobject
    (
        IOobject("sphScene", mesh.time().constant(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE)
    ),
    mesh_(mesh),
    dict_
    (
        IOobject("sphProperties", mesh.time().constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE)
    ),
    scheme_(applyScheme(dict_)),
    nDim_(mesh.nSolutionD()),
    dx_(readPositive(dict_, "particleSpacing", dimLength)),
    solidPressure_(solidPressureModel::New(solidStressDict(dict_))),
    materials_(dict_.subDict("materials"), solidPressure_()),
    kernel_(),
    effects_(),
    boundaries_(),
    particles_(nDim_, dx_),
    cloudIO_(mesh, dict_.getOrDefault<word>("cloudName", "sphCloud")),
    projection_(),
    hasSolid_(materials_.hasKind(sphParticles::SOLID)),
    timeControl_(mesh.time()),
    guard_()
{
    checkRun();
    addOptionalSections();
    readKernel();
    logMaterials();
    buildModels();
    const label nLayers = buildParticles();
    checkParticles();
    startBoundaries(nLayers);
    checkDomain();
    logParticles();
    guard_.reset(new runGuard(mesh.time(), particles_, cloudIO_, hasSolid_));
}

Foam::sphScene::~sphScene()
{}

void Foam::sphScene::checkRun() const
{
    // The top level of constant/sphProperties (each sub-dictionary is
    // checked by its reader)
    checkKeys
    (
        dict_,
        {
            "FoamFile", "scheme", "particleSpacing", "latticeOrigin",
            "cloudName", "kernel", "materials", "geometry", "effects",
            "boundaryConditions", "pressure", "timeControl"
        },
        "constant/sphProperties"
    );
    if (Pstream::parRun())
    {
        FatalErrorInFunction
            << "isphFsiFoam runs serially (threads via OpenMP); "
            << "do not start it with mpirun -parallel" << exit(FatalError);
    }
    if (nDim_ == 2 && mesh_.solutionD()[vector::Z] != -1)
    {
        FatalErrorInFunction
            << "2D cases must have z as the empty direction of the "
            << "background mesh (solution directions " << mesh_.solutionD()
            << ")" << exit(FatalError);
    }
    if (nDim_ == 1)
    {
        FatalErrorInFunction
            << "1D cases are not supported" << exit(FatalError);
    }
}

void Foam::sphScene::addOptionalSections()
{
    for (const char* s : {"pressure", "timeControl"})
    {
        if (!dict_.found(s)) dict_.add(s, dictionary());
    }
}

void Foam::sphScene::readKernel()
{
    const dictionary& kDict = dict_.subDict("kernel");
    const scalar hByDx = readPositive(kDict, "hByDx", dimless);
    kernel_ = sphKernel::New(kDict, nDim_, hByDx*dx_);

    Info<< nl << "SPH scene (" << nDim_ << "D), particle spacing " << dx_
        << " m, h = " << kernel_->h() << " m (" << hByDx << " dx), kernel "
        << kernel_->type() << " with support " << kernel_->support() << " m"
        << nl;
}

void Foam::sphScene::logMaterials() const
{
    Info<< nl << "Materials:" << nl;
    forAll(materials_, i)
    {
        Info<< "    ";
        materials_[i].describe(Info);
        Info<< nl;
    }
    if (hasSolid_)
    {
        Info<< "    solids' pressure (solidStress pressureModel) ";
        solidPressure_->describe(Info);
        Info<< nl;
    }
}

void Foam::sphScene::buildModels()
{
    effects_.reset
    (
        new sphEffectList(dict_.subOrEmptyDict("effects"), materials_, hasSolid_)
    );

    boundaries_.reset
    (
        new sphBoundaryList
        (
            dict_.subOrEmptyDict("boundaryConditions"),
            dict_.subDict("geometry"),
            materials_
        )
    );

    projection_.reset
    (
        new isphProjection
        (
            dict_, kernel_(), materials_, effects_(), boundaries_(), nDim_
        )
    );
}

Foam::label Foam::sphScene::buildParticles()
{
    const scalar zPlane =
        0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z());
    const label nLayers = label(std::ceil(kernel_->support()/dx_ - 1e-9));
    // A cloud at the start time is read: a restart, or at time 0 the
    // initial state the user wrote (never replaced by the generated one)
    if (cloudIO_.found())
    {
        const bool initial = mesh_.time().value() <= 0;
        Info<< nl << "Reading particles of cloud " << cloudIO_.cloudName()
            << " at time " << mesh_.time().timeName()
            << (initial ? " as the initial state (geometry not generated)" : "")
            << nl;
        projection_->restoreDry
        (
            cloudIO_.read(particles_, materials_, initial)
        );
        checkReadSpacing();
    }
    else
    {
        Info<< nl;
        particleGenerator(dict_.subDict("geometry")).generate
        (
            particles_, materials_, nLayers,
            dict_.getOrDefault<point>("latticeOrigin", Zero), zPlane
        );
    }
    return nLayers;
}

void Foam::sphScene::checkReadSpacing() const
{
    // The particles' number density against the lattice's: sigma_i =
    // dx^d sum_j W_ij (self included) over the same sum inside a lattice
    // at spacing dx (sphKernel::latticeSum) is 1 there, and a cloud at
    // spacing s gives about (dx/s)^d.  The 90th
    // percentile takes the inside of the cloud (free-surface particles
    // have fewer neighbours).  Clumped water raises it a little (pairs
    // closer than dx): 1.11-1.14 in the L/20 dam break from 0.3 to 1 s,
    // whose nearest-neighbour median is 0.6 dx.  The spacings a user
    // switches between differ by 4/3 or more (b/4 -> b/6 is 1.5, L/40 ->
    // L/80 is 2), giving 0.56 or less, 1.78 or more in 2D (0.42, 2.37 in
    // 3D): the band 0.7-1.4 tells them apart.
    neighbourList nbrs(kernel_());
    nbrs.build(particles_.x(), nDim_);
    const scalar vol = pow(dx_, nDim_)/kernel_->latticeSum(dx_);
    const scalar Wself = kernel_->W(0);
    List<scalar> sigma(particles_.size());
    forAll(sigma, i)
    {
        scalar s = Wself;
        for (label k = nbrs.begin(i); k < nbrs.end(i); ++k) s += nbrs.W(k);
        sigma[i] = vol*s;
    }
    if (sigma.empty()) return;
    const label k90 = (9*sigma.size())/10;
    std::nth_element(sigma.begin(), sigma.begin() + k90, sigma.end());
    const scalar density = sigma[k90];
    Info<< "    number density " << density << " of a lattice at "
        << "particleSpacing (90th percentile of dx^d sum W over the lattice's)" << nl;
    if (density < 0.7 || density > 1.4)
    {
        FatalIOErrorInFunction(dict_)
            << "The particles of cloud " << cloudIO_.cloudName() << " at time "
            << mesh_.time().timeName() << " are packed " << density
            << " times as densely as a lattice at particleSpacing " << dx_
            << " m (90th percentile of dx^d sum W): the cloud was written "
            << "at another spacing, about " << dx_/pow(density, 1.0/nDim_)
            << " m.  Set particleSpacing to the cloud's, or remove "
            << mesh_.time().timeName()
            << "/lagrangian to generate the particles from geometry"
            << exit(FatalIOError);
    }
}

void Foam::sphScene::checkParticles() const
{
    const FixedList<label, 3> nk = particles_.countKinds();
    if (nk[sphParticles::FLUID] + nk[sphParticles::SOLID] == 0)
    {
        FatalIOErrorInFunction(dict_)
            << "The scene has no fluid or solid particles: nothing to solve"
            << exit(FatalIOError);
    }
}

void Foam::sphScene::startBoundaries(const label nLayers)
{
    boundaries_->select(particles_, nLayers);
    boundaries_->beginStep(particles_, mesh_.time().value());
}

void Foam::sphScene::logParticles() const
{
    const FixedList<label, 3> nk = particles_.countKinds();
    Info<< nl << "Particles: fluid " << nk[0] << ", solid " << nk[1]
        << ", wall " << nk[2] << nl << endl;
}

void Foam::sphScene::checkDomain() const
{
    const label i = cloudIO_.findOutside(particles_);
    if (i >= 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Particle " << particles_.origId()[i] << " (material "
            << materials_[particles_.material()[i]].name() << ") at "
            << particles_.x()[i] << " lies outside the background mesh "
            << mesh_.bounds() << ".  Enlarge system/blockMeshDict or move "
            << "the geometry." << exit(FatalIOError);
    }
}

void Foam::sphScene::setDeltaT()
{
    word limiter;
    const scalar dt =
        projection_->maxDeltaT(particles_, mesh_.time().value(), limiter);
    timeControl_.setDeltaT(dt, limiter);
}

void Foam::sphScene::evolve()
{
    const Time& runTime = mesh_.time();
    const scalar dt = runTime.deltaTValue();

    Info<< "deltaT = " << dt << " (" << timeControl_.limiter() << ")" << nl;
    guard_->beginStep(timeControl_.bound(), timeControl_.limiter());

    const ppeSolverPerformance& perf = projection_->evolve(particles_, runTime.value(), dt);
    const pressurePoisson& ppe = projection_->ppe();

    label nFree = 0;
    for (const label f : ppe.freeSurface()) nFree += f;

    Info<< ppe.solver().type() << ":  Solving for p, Initial residual = "
        << perf.initialResidual << ", Final residual = " << perf.finalResidual
        << ", No Iterations " << perf.nIterations
        << ", solve time " << ppe.lastSolveTime() << " s" << nl
        << "    unknowns " << ppe.nUnknowns() << ", free surface " << nFree
        << nl;
    if (projection_->nSolidSubSteps() > 0)
    {
        Info<< "solids: " << projection_->nSolidSubSteps()
            << " sub-steps of " << dt/projection_->nSolidSubSteps()
            << " s (solidStress)" << nl;
    }

    guard_->checkStep(perf, ppe.solver().type(), ppe.solver().tolerance());

    scalar Umax = 0;
    for (const vector& u : particles_.U()) Umax = max(Umax, mag(u));
    const FixedList<label, 3> nk = particles_.countKinds();
    Info<< "max |U| = " << Umax << " m/s" << nl
        << "particles: fluid " << nk[0] << ", solid " << nk[1]
        << ", wall " << nk[2] << nl;

    guard_->endStep();
    timeControl_.logProgress();
}

void Foam::sphScene::writeCloud(const bool force) const
{
    if (force || mesh_.time().writeTime())
    {
        cloudIO_.write
        (
            particles_, projection_->ppe().surfaceState(particles_), hasSolid_
        );
    }
}

void Foam::sphScene::report() const
{
    runReport::write(Info, projection_(), particles_, effects_());
}


// ************************************************************************* //
