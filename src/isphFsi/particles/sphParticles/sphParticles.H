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
    Foam::sphParticles

Description
    The particle state as structure-of-arrays fields: position x, velocity
    U, mass m, density rho, pressure p, deviatoric stress S, initial
    position x0, material index, particle kind (fluid, solid, wall), fixed
    flag and the original index.  Mass is

        m = rho0 dx^d

    (the lattice cell of the generator, d the number of dimensions).

    Particles of every material live in the same arrays, so that fluid,
    solid and wall particles are neighbours in the same sums (seed paper,
    section IV): the load passes both ways with no interface bookkeeping.

See also
    Foam::particleGenerator
    Foam::neighbourList
    Foam::sphCloudIO

SourceFiles
    sphParticles.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticles_H
#define sphParticles_H

#include "primitiveFields.H"
#include "labelList.H"
#include "boolList.H"

namespace Foam
{

class sphParticles
{
public:

    //- Particle kinds (from the material)
    enum kindType { FLUID = 0, SOLID = 1, WALL = 2 };

private:

    // Private Data

        label nDim_;
        scalar dx_;

        vectorField x_;
        vectorField U_;
        vectorField x0_;
        scalarField m_;
        scalarField rho_;
        scalarField p_;
        symmTensorField S_;
        labelList material_;
        labelList kind_;
        labelList fixed_;
        labelList origId_;
        //- Body of each solid particle (set by solidStress; empty until
        //  then, and all 0 with bodies joined; not state: not copied)
        labelList body_;


public:

    // Constructors

        sphParticles(const label nDim, const scalar dx);

        sphParticles(const sphParticles&) = delete;
        void operator=(const sphParticles&) = delete;


    // Member Functions

        label size() const { return x_.size(); }
        label nDim() const { return nDim_; }
        scalar dx() const { return dx_; }

        //- Resize every field (new entries zero)
        void setSize(const label n);

        //- Copy the state of another set (for the last good state)
        void copyState(const sphParticles& other);

        //- Number of particles of each kind
        FixedList<label, 3> countKinds() const;

        //- True if every state field is finite
        bool finite() const;

        //- The one list of the state fields: op(field of a, the same field
        //  of b, its default value) for each, in a fixed order.  Every
        //  copier (setSize, copyState, the solids' gather and scatter)
        //  goes through it, so a new field is added here only
        template<class Op>
        static void forAllFields(sphParticles& a, const sphParticles& b, Op& op)
        {
            op(a.x_, b.x_, vector(Zero));
            op(a.U_, b.U_, vector(Zero));
            op(a.x0_, b.x0_, vector(Zero));
            op(a.m_, b.m_, scalar(0));
            op(a.rho_, b.rho_, scalar(0));
            op(a.p_, b.p_, scalar(0));
            op(a.S_, b.S_, symmTensor(Zero));
            op(a.material_, b.material_, label(-1));
            op(a.kind_, b.kind_, label(FLUID));
            op(a.fixed_, b.fixed_, label(0));
            op(a.origId_, b.origId_, label(-1));
        }

        //- Copy the fields of the particles map of whole into this set
        //  (sized to map)
        void gather(const sphParticles& whole, const labelList& map);

        //- Copy the fields of this set back to the particles map of whole
        void scatter(sphParticles& whole, const labelList& map) const;

        //- Does particle j belong to the solid body of i (body: the body of
        //  each particle, -1 not a solid)?  Solid particles share stress
        //  only within their body (see Foam::bodyContact)
        static bool bonded
        (
            const labelList& kind,
            const labelList& body,
            const label i,
            const label j
        )
        {
            return kind[j] == SOLID && body[j] == body[i];
        }

        //- Can particle i move (not a wall, not clamped)?
        bool moves(const label i) const
        {
            return kind_[i] != WALL && !fixed_[i];
        }

        // Access

            vectorField& x() { return x_; }
            vectorField& U() { return U_; }
            vectorField& x0() { return x0_; }
            scalarField& m() { return m_; }
            scalarField& rho() { return rho_; }
            scalarField& p() { return p_; }
            symmTensorField& S() { return S_; }
            labelList& material() { return material_; }
            labelList& kind() { return kind_; }
            labelList& fixed() { return fixed_; }
            labelList& origId() { return origId_; }
            labelList& body() { return body_; }

            const vectorField& x() const { return x_; }
            const vectorField& U() const { return U_; }
            const vectorField& x0() const { return x0_; }
            const scalarField& m() const { return m_; }
            const scalarField& rho() const { return rho_; }
            const scalarField& p() const { return p_; }
            const symmTensorField& S() const { return S_; }
            const labelList& material() const { return material_; }
            const labelList& kind() const { return kind_; }
            const labelList& fixed() const { return fixed_; }
            const labelList& origId() const { return origId_; }
            const labelList& body() const { return body_; }
};

} // End namespace Foam

#endif
