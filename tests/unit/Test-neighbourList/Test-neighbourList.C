/*---------------------------------------------------------------------------*\
Application
    Test-neighbourList

Description
    The cell-linked neighbour list against a brute-force O(N^2) search on
    random particles in 2D and 3D: the same pairs (as sets per particle),
    the same cached W and grad W (each kernel), and no self pairs.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphKernel.H"
#include "neighbourList.H"
#include "Random.H"
#include "testTools.H"
#include <map>

using namespace Foam;
using namespace Foam::testTools;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    // Rows against the brute force: rows whose neighbour set differs, self
    // pairs, largest W and grad W differences
    struct diff { label badRows = 0, self = 0; scalar W = 0, gradW = 0; };
    auto compare = [](const neighbourList& fast, const neighbourList& brute)
    {
        diff d;
        for (label a = 0; a < fast.size(); ++a)
        {
            std::map<label, label> bk;
            for (label q = brute.begin(a); q < brute.end(a); ++q) bk[brute.nbr(q)] = q;
            if (label(bk.size()) != fast.end(a) - fast.begin(a)) ++d.badRows;
            for (label q = fast.begin(a); q < fast.end(a); ++q)
            {
                const label b = fast.nbr(q);
                if (b == a) ++d.self;
                auto it = bk.find(b);
                if (it == bk.end()) { ++d.badRows; continue; }
                d.W = max(d.W, mag(fast.W(q) - brute.W(it->second)));
                d.gradW = max(d.gradW, mag(fast.gradW(q) - brute.gradW(it->second)));
            }
        }
        return d;
    };

    Random rnd(1234);
    for (const word kernelType : {"cubicSpline", "wendlandC2", "quinticSpline"})
    for (label nDim = 2; nDim <= 3; ++nDim)
    {
        dictionary d;
        d.add("type", kernelType);
        const scalar dx = 0.01;
        autoPtr<sphKernel> k(sphKernel::New(d, nDim, 1.3*dx));

        const label n = (nDim == 2 ? 3000 : 4000);
        const scalar L = (nDim == 2 ? 0.5 : 0.15);
        vectorField x(n);
        forAll(x, i)
        {
            x[i] = vector
            (
                L*rnd.sample01<scalar>(), L*rnd.sample01<scalar>(),
                nDim == 3 ? L*rnd.sample01<scalar>() : 0
            );
        }
        // a few exact duplicates and pairs at exactly the support radius
        x[1] = x[0];
        x[3] = x[2] + vector(k->support(), 0, 0);

        neighbourList fast(*k), brute(*k);
        fast.build(x, nDim);
        brute.buildBruteForce(x);

        check(fast.nPairs() == brute.nPairs(), std::to_string(nDim)
            + "D: same number of pairs (" + std::to_string(fast.nPairs())
            + " vs " + std::to_string(brute.nPairs()) + ")");

        const diff d0 = compare(fast, brute);
        check(d0.badRows == 0, std::to_string(nDim) + "D: every row holds the brute-force neighbours");
        check(d0.self == 0, std::to_string(nDim) + "D: no self pairs");
        // (the list's fill evaluates a row at once, sphKernel::evaluate;
        // the brute force pair by pair)
        check(d0.W == 0 && d0.gradW == 0, kernelType + " " + std::to_string(nDim) + "D: identical W and grad W");
        check(fast.end(0) - fast.begin(0) > 0, std::to_string(nDim) + "D: duplicate particles are neighbours");

        // Rebuilding after a move gives the same result as a fresh list
        // (more than half the skin of every kernel: a new cell search)
        x += vector(0.5*dx, -0.3*dx, 0);
        fast.build(x, nDim);
        brute.buildBruteForce(x);
        check(fast.nPairs() == brute.nPairs(), std::to_string(nDim) + "D: rebuild after a move");

        // Through the skin's modes.  The move above made a new search of a
        // skinned list that had served one build, so 19 bare searches are
        // left: builds 0-18 search without the skin, 19 with it, 20-24
        // (small moves) use its candidates, 25 and 26 (large moves) search
        // again, the second after a list that served one build, so 27-29
        // are bare again: 25 searches in 30 builds
        label bad = 0, searches0 = fast.nCandidateBuilds();
        for (label step = 0; step < 30; ++step)
        {
            const scalar amp = (step == 25 || step == 26) ? 1.0*dx : 0.02*dx;
            forAll(x, i)
            {
                x[i] += amp*vector
                (
                    rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5,
                    nDim == 3 ? rnd.sample01<scalar>() - 0.5 : 0
                );
            }
            fast.build(x, nDim);
            brute.buildBruteForce(x);
            const diff ds = compare(fast, brute);
            bad += ds.badRows + ds.self + (ds.W > 0) + (ds.gradW > 0);
        }
        const label searches = fast.nCandidateBuilds() - searches0;
        check
        (
            bad == 0 && searches == 25,
            kernelType + " " + std::to_string(nDim) + "D: 30 builds through"
            " the skinned and the bare searches match the brute force ("
          + std::to_string(bad) + " differences, "
          + std::to_string(searches) + " cell searches, expected 25)"
        );
    }

    return finish("Test-neighbourList");
}
