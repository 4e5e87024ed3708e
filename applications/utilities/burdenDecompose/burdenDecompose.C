/*---------------------------------------------------------------------------*\
  burdenFoam: burdenDecompose

Description
    Decomposes a case's mesh for a parallel burdenFoam or burdenDemFoam run
    balanced on the particles, and writes it as constant/cellDecomposition
    for decomposePar's manual method:

        numberOfSubdomains  2;
        method              manual;
        manualCoeffs        { dataFile "cellDecomposition"; }
        burdenDecomposeCoeffs
        {
            method          azimuthal;  // or radial, bedRings, metis, ...
            particleWeight  20;         // cost of a particle against a cell
            origin          (0 0 0);    // azimuthal: the sector's axis
            axis            (0 0 1);
        }

    Why: the particles crowd in the bed at the bottom of the mesh, and a
    decomposition by cells alone (metis) puts the bed, and so nearly all
    of the DEM's work, on one processor. Each cell weighs
    1 + particleWeight n_c, n_c the particle centres in it, taken from the
    DEM state the run starts from: the start time's demState, else
    demProperties' initialState (none: cells only, for a pour).

    azimuthal: cells sorted by the azimuth of their centre about the axis
    and cut into wedges of equal weight. For a charge: the cuts are planes
    through the axis, so the stream and the heap it builds, where nearly
    all awake particles are, are shared between the processors (the
    tutorial's feed pipe sits in the middle of the sector, on the cut of
    two processors).

    radial: cells sorted by their distance from the axis and cut into
    rings of equal weight. For a packed bed in which every particle is
    awake (the gas stage): the cuts are short arcs that do not meet the
    cyclic faces, so each processor holds fewer halo copies and fewer
    processor faces than with wedges, whose cuts run the sector's whole
    radius and meet their neighbours again across the cyclic faces.

    bedRings: rings again, for the gas stage, but balanced on the cells
    and the particles at once: the cells that hold particles are cut into
    rings of equal particle numbers, and the others (the gas above the bed)
    are dealt out by radius so that every processor has as many cells.
    The coupled step's DEM and mapping then wait for no processor, nor
    does its gas solve, which radial's rings of equal weight leave with
    unequal cells (11,469 against 6,081 on the default burden).

    Any of OpenFOAM's decomposition methods takes the same weights
    instead.

    Whatever the method, every column of cells along the axis (the cells
    whose centres share a position across it) goes whole to one processor
    (the one holding most of its weight; bedRings deals out whole columns
    from the start): the diffusion voidage's layered deposit puts a
    particle's slabs in the cells above and below its centre, which must be
    on its processor. (A decomposition made by decomposePar alone may cut
    the columns; the coupled run then differs from the serial one where a
    slab lands beyond a processor face.)

Usage
    burdenDecompose [-time t]

\*---------------------------------------------------------------------------*/

#include "entryChecks.H"
#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "meshSearch.H"
#include "labelIOList.H"
#include "decompositionMethod.H"
#include "OSspecific.H"

#include "Simulation.H"

#include <algorithm>
#include <map>
#include <numeric>

using namespace Foam;

