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
    Foam::schemePresets::seedPaper

Description
    The seed paper's scheme as written, with the misprints corrected as
    in doc/theory (the method notes): entries set wherever the case does
    not give them,

        kernel      { type cubicSpline; }                  (eq. 13)
        pressure    { gradient symmetric; levelTerm none; } (eqs. 30-33)
        effects
        {
            XSPH    { coefficient 0.5; solidCoefficient 0.5; }   (eq. 35)
            solidStress                      (a scene with a solid only)
            {
                configuration   current;     // pairs of the current
                                             // positions
                gradient        plain;       // eq. 16's strain rate and
                                             // eq. 27's stress divergence
                hourglassControl 0;
                clamp           zero;        // base particles fixed
                pressureModel   projection;  // one pressure equation
                ppeRelaxation   1.1;         // eq. 32's lambda (with
                                             // projection only)
            }
        }

    with the artificial stress of each hypoelasticSolid at its defaults
    (eqs. 20-24: epsilon 0.3, n 4, Gray et al.).  The paper gives no XSPH
    coefficient (0 <= xi <= 1); 0.5 is Monaghan's and Gray et al.'s.
    What the paper leaves to the implementer stays the solver's default
    (free-surface detection, walls and their no-penetration condition,
    the linear solver, the time step).

Usage
    \verbatim
    scheme      seedPaper;
    \endverbatim

    References:
    \verbatim
        The seed paper (doc/theory/scheme.md, its equations).
        Gray, J. P., Monaghan, J. J., Swift, R. P. (2001). SPH elastic
            dynamics. Comput. Methods Appl. Mech. Eng., 190, 6641-6662.
        Monaghan, J. J. (1989). On the problem of penetration in particle
            methods. J. Comput. Phys., 82, 1-15.
    \endverbatim

See also
    Foam::schemePreset
    Foam::sphEffects::XSPH
    Foam::sphEffects::solidStress

SourceFiles
    seedPaper.C

\*---------------------------------------------------------------------------*/

#ifndef schemePresets_seedPaper_H
#define schemePresets_seedPaper_H

#include "schemePreset.H"

namespace Foam
{
namespace schemePresets
{

class seedPaper
:
    public schemePreset
{
public:

    //- Runtime type information
    TypeName("seedPaper");

    explicit seedPaper(const dictionary&) {}

    virtual ~seedPaper() = default;

    virtual void apply(dictionary& sphDict, DynamicList<string>& set) const;

    virtual string description() const
    {
        return "the seed paper's scheme as written (method notes' corrections)";
    }
};

} // End namespace schemePresets
} // End namespace Foam

#endif

// ************************************************************************* //
