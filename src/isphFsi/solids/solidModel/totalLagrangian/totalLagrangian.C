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

#include "totalLagrangian.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace solidModels
{
    defineTypeNameAndDebug(totalLagrangian, 0);
    // Selected by the value of the entry configuration
    addNamedToRunTimeSelectionTable
    (
        solidModel,
        totalLagrangian,
        dictionary,
        reference
    );
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::neighbourList& Foam::solidModels::totalLagrangian::pairs
(
    const sphParticles& particles,
    const neighbourList& current
) const
{
    // Particles are never added or removed in a run: the pairs of x0 are
    // found once (for the whole cloud or the solids alone, whichever
    // the caller holds)
    if (!reference_.valid() || reference_->size() != particles.size())
    {
        reference_.reset(new neighbourList(current.kernel(), 0));
        reference_->build(particles.x0(), particles.nDim());
    }
    return *reference_;
}


void Foam::solidModels::totalLagrangian::describeConfiguration
(
    Ostream& os
) const
{
    os  << " (the solid's pairs and kernel gradients of x0)";
}


// ************************************************************************* //
