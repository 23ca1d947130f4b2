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
    Foam::solidModel

Description
    Abstract base of the solid models, run-time selectable by the
    solidStress entry configuration: the algorithm of the hypoelastic
    solids (seed paper section II and eq. 27; Gray, Monaghan & Swift 2001),
    the law being the material's (hypoelasticSolid::jaumannRate).  The
    models differ in the pairs and the positions the solid's kernel
    gradients are taken at,

        updatedLagrangian (configuration current):   pairs and grad W of x,
        totalLagrangian   (configuration reference): pairs and grad W of
                                                     x0, found once

    (with the correction matrix of the current positions).  updateState
    advances the state with the Jaumann rate (eqs. 6-8),

        grad u_a   = sum_b (u_b - u_a) (x) psi_ab               (solid b)
        S^{n+1}    = S^n + dt [2 G dev(symm grad u) + S omega^T + omega S]
        p^{n+1}    = p^n - dt K tr(grad u)   (pressureModel equationOfState)

    with the weights psi_ab of the kernelGradient, and addAcceleration
    adds the divergence adjoint to that gradient (psi-hat = psi / V;
    secondOrder with the effective stress of the corrections' adjoint),
    with artificial stress (eqs. 20-24 as corrected) and hourglass control,

        T_a = sum_b m_b (S_a/rho_a^2 . psi-hat_ab - S_b/rho_b^2 . psi-hat_ba
                         + R_ab f_ab^n . grad_a W_ab)

    over the solid neighbours of a's body, S - p I in place of S where
    both have an explicit pressure; two bodies touch by contact
    (bodyContact); the clamps' ghosts (clampMirror) carry the velocity
    data across the clamp face.  The virtual calls are made once per step,
    never per pair.

Usage
    In the solidStress dictionary:
    \verbatim
    configuration   current;    // reference
    \endverbatim

    \table
        Property      | Description                  | Required | Default
        configuration | current or reference         | no       | current
    \endtable

    and the entries of the parts it drives: gradient, hessianCorrections
    (kernelGradient), hourglassControl, clamp (clampMirror), bodies
    (bodyContact); artificialStress of the materials.

    References:
    \verbatim
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
    \endverbatim

See also
    Foam::solidModels::updatedLagrangian
    Foam::solidModels::totalLagrangian
    Foam::sphEffects::solidStress
    Foam::sphMaterials::hypoelasticSolid
    Foam::kernelGradient
    Foam::clampMirror
    Foam::bodyContact
    Foam::solidStabilisation::artificialStress
    Foam::solidStabilisation::hourglassControl

SourceFiles
    solidModel.C

\*---------------------------------------------------------------------------*/

#ifndef solidModel_H
#define solidModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "tensorField.H"
#include "sphParticles.H"
#include "sphMaterialList.H"
#include "neighbourList.H"
#include "kernelGradient.H"
#include "artificialStress.H"
#include "hourglassControl.H"
#include "bodyContact.H"
#include "clampMirror.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class solidModel Declaration
\*---------------------------------------------------------------------------*/

class solidModel
{
    // Private Data

        //- Shear modulus G of each material
        scalarList G_;

        //- Bulk modulus of the solids with an explicit pressure (else 0)
        scalarList Keos_;

        //- Wave speed sqrt((K_e + 4G/3)/rho) of each material
        scalarList c_;

        //- The velocity-gradient operator (entry gradient)
        autoPtr<kernelGradient> gradient_;

        //- Hourglass control (entry hourglassControl)
        solidStabilisation::hourglassControl hourglass_;

        //- Artificial stress of the materials that have it on
        solidStabilisation::artificialStress artificialStress_;

        //- The clamped particles and their mirror ghosts (entry clamp)
        clampMirror clamps_;

        //- The bodies and their contact (entry bodies)
        bodyContact bodies_;

        //- Velocity gradient of each solid particle at x^n
        mutable tensorField gradU_;

        //- Stress correction eta_a / V_a of the adjoint divergence
        //  (gradient secondOrder, else 0)
        mutable tensorField etaV_;

        //- Work space: eta_k of the adjoint series (gradient secondOrder)
        mutable tensorField etaK_;


    // Private Member Functions

        //- Refuse artificial stress where the model cannot take it
        void checkArtificialStress
        (
            const dictionary& dict,
            const sphMaterialList& materials
        ) const;

        //- Build the artificial stress and etaV_ of the step's stress
        void prepareDivergence
        (
            const sphParticles& particles,
            const neighbourList& nbrs
        ) const;

        //- The stress part of the pair force of solid particles i and j
        //  of one body (Ti: i's stress over rho_i^2; the psi-hats of both
        //  ends; eosI, eos: explicit pressure of i, of both)
        vector bondedPairForce
        (
            const sphParticles& particles,
            const label i,
            const label j,
            const tensor& Ti,
            const vector& psiAB,
            const vector& psiBA,
            const bool eosI,
            const bool eos,
            const bool ghostI
        ) const;

        //- The acceleration of solid particle i (a ghost's: the force on
        //  it), Ug the velocity with the ghosts, xw the kernel positions,
        //  Wdx = W(dx)
        vector divergence
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const vectorField& Ug,
            const vectorField& xw,
            const scalar Wdx,
            const label i
        ) const;


public:

    //- Runtime type information
    TypeName("solidModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidModel,
            dictionary,
            (const dictionary& dict, const sphMaterialList& materials),
            (dict, materials)
        );


    // Constructors

        //- Construct from the solidStress dictionary and the materials
        solidModel(const dictionary& dict, const sphMaterialList& materials);

        solidModel(const solidModel&) = delete;
        void operator=(const solidModel&) = delete;


    // Selectors

        //- Select by the entry configuration (current or reference)
        static autoPtr<solidModel> New
        (
            const dictionary& dict,
            const sphMaterialList& materials
        );


    //- Destructor
    virtual ~solidModel() = default;


    // Member Functions

        //- The value of the entry configuration that selects this model
        virtual word configuration() const = 0;

        //- Can the solid take artificial stress?
        virtual bool artificialStressAllowed() const = 0;

        //- The pairs the solid's sums run over (current: the caller's)
        virtual const neighbourList& pairs
        (
            const sphParticles& particles,
            const neighbourList& current
        ) const = 0;

        //- The positions the pairs' kernel gradients are taken at
        virtual const vectorField& kernelPositions
        (
            const sphParticles& particles
        ) const = 0;

        //- Write the details after the configuration (nothing by default)
        virtual void describeConfiguration(Ostream&) const {}

        //- Write the gradient, clamp, configuration, bodies and hourglass
        //  control
        void describe(Ostream& os) const;

        //- The largest wave speed of the materials
        scalar maxWaveSpeed() const { return max(c_); }

        //- The state at the start of a step: the bodies (once), the
        //  weights, the mirror map (once), grad u, then S and the
        //  explicit pressure by the Jaumann rate over dt
        void updateState
        (
            sphParticles& particles,
            const neighbourList& current,
            const scalar dt
        ) const;

        //- Add the stress divergence of the solids to a (U: the velocity
        //  the hourglass control sees)
        void addAcceleration
        (
            const sphParticles& particles,
            const neighbourList& current,
            const vectorField& U,
            vectorField& a
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
