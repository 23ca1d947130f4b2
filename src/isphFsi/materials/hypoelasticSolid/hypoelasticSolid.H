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
    Foam::sphMaterials::hypoelasticSolid

Description
    Hypoelastic solid (seed paper section II; Gray, Monaghan & Swift 2001):
    deviatoric stress S integrated with the Jaumann rate of Hooke's law,

        dS/dt = 2 G (eps_dot - 1/3 tr(eps_dot) I) + S . omega^T + omega . S

    (eqs. 6-8, sign as corrected, see doc/theory/solids.md),
    G = E / (2 (1 + nu)), and the pressure from the bulk modulus
    K = E / (3 (1 - 2 nu)),

        dp/dt = -K div u

    (K infinite, the solid incompressible, for nu = 0.5).  The material
    holds the law only; how the pressure is advanced, explicitly or in
    the pressure Poisson equation, is the solver's choice of
    solidPressureModel (solidStress { pressureModel ...; }).  The stress
    acts through the solidStress effect, which the scene builds whenever
    it has a solid.

Usage
    In constant/sphProperties:
    \verbatim
    materials
    {
        baffle
        {
            type            hypoelasticSolid;
            rho             2500;
            E               1e6;
            nu              0;
            artificialStress { epsilon 0.3; n 4; }  // or: off
        }
    }
    \endverbatim

    \table
        Property         | Description            | Required | Default
        type             | Type: hypoelasticSolid | yes      |
        rho              | density [kg/m^3]       | yes      |
        E                | Young's modulus [Pa]   | two of   |
        nu               | Poisson's ratio        | E, nu,   |
        K                | bulk modulus [Pa]      | K, G     |
        G                | shear modulus [Pa]     |          |
        artificialStress | see below              | no       | on
        mu               | viscosity [Pa s]       | no       | 0
    \endtable
    Any two of E, nu, K, G (more must agree with the first two, in that
    order, to 1e-6; E = 9 K G/(3 K + G), nu = (3 K - 2 G)/(2 (3 K + G))).
    E, K, G > 0; 0 <= nu <= 0.5, nu = 0.5 (incompressible) only with
    solidStress { pressureModel projection; }.  artificialStress {
    epsilon; n; } (0 <= epsilon < 1, n > 0) defaults to epsilon 0.3, n 4;
    it is refused with solidStress { configuration reference; }.  The
    entries pressureModel and ppeRelaxation of a material are refused:
    they are solidStress's (Foam::solidPressureModel).

    References:
    \verbatim
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
    \endverbatim

    Measurements of both pressure models:
    doc/developer/classNotes/hypoelasticSolid.md.

See also
    Foam::sphMaterial
    Foam::solidPressureModel
    Foam::sphEffects::solidStress
    Foam::pressurePoisson

SourceFiles
    hypoelasticSolid.C

\*---------------------------------------------------------------------------*/

#ifndef sphMaterials_hypoelasticSolid_H
#define sphMaterials_hypoelasticSolid_H

#include "sphMaterial.H"
#include "dictionaryKeys.H"
#include "tensor.H"
#include "symmTensor.H"
#include "Pair.H"

namespace Foam
{
namespace sphMaterials
{

class hypoelasticSolid
:
    public sphMaterial
{
    scalar E_;
    scalar nu_;
    bool artificialStress_;
    scalar epsilon_;
    scalar n_;

public:

    TypeName("hypoelasticSolid");

    //- E and nu of the material's dictionary from any two of E, nu, K, G
    //  (FatalIOError naming the material if fewer are given, if one is
    //  not positive, or if a third disagrees)
    static Pair<scalar> elasticConstants
    (
        const word& name,
        const dictionary& dict
    );

    hypoelasticSolid(const word& name, const dictionary& dict);

    //- With E and nu (as elasticConstants gives them) read once
    hypoelasticSolid
    (
        const word& name,
        const dictionary& dict,
        const Pair<scalar>& Enu
    );

    virtual ~hypoelasticSolid() = default;

    virtual sphParticles::kindType kind() const { return sphParticles::SOLID; }

    scalar E() const { return E_; }
    scalar nu() const { return nu_; }

    virtual scalar shearModulus() const { return E_/(2*(1 + nu_)); }

    virtual scalar bulkModulus() const
    {
        return nu_ < 0.5 ? E_/(3*(1 - 2*nu_)) : 0;
    }

    //- The law: Jaumann rate of the deviatoric stress (eqs. 6-8 as
    //  corrected) of shear modulus G at velocity gradient gradU,
    //      dS/dt = 2 G dev(symm(gradU)) + S . omega^T + omega . S,
    //  omega = skew(gradU).  Static and inline: the solid's particle loop
    //  calls it with G from a plain array of the materials, looked up once
    static symmTensor jaumannRate
    (
        const symmTensor& S,
        const tensor& gradU,
        const scalar G
    )
    {
        const symmTensor epsDot(symm(gradU));
        const tensor omega(skew(gradU));
        const tensor St(S);
        // S . omega^T + omega . S, symmetric for symmetric S and skew omega
        return 2*G*dev(epsDot) + symm((St & omega.T()) + (omega & St));
    }

    //- Artificial stress (Gray et al. eqs. 20-24) on, its epsilon and n
    bool artificialStress() const { return artificialStress_; }
    scalar epsilon() const { return epsilon_; }
    scalar exponent() const { return n_; }

    virtual void describe(Ostream& os) const;

    virtual wordList keys() const
    {
        return joinKeys
        (
            sphMaterial::keys(), {"E", "nu", "K", "G", "artificialStress"}
        );
    }
};

} // End namespace sphMaterials
} // End namespace Foam

#endif
