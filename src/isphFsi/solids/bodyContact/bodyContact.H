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
    Foam::bodyContact

Description
    The bodies of the solid particles and their contact (solidStress
    entry bodies).  joined: all solid particles are one body; separate:
    the bodies are the connected sets of solid particles of the initial
    lattice (x0 closer than 1.5 dx), found once into particles.body().
    Solid particles share stress only within their body
    (sphParticles::bonded); two bodies touch by frictionless contact,
    pushing with their normal tractions and never pulling,

        a_a -= sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab,
        P_a  = max(-n.sigma_a.n, 0) = max(p_a - n.S_a.n, 0),

    n the pair's direction.  The pair terms are inline.

Usage
    In the solidStress dictionary:
    \verbatim
    bodies      joined;     // separate
    \endverbatim

    \table
        Property | Description          | Required | Default
        bodies   | joined or separate   | no       | joined
    \endtable

See also
    Foam::sphEffects::solidStress
    Foam::sphEffects::XSPH

SourceFiles
    bodyContact.C

\*---------------------------------------------------------------------------*/

#ifndef bodyContact_H
#define bodyContact_H

#include "dictionary.H"
#include "Enum.H"
#include "sphParticles.H"
#include "neighbourList.H"
#include "symmTensor.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class bodyContact Declaration
\*---------------------------------------------------------------------------*/

class bodyContact
{
public:

    //- Do separate bodies share stress?
    enum bodiesType { joined, separate };
    static const Enum<bodiesType> bodiesNames;


private:

    // Private Data

        bodiesType bodies_;


public:

    // Constructors

        //- Construct from the solidStress dictionary
        explicit bodyContact(const dictionary& dict);


    // Member Functions

        //- joined or separate
        bodiesType bodies() const { return bodies_; }

        //- Find particles.body(): the body of each particle (-1: not a
        //  solid), connected sets of solid particles of x0 closer than
        //  1.5 dx (all one body unless bodies separate); call once
        void findBodies
        (
            sphParticles& particles,
            const neighbourList& current
        ) const;

        //- Add the contact traction of the pair (a, b) of two bodies to
        //  a's acceleration: rij = x_a - x_b, gW = grad_a W_ab
        static void addTraction
        (
            vector& a,
            const vector& rij,
            const scalar pi,
            const scalar pj,
            const symmTensor& Si,
            const symmTensor& Sj,
            const scalar mj,
            const scalar rhoi,
            const scalar rhoj,
            const vector& gW
        )
        {
            // Frictionless contact: each side pushes with its normal
            // traction along the pair, -n.sigma.n, where it is
            // compressive (the deviatoric part counts, not p alone)
            const scalar r2 = magSqr(rij) + VSMALL;
            const scalar Pi = max(pi - ((rij & Si) & rij)/r2, 0);
            const scalar Pj = max(pj - ((rij & Sj) & rij)/r2, 0);
            a -= mj*(Pi/sqr(rhoi) + Pj/sqr(rhoj))*gW;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
