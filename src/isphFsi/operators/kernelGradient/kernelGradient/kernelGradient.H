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
    Foam::kernelGradient

Description
    Abstract base of the velocity-gradient (strain-rate) operator of the
    solids, run-time selectable: weights psi_ab over the solid pairs of the
    same body, with which

        grad f_a = sum_b (f_b - f_a) (x) psi_ab,

    psi_ab = V_b L_a grad_a W_ab, L_a = I (plain) or the kernel correction
    L_a = (sum_b V_b grad_a W_ab (x) (x_b - x_a))^-1 (corrected and
    secondOrder, Bonet & Lok 1999).  The weights are built once per step
    (update) with the index of each pair's reverse (b, a) in b's row, for
    the divergence adjoint to the gradient; the variants add their
    corrections through hooks called once per step, never per pair.

Usage
    In the solidStress dictionary:
    \verbatim
    gradient    secondOrder;    // plain, corrected
    \endverbatim

    \table
        Property  | Description                       | Required | Default
        gradient  | plain, corrected or secondOrder   | no       | secondOrder
    \endtable

See also
    Foam::kernelGradients::plainKernelGradient
    Foam::kernelGradients::correctedKernelGradient
    Foam::kernelGradients::secondOrderKernelGradient
    Foam::kernelCorrection
    Foam::sphEffects::solidStress

SourceFiles
    kernelGradient.C

\*---------------------------------------------------------------------------*/

#ifndef kernelGradient_H
#define kernelGradient_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"
#include "neighbourList.H"
#include "tensorField.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class kernelGradient Declaration
\*---------------------------------------------------------------------------*/

class kernelGradient
{
    // Private Data

        //- Is the kernel gradient corrected (L_a^-1, else L_a = I)?
        const bool correctKernel_;

protected:

    // Protected Data

        //- Weights psi_ab of each pair (0 unless a solid pair of one body),
        //  rebuilt by each update of the const caller
        mutable vectorField psi_;

        //- Index of the pair (b, a) in b's row (-1: none)
        mutable labelList rev_;


    // Protected Member Functions

        //- Hook after the weights are built (once per update)
        virtual void weightsBuilt
        (
            const sphParticles&,
            const neighbourList&,
            const labelList& /*body*/
        ) const
        {}

        //- Hook after the first-order gradient G of a field (once per call)
        virtual void correct
        (
            const sphParticles&,
            const neighbourList&,
            tensorField& /*G*/
        ) const
        {}


public:

    //- Runtime type information
    TypeName("kernelGradient");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            kernelGradient,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct with or without the kernel correction
        kernelGradient(const dictionary&, const bool correctKernel)
        :
            correctKernel_(correctKernel)
        {}

        kernelGradient(const kernelGradient&) = delete;
        void operator=(const kernelGradient&) = delete;


    // Selectors

        //- Select by the entry gradient (default secondOrder)
        static autoPtr<kernelGradient> New(const dictionary& dict);


    //- Destructor
    virtual ~kernelGradient() = default;


    // Member Functions

        //- The weights psi_ab of each pair
        const vectorField& psi() const { return psi_; }

        //- The index of each pair's reverse in its neighbour's row (-1: none)
        const labelList& rev() const { return rev_; }

        //- Build the weights of the solid pairs of the same body (body: the
        //  body of each particle)
        void update
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const labelList& body
        ) const;

        //- Gradient G of f at the solid particles (0 elsewhere)
        void gradient
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const vectorField& f,
            tensorField& G
        ) const;

        //- Does the adjoint divergence need an effective stress
        //  (adjointStress)?
        virtual bool adjointCorrected() const { return false; }

        //- Add to etaV the stress correction eta / V of the divergence
        //  adjoint to this gradient; etaK holds V sigma of each stressed
        //  particle on entry and is work space
        virtual void adjointStress
        (
            const sphParticles&,
            const neighbourList&,
            const labelList& /*body*/,
            tensorField& /*etaK*/,
            tensorField& /*etaV*/
        ) const
        {}

        //- Write the details after the type name (nothing by default)
        virtual void describe(Ostream&) const {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
