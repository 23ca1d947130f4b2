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
Application
    Test-schemePreset

Description
    The scheme presets (entry scheme of sphProperties):
      - no entry is standard, which sets nothing;
      - seedPaper sets the seed paper's entries where the case has none
        (kernel, pressure gradient and level term, XSPH, the solids'
        configuration, gradient, hourglass control, clamp, pressure model
        and lambda), into the case's own XSPH and solidStress entries
        (found by type, whatever their name), and keeps every entry the
        case gives;
      - without a hypoelasticSolid material it adds no solidStress;
      - lambda only with the one pressure equation (not beside the
        case's own pressureModel equationOfState).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "schemePreset.H"
#include "IStringStream.H"
#include "testTools.H"

using namespace Foam;
using namespace Foam::testTools;

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    {
        dictionary d(IStringStream("materials { water { type newtonianFluid; } }")());
        const dictionary d0(d);
        autoPtr<schemePreset> p(schemePreset::New(d));
        DynamicList<string> set;
        p->apply(d, set);
        check(p->type() == "standard" && set.empty() && d == d0,
            "no scheme entry: standard, nothing set");
    }

    {
        dictionary d(IStringStream
        (
            "scheme seedPaper;"
            "kernel { type wendlandC2; }"
            "materials { water { type newtonianFluid; }"
            "  plate { type hypoelasticSolid; E 1e6; nu 0.3; } }"
            "effects { smooth { type XSPH; coefficient 0.3; }"
            "  solid { type solidStress; configuration reference; } }"
        )());
        autoPtr<schemePreset> p(schemePreset::New(d));
        DynamicList<string> set;
        p->apply(d, set);
        const dictionary& e = d.subDict("effects");
        check(p->type() == "seedPaper", "scheme seedPaper selected");
        check(d.subDict("kernel").get<word>("type") == "wendlandC2",
            "the case's kernel kept");
        check
        (
            d.subDict("pressure").get<word>("gradient") == "symmetric"
         && d.subDict("pressure").get<word>("levelTerm") == "none",
            "pressure: gradient symmetric, levelTerm none"
        );
        check
        (
            e.toc().size() == 2
         && e.subDict("smooth").get<scalar>("coefficient") == 0.3
         && e.subDict("smooth").get<scalar>("solidCoefficient") == 0.5,
            "the case's XSPH entry (named smooth) used: its coefficient kept,"
            " solidCoefficient 0.5 added"
        );
        const dictionary& s = e.subDict("solid");
        check
        (
            s.get<word>("configuration") == "reference"
         && s.get<word>("gradient") == "plain"
         && s.get<scalar>("hourglassControl") == 0
         && s.get<word>("clamp") == "zero"
         && s.get<word>("pressureModel") == "projection"
         && s.get<scalar>("ppeRelaxation") == 1.1,
            "the case's solidStress (named solid): configuration kept; plain,"
            " no hourglass control, clamp zero, projection, lambda 1.1 added"
        );
        check(set.size() == 8, fmt("8 entries set and logged (%g)", set.size()));
    }

    {
        dictionary d(IStringStream
        (
            "scheme seedPaper; materials { water { type newtonianFluid; } }"
        )());
        autoPtr<schemePreset> p(schemePreset::New(d));
        DynamicList<string> set;
        p->apply(d, set);
        const dictionary& e = d.subDict("effects");
        check
        (
            e.toc().size() == 1 && e.isDict("XSPH")
         && e.subDict("XSPH").get<scalar>("coefficient") == 0.5
         && d.subDict("kernel").get<word>("type") == "cubicSpline",
            "no solid: XSPH (0.5) and the cubic spline added, no solidStress"
        );
    }

    {
        dictionary d(IStringStream
        (
            "scheme seedPaper;"
            "materials { plate { type hypoelasticSolid; E 1e6; nu 0.3; } }"
            "effects { solidStress { pressureModel equationOfState; } }"
        )());
        autoPtr<schemePreset> p(schemePreset::New(d));
        DynamicList<string> set;
        p->apply(d, set);
        const dictionary& s = d.subDict("effects").subDict("solidStress");
        check
        (
            s.get<word>("pressureModel") == "equationOfState"
         && !s.found("ppeRelaxation") && s.get<word>("gradient") == "plain",
            "the case's pressureModel equationOfState kept, no lambda beside it"
        );
    }

    return finish("Test-schemePreset");
}


// ************************************************************************* //