// The state the run will start from, or an empty name.
fileName startState(const Time& runTime)
{
    const fileName own = runTime.timePath()/"demState";
    if (isFile(own))
    {
        return own;
    }
    IOdictionary properties
    (
        IOobject
        (
            "demProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    if (!properties.found("initialState"))
    {
        return fileName();
    }
    fileName initial = properties.get<fileName>("initialState");
    initial.expand();
    return initial.isAbsolute() ? initial : runTime.path()/initial;
}


// The indices of key in ascending order of key (ties in index order).
std::vector<label> sortedBy(const std::vector<scalar>& key)
{
    std::vector<label> order(key.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](label a, label b) { return key[a] < key[b]; }
    );
    return order;
}


// Cells sorted by key and cut into nDomains runs of equal weight: each cell
// goes to the run whose share of the weight holds its middle.
labelList equalShares
(
    const std::vector<scalar>& key,
    const scalarField& weight,
    const label nDomains
)
{
    const std::vector<label> order = sortedBy(key);
    const scalar total = sum(weight);
    labelList domain(label(key.size()));
    scalar below = 0;
    for (const label celli : order)
    {
        const scalar middle = below + 0.5*weight[celli];
        domain[celli] = min(label(nDomains*middle/total), nDomains - 1);
        below += weight[celli];
    }
    return domain;
}


// bedRings over columns of cells (keepColumnsWhole): the columns holding
// particles (nParticles > 0) in rings of equal particle numbers, the others
// dealt out by key (radius) so that every domain has as many cells (a
// domain whose bed part has more keeps them and gets none); nCellsOf: the
// cells of each column.
labelList bedRings
(
    const std::vector<scalar>& key,
    const labelList& nParticles,
    const labelList& nCellsOf,
    const label nDomains
)
{
    std::vector<scalar> bedKey, gasKey;
    std::vector<label> bedCells, gasCells;
    DynamicList<scalar> weights;
    forAll(nParticles, celli)
    {
        if (nParticles[celli] > 0)
        {
            bedCells.push_back(celli);
            bedKey.push_back(key[celli]);
            weights.append(nParticles[celli]);
        }
        else
        {
            gasCells.push_back(celli);
            gasKey.push_back(key[celli]);
        }
    }
    const scalarField bedWeight(std::move(weights));

    labelList domain(nParticles.size(), -1);
    labelList nCells(nDomains, Zero);
    if (!bedCells.empty())
    {
        const labelList bedDomain = equalShares(bedKey, bedWeight, nDomains);
        forAll(bedDomain, k)
        {
            domain[bedCells[k]] = bedDomain[k];
            nCells[bedDomain[k]] += nCellsOf[bedCells[k]];
        }
    }
    const scalar target = scalar(sum(nCellsOf))/nDomains;
    label d = 0;
    for (const label k : sortedBy(gasKey))
    {
        const label n = nCellsOf[gasCells[k]];
        while (d < nDomains - 1 && nCells[d] + 0.5*n > target)
        {
            ++d;
        }
        domain[gasCells[k]] = d;
        nCells[d] += n;
    }
    return domain;
}


// The axis of the cylindrical methods (coeffs origin and axis, default
// the z axis through the origin) and two unit directions across it.
struct axisFrame
{
    point origin;
    vector axis;
    vector e1;
    vector e2;
};

axisFrame readAxisFrame(const dictionary& coeffs)
{
    axisFrame f;
    f.origin = coeffs.found("origin")
      ? finiteVector(coeffs, "origin") : point::zero;
    f.axis = coeffs.found("axis")
      ? unitDirection(coeffs, "axis") : vector(0, 0, 1);
    f.e1 = vector(1, 0, 0) - f.axis.x()*f.axis;
    if (mag(f.e1) < 0.1)
    {
        f.e1 = vector(0, 1, 0) - f.axis.y()*f.axis;
    }
    f.e1 /= mag(f.e1);
    f.e2 = f.axis ^ f.e1;
    return f;
}


// The column of every cell: the cells whose centres share a position
// across the axis (to 1e-9 of the mesh's size) form one; returns the
// number of columns.
label columnsAlongAxis
(
    const polyMesh& mesh,
    const axisFrame& frame,
    labelList& column
)
{
    const scalar grain = 1e-9*mag(mesh.bounds().span());
    std::map<std::pair<long long, long long>, label> index;
    const pointField& centres = mesh.cellCentres();
    column.setSize(centres.size());
    forAll(centres, celli)
    {
        const auto found = index.emplace
        (
            std::make_pair
            (
                std::llround((centres[celli] & frame.e1)/grain),
                std::llround((centres[celli] & frame.e2)/grain)
            ),
            label(index.size())
        );
        column[celli] = found.first->second;
    }
    return label(index.size());
}


// Every column goes whole to the domain that holds most of its weight: a
// deposit that cuts a particle into slabs along gravity (the diffusion
// voidage's layered deposit) then never meets a processor face between a
// particle's centre and its slabs.
void keepColumnsWhole
(
    const labelList& column,
    const label nColumns,
    const scalarField& weight,
    labelList& domain,
    const label nDomains
)
{
    List<scalarField> share(nColumns, scalarField(nDomains, Zero));
    forAll(column, celli)
    {
        share[column[celli]][domain[celli]] += weight[celli];
    }
    forAll(column, celli)
    {
        domain[celli] = findMax(share[column[celli]]);
    }
}


// Each cell centre's azimuth about the axis (coeffs origin and axis,
// measured from the x direction) or its distance from the axis.
std::vector<scalar> cylindricalKey
(
    const polyMesh& mesh,
    const axisFrame& frame,
    const bool azimuth
)
{
    const pointField& centres = mesh.cellCentres();
    std::vector<scalar> key(mesh.nCells());
    forAll(centres, celli)
    {
        const vector r = centres[celli] - frame.origin;
        key[celli] = azimuth
          ? std::atan2(r & frame.e2, r & frame.e1)
          : std::hypot(r & frame.e1, r & frame.e2);
    }
    return key;
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Writes constant/cellDecomposition, a decomposition balanced on the"
        " particles, for decomposePar's manual method"
    );
    argList::noParallel();
    #include "addTimeOptions.H"
    #include "setRootCase.H"
    #include "createTime.H"
    instantList times = runTime.times();
    const label startIndex = Time::findClosestTimeIndex
    (
        times, args.getOrDefault<scalar>("time", runTime.startTime().value())
    );
    if (startIndex >= 0)
    {
        runTime.setTime(times[startIndex], startIndex);
    }
    #include "createPolyMesh.H"

    IOdictionary decomposeDict
    (
        IOobject
        (
            "decomposeParDict", runTime.system(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    const label nDomains = decomposeDict.get<label>("numberOfSubdomains");
    const dictionary& coeffs =
        decomposeDict.subOrEmptyDict("burdenDecomposeCoeffs");
    checkKeywords(coeffs, {"method", "particleWeight", "origin", "axis"});
    const word method = coeffs.getOrDefault<word>("method", "azimuthal");
    const scalar particleWeight = coeffs.found("particleWeight")
      ? finiteScalar(coeffs, "particleWeight") : 20;
    if (nDomains < 1 || particleWeight < 0)
    {
        FatalIOErrorInFunction(decomposeDict)
            << "numberOfSubdomains = " << nDomains << " (allowed: >= 1) and"
            << " burdenDecomposeCoeffs/particleWeight = " << particleWeight
            << " (allowed: >= 0)" << exit(FatalIOError);
    }

    scalarField weight(mesh.nCells(), 1.0);
    labelList nInCell(mesh.nCells(), Zero);
    const fileName state = startState(runTime);
    label nParticles = 0, nOutside = 0;
    if (!state.empty())
    {
        meshSearch search(mesh);
        for (const dem::Vec3& x : dem::statePositions(state))
        {
            const label celli = search.findCell(point(x.x(), x.y(), x.z()));
            if (celli < 0)
            {
                ++nOutside;
                continue;
            }
            weight[celli] += particleWeight;
            ++nInCell[celli];
            ++nParticles;
        }
        Info<< "Particles of " << state << ": " << nParticles
            << " in the mesh, " << nOutside << " outside" << nl;
    }
    else
    {
        Info<< "No DEM state to start from: cells weigh alike" << nl;
    }

    const axisFrame frame = readAxisFrame(coeffs);
    labelList column;
    const label nColumns = columnsAlongAxis(mesh, frame, column);
    labelList domain;
    if (method == "bedRings")
    {
        const std::vector<scalar> radius = cylindricalKey(mesh, frame, false);
        std::vector<scalar> columnRadius(nColumns);
        labelList columnParticles(nColumns, Zero), columnCells(nColumns, Zero);
        forAll(column, celli)
        {
            columnRadius[column[celli]] = radius[celli];
            columnParticles[column[celli]] += nInCell[celli];
            ++columnCells[column[celli]];
        }
        const labelList columnDomain =
            bedRings(columnRadius, columnParticles, columnCells, nDomains);
        domain = labelList(column.size());
        forAll(column, celli)
        {
            domain[celli] = columnDomain[column[celli]];
        }
    }
    else if (method == "azimuthal" || method == "radial")
    {
        domain = equalShares
        (
            cylindricalKey(mesh, frame, method == "azimuthal"),
            weight,
            nDomains
        );
    }
    else
    {
        dictionary methodDict(decomposeDict);
        methodDict.set("method", method);
        autoPtr<decompositionMethod> decomposer =
            decompositionMethod::New(methodDict);
        domain = decomposer->decompose(mesh, mesh.cellCentres(), weight);
    }
    keepColumnsWhole(column, nColumns, weight, domain, nDomains);

    labelList domainCells(nDomains, Zero);
    labelList domainParticles(nDomains, Zero);
    forAll(domain, celli)
    {
        ++domainCells[domain[celli]];
        domainParticles[domain[celli]] += nInCell[celli];
    }
    Info<< "Method " << method << ", particle weight " << particleWeight
        << nl << "    processor  cells  particles" << nl;
    forAll(domainCells, proc)
    {
        Info<< "    " << proc << "  " << domainCells[proc] << "  "
            << domainParticles[proc] << nl;
    }

    labelIOList cellDecomposition
    (
        IOobject
        (
            "cellDecomposition", mesh.facesInstance(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        domain
    );
    cellDecomposition.write();
    Info<< "Wrote " << cellDecomposition.objectPath() << nl
        << "(decomposeParDict: method manual; manualCoeffs { dataFile"
        << " \"cellDecomposition\"; })" << nl << nl << "End" << nl;
    return 0;
}
