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
#include "solidPressureRows.H"
#ifdef _OPENMP
#include <omp.h>
#endif
#include <algorithm>

Foam::label Foam::solidPressureRows::assemble
(
    const sphParticles& particles,
    const scalarList& lambda,
    const neighbourList& nbrs,
    ppeAssembly& sys
)
{
    const label n = particles.size();
    const scalarField& m = particles.m();
    const scalarField& rho = particles.rho();
    const labelList& kind = particles.kind();
    const labelList& mat = particles.material();
    const ppeRows& row = sys.row;
    const boolList& pushed = sys.pushed;
    const bool known = sys.pSurface.size() == n;

    rows_.clear();
    for (label i = 0; i < n; ++i)
    {
        if
        (
            kind[i] == sphParticles::SOLID && !sys.boundary[i]
         && row.unknown(i)
        )
        {
            rows_.append(i);
        }
    }
    const label nSolid = rows_.size();
    if (nSolid == 0) return 0;
    entries_.resize(nSolid);
    bRow_.setSize(nSolid);

    #pragma omp parallel
    {
        #ifdef _OPENMP
        const label t = omp_get_thread_num();
        #pragma omp single
        {
            acc_.resize(omp_get_num_threads());
            mark_.resize(omp_get_num_threads());
            touched_.resize(omp_get_num_threads());
        }
        #else
        const label t = 0;
        acc_.resize(1);
        mark_.resize(1);
        touched_.resize(1);
        #endif
        std::vector<scalar>& acc = acc_[t];
        std::vector<label>& mark = mark_[t];
        std::vector<label>& touched = touched_[t];
        if (label(acc.size()) != n)
        {
            acc.assign(n, 0);
            mark.assign(n, -1);
        }

        #pragma omp for schedule(dynamic, 16)
        for (label s = 0; s < nSolid; ++s)
        {
            const label a = rows_[s];
            touched.clear();
            // Row += m_a w_b . a_b(p)
            auto addAcceleration = [&](const label b, const vector& wb)
            {
                forAcceleration
                (
                    particles, nbrs, sys, b,
                    [&](const label c, const vector& coef)
                    {
                        if (mark[c] != s)
                        {
                            mark[c] = s;
                            acc[c] = 0;
                            touched.push_back(c);
                        }
                        acc[c] += m[a]*(wb & coef);
                    }
                );
            };
            // w_b of eq. 30's pairs (all neighbours), the moved ones' part
            vector wa(Zero);
            for (label k = nbrs.begin(a); k < nbrs.end(a); ++k)
            {
                const label b = nbrs.nbr(k);
                const vector wb((m[b]/rho[b])*nbrs.gradW(k));
                wa -= wb;
                if (pushed[b]) addAcceleration(b, wb);
            }
            if (pushed[a]) addAcceleration(a, wa);

            // The unknowns' entries; the known pressures to the right side
            std::vector<std::pair<label, scalar>>& e = entries_[s];
            e.clear();
            bool hasDiag = false;
            scalar bk = 0;
            for (const label x : touched)
            {
                const scalar v = acc[x];
                mark[x] = -1;
                if (row.unknown(x))
                {
                    const bool diag = x == a;
                    hasDiag = hasDiag || diag;
                    e.push_back
                    (
                        std::make_pair(row[x], diag ? lambda[mat[a]]*v : v)
                    );
                }
                else if (known)
                {
                    bk -= v*sys.pSurface[x];
                }
            }
            if (!hasDiag) e.push_back(std::make_pair(row[a], scalar(0)));
            std::sort(e.begin(), e.end());
            bRow_[s] = bk;
        }
    }

    // The new matrix: the other rows as they are, these rebuilt
    const ppeMatrix& A0 = sys.A;
    const label nRows = A0.n();
    labelList rebuilt(nRows, -1);
    forAll(rows_, s) { rebuilt[row[rows_[s]]] = s; }
    A_.rowStart.setSize(nRows + 1);
    A_.rowStart[0] = 0;
    for (label r = 0; r < nRows; ++r)
    {
        const label len =
            rebuilt[r] >= 0
          ? label(entries_[rebuilt[r]].size())
          : A0.rowStart[r + 1] - A0.rowStart[r];
        A_.rowStart[r + 1] = A_.rowStart[r] + len;
    }
    A_.col.setSize(A_.rowStart[nRows]);
    A_.val.setSize(A_.rowStart[nRows]);
    #pragma omp parallel for schedule(static)
    for (label r = 0; r < nRows; ++r)
    {
        label q = A_.rowStart[r];
        if (rebuilt[r] >= 0)
        {
            for (const auto& cv : entries_[rebuilt[r]])
            {
                A_.col[q] = cv.first;
                A_.val[q] = cv.second;
                ++q;
            }
            sys.b[r] = bRow_[rebuilt[r]];
        }
        else
        {
            for (label k = A0.rowStart[r]; k < A0.rowStart[r + 1]; ++k, ++q)
            {
                A_.col[q] = A0.col[k];
                A_.val[q] = A0.val[k];
            }
        }
    }
    sys.A.rowStart.swap(A_.rowStart);
    sys.A.col.swap(A_.col);
    sys.A.val.swap(A_.val);

    return nSolid;
}


// ************************************************************************* //
