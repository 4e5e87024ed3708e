#include "voidageScheme.H"
#include "syncTools.H"
#include "cellLocation.H"

namespace Foam
{

defineTypeNameAndDebug(voidageScheme, 0);
defineRunTimeSelectionTable(voidageScheme, dictionary);


void particleWeights::addPart
(
    const meshSearch& search,
    const dem::PeriodicBoundary& periodic,
    const dem::Vec3& point,
    scalar partWeight,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    label first
)
{
    Eigen::Matrix3d pointRotation;
    const dem::Vec3 x = periodic.wrappedPoint(point, pointRotation);
    label c = findCellFrom(search, toVector(x), centreCell);
    if (c < 0)
    {
        c = centreCell;
        pointRotation = centreRotation;
    }
    label k = first;
    while (k < size() && cell[k] != c)
    {
        ++k;
    }
    if (k == size())
    {
        add(c, 0, pointRotation);
    }
    weight[k] += partWeight;
}


voidageScheme::voidageScheme
(
    const fvMesh& mesh,
    const meshSearch& search,
    label smoothingPasses
)
:
    mesh_(mesh),
    search_(search),
    smoothingPasses_(smoothingPasses)
{}


autoPtr<voidageScheme> voidageScheme::New
(
    const fvMesh& mesh,
    const meshSearch& search,
    const dictionary& dict,
    const dem::System& dem
)
{
    const word schemeType(dict.get<word>("scheme"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(schemeType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "entry 'scheme' = " << schemeType << " is not one of "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return autoPtr<voidageScheme>(cstrIter()(mesh, search, dict, dem));
}


label voidageScheme::readSmoothingPasses(const dictionary& dict)
{
    const label passes = dict.getOrDefault<label>("smoothingPasses", 0);
    if (passes < 0 || passes > 100)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'smoothingPasses' = " << passes
            << " is outside [0, 100]" << exit(FatalIOError);
    }
    return passes;
}


void voidageScheme::average(scalarField& alpha) const
{
    if (smoothingPasses_ == 0)
    {
        return;
    }
    const scalarField& volume = mesh_.V();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    const cellList& cells = mesh_.cells();

    // A face passes solid at the capacity of the smaller of its two cells'
    // shares, V/(2 nFaces). A coupled boundary face (cyclic, processor)
    // is seen from both sides, each side taking its own share of the same
    // exchange, so the solid moved balances across processors too.
    scalarField share(volume.size());
    forAll(share, celli)
    {
        share[celli] = volume[celli]/(2*cells[celli].size());
    }
    const label nInternal = mesh_.nInternalFaces();
    scalarList neighbourShare;
    syncTools::swapBoundaryCellList(mesh_, share, neighbourShare);

    for (label pass = 0; pass < smoothingPasses_; ++pass)
    {
        scalarField solidChange(alpha.size(), Zero);
        forAll(neighbour, facei)
        {
            const label a = owner[facei], b = neighbour[facei];
            const scalar moved =
                min(share[a], share[b])*(alpha[b] - alpha[a]);
            solidChange[a] += moved;
            solidChange[b] -= moved;
        }
        scalarList neighbourAlpha;
        syncTools::swapBoundaryCellList(mesh_, alpha, neighbourAlpha);
        for (const polyPatch& patch : mesh_.boundaryMesh())
        {
            if (!patch.coupled())
            {
                continue;
            }
            const labelUList& faceCells = patch.faceCells();
            forAll(faceCells, k)
            {
                const label a = faceCells[k];
                const label bFace = patch.start() + k - nInternal;
                solidChange[a] += min(share[a], neighbourShare[bFace])
                   *(neighbourAlpha[bFace] - alpha[a]);
            }
        }
        alpha += solidChange/volume;
    }
}

} // End namespace Foam
