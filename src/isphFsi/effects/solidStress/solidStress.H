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
    Foam::sphEffects::solidStress

Description
    The stress of hypoelastic solids (seed paper section II and eq. 27;
    Gray, Monaghan & Swift 2001), built by the scene whenever it has a
    solid material: a thin effect that drives the solid model (entry
    configuration).  At the start of a step the model updates the state
    with the Jaumann rate (eqs. 6-8), the law of the material
    (hypoelasticSolid::jaumannRate),

        grad u_a   = sum_b (u_b - u_a) (x) psi_ab               (solid b)
        S^{n+1}    = S^n + dt [2 G dev(symm grad u) + S omega^T + omega S]
        p^{n+1}    = p^n - dt K tr(grad u)   (pressureModel equationOfState)

    with the weights psi_ab of entry gradient: plain V_b grad_a W_ab;
    corrected V_b L_a^-1 grad_a W_ab (Bonet & Lok 1999),
    L_a = sum_b V_b grad_a W_ab (x) (x_b - x_a); secondOrder
    G2 = sum_k=0..N (-T : G)^k G with G the corrected weights,
    T_a = 1/2 sum_b psi_ab (x) r_ab (x) r_ab, N = hessianCorrections.
    The solid particles are then accelerated by the divergence adjoint to
    that gradient (psi-hat = psi / V; secondOrder with the effective stress
    of the corrections' adjoint), with artificial stress (eqs. 20-24 as
    corrected):

        T_a = sum_b m_b (S_a/rho_a^2 . psi-hat_ab - S_b/rho_b^2 . psi-hat_ba
                         + R_ab f_ab^n . grad_a W_ab)

    over solid neighbours, S - p I in place of S where both have an
    explicit pressure, R_ab = R_a + R_b, f_ab = W_ab / W(dx),
    R = -epsilon sigma/rho^2 for principal stresses sigma > 0, else 0
    (epsilon and n from the material's artificialStress).
    Hourglass control damps the part of a solid pair's relative velocity
    that the velocity gradients do not explain (Ganzenmueller 2015):
        e_ab = u_b - u_a - (grad u_a + grad u_b)/2 . (x_b - x_a),
        a_a += alpha_hg c h sum_b V_b 2 F_ab e_ab,
    F_ab the pair weight of eq. 32.  Time-step bound dt <= deltaTFactor h/c,
    c = sqrt((K_e + 4 G/3)/rho), K_e = K with an explicit pressure, else 0.

Usage
    In constant/sphProperties (every entry optional):
    \verbatim
    effects
    {
        solidStress
        {
            gradient            secondOrder;    // plain, corrected
            hessianCorrections  2;
            hourglassControl    0.1;            // 0: off
            clamp               mirror;         // zero
            configuration       current;        // reference
            bodies              joined;         // separate
            deltaTFactor        0.25;
            pressureModel       equationOfState;    // projection
        }
    }
    \endverbatim

    \table
        Property           | Description              | Required | Default
        type               | Type name: solidStress   | no       | name
        gradient           | strain-rate weights      | no       | secondOrder
        hessianCorrections | N of secondOrder, >= 1   | no       | 2
        hourglassControl   | alpha_hg, >= 0 (0: off)  | no       | 0.1
        clamp              | mirror or zero           | no       | mirror
        configuration      | current or reference     | no       | current
        bodies             | joined or separate       | no       | joined
        deltaTFactor       | factor of the step bound | no       | 0.25
        pressureModel      | solidPressureModel       | no       | equationOfState
        ppeRelaxation      | lambda (projection only) | no       | 1
    \endtable
    (type defaults to the entry's name.)

    - clamp mirror: clamped particles within 4h of the free part are ghosts
      with minus the velocity of their mirror image across the clamp face,
      so stencils crossing the face see a field vanishing on it; zero: they
      keep zero velocity and their own stress (an O(h) root rotation).
    - configuration current: pairs and kernel gradients of the current
      positions (updated Lagrangian, the seed paper's); reference: those of
      the initial positions x0, with the correction matrix of the current
      ones (total Lagrangian): the solid cannot tear or clump, and
      artificial stress is refused.
    - bodies separate: solid particles share stress only within their body
      (connected in the initial lattice, x0 closer than 1.5 dx); two bodies
      touch by frictionless contact, pushing with their normal tractions
      and never pulling,
          a_a -= sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab,
          P_a = max(-n.sigma_a.n, 0) = max(p_a - n.S_a.n, 0),
      n the pair's direction.

    References:
    \verbatim
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
        Bonet, J., Lok, T.-S. L. (1999). Variational and momentum
            preservation aspects of Smooth Particle Hydrodynamic
            formulations. Comput. Methods Appl. Mech. Eng., 180, 97-115.
        Ganzenmueller, G. C. (2015). An hourglass control algorithm for
            Lagrangian Smooth Particle Hydrodynamics. Comput. Methods Appl.
            Mech. Eng., 286, 87-106.
    \endverbatim

    Measurements of each option: doc/developer/classNotes/solidStress.md.

See also
    Foam::solidModel
    Foam::sphMaterials::hypoelasticSolid
    Foam::kernelGradient
    Foam::solidStabilisation::artificialStress
    Foam::solidStabilisation::hourglassControl
    Foam::bodyContact
    Foam::clampMirror
    Foam::sphEffects::artificialViscosity
    doc/theory/solids.md

SourceFiles
    solidStress.C

\*---------------------------------------------------------------------------*/

#ifndef sphEffects_solidStress_H
#define sphEffects_solidStress_H

#include "sphEffect.H"
#include "dictionaryKeys.H"
#include "autoPtr.H"
#include "neighbourList.H"
#include "solidModel.H"
#include "solidPressureModel.H"

namespace Foam
{
namespace sphEffects
{

/*---------------------------------------------------------------------------*\
                         Class solidStress Declaration
\*---------------------------------------------------------------------------*/

class solidStress
:
    public sphEffect
{
    // Private Data

        //- Factor of the time-step bound (entry deltaTFactor)
        scalar factor_;

        //- The solid model: updated or total Lagrangian (entry
        //  configuration), with the algorithm of the solids
        autoPtr<solidModel> model_;


public:

    //- Runtime type information
    TypeName("solidStress");


    // Constructors

        solidStress
        (
            const word& name,
            const dictionary& dict,
            const sphMaterialList& materials
        );


    //- Destructor
    virtual ~solidStress() = default;


    // Member Functions

        virtual bool solidOnly() const { return true; }

        virtual wordList keys() const
        {
            wordList k
            (
                joinKeys
                (
                    sphEffect::keys(),
                    {
                        "gradient", "hessianCorrections", "hourglassControl",
                        "clamp", "configuration", "bodies", "deltaTFactor"
                    }
                )
            );
            k.append(solidPressureModel::entryKeys());
            return k;
        }

        virtual void describe(Ostream& os) const;

        //- The solid model's state update (bodies, grad u, S and p)
        virtual void updateState
        (
            sphParticles& particles,
            const neighbourList& nbrs,
            const scalar dt
        ) const;

        //- The solid model's stress divergence
        virtual void addAcceleration
        (
            const sphParticles& particles,
            const neighbourList& nbrs,
            const vectorField& U,
            vectorField& a
        ) const;

        //- deltaTFactor h/c of the largest wave speed c
        virtual scalar maxDeltaT(const sphParticles&, const scalar h) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphEffects
} // End namespace Foam

#endif

// ************************************************************************* //
