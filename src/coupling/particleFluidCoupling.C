#include "particleFluidCoupling.H"

#include "fvm.H"
#include "fvMatrices.H"
#include "syncTools.H"
#include "zeroGradientFvPatchFields.H"
#include "mathematicalConstants.H"
#include "volPointInterpolation.H"

namespace Foam
{

namespace
{

// Satellite points of the divided scheme, in units of the radius: the
// centre, then 14 directions (6 axes, 8 diagonals) at the middle radius
// (by volume) of each of two shells; 29 parts of equal volume.
const int nSatellites = 29;

std::vector<dem::Vec3> unitSatellites()
{
    std::vector<dem::Vec3> directions;
    for (int d = 0; d < 3; ++d)
    {
        for (const double sign : {-1.0, 1.0})
        {
            dem::Vec3 e = dem::Vec3::Zero();
            e[d] = sign;
            directions.push_back(e);
        }
    }
    for (const double x : {-1.0, 1.0})
    {
        for (const double y : {-1.0, 1.0})
        {
            for (const double z : {-1.0, 1.0})
            {
                directions.push_back(dem::Vec3(x, y, z).normalized());
            }
        }
    }
    std::vector<dem::Vec3> points{dem::Vec3::Zero()};
    for (const double shellMiddle : {8.0/29, 22.0/29})
    {
        const double r = std::cbrt(shellMiddle);
        for (const dem::Vec3& e : directions)
        {
            points.push_back(r*e);
        }
    }
    return points;
}

dem::Vec3 toVec3(const vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

// Of a coupling field: written only when `write`.
IOobject fieldIO(const fvMesh& mesh, const word& name, bool write)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::NO_READ,
        write ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    );
}

// Plain patches zero-gradient, constraint patches (cyclic, symmetry,
// empty) their own type.
const word& plainPatches = zeroGradientFvPatchScalarField::typeName;

} // namespace


particleFluidCoupling::particleFluidCoupling
(
    const fvMesh& mesh,
    const dictionary& couplingDict,
    scalar rho,
    scalar nu
)
:
    mesh_(mesh),
    rho_(rho),
    scheme_(voidageScheme::centre),
    smoothingPasses_(0),
    minVoidage_(0.3),
    model_(momentumModel::B),
    gasVelocity_(gasVelocityScheme::cell),
    drag_(dragModel::New(couplingDict, rho, rho*nu)),
    search_(mesh),
    cells_(search_),
    voidage_
    (
        fieldIO(mesh, "voidage", true), mesh,
        dimensionedScalar("one", dimless, 1.0), plainPatches
    ),
    pressureVoidage_
    (
        fieldIO(mesh, "pressureVoidage", false), mesh,
        dimensionedScalar("one", dimless, 1.0), plainPatches
    ),
    dragCoefficient_
    (
        fieldIO(mesh, "dragCoefficient", true), mesh,
        dimensionedScalar(dimDensity/dimTime, Zero), plainPatches
    ),
    dragForceExplicit_
    (
        fieldIO(mesh, "dragForceExplicit", false), mesh,
        dimensionedVector(dimForce/dimVolume, Zero), plainPatches
    ),
    particleVelocity_
    (
        fieldIO(mesh, "particleVelocity", true), mesh,
        dimensionedVector(dimVelocity, Zero), plainPatches
    ),
    nMapped_(0),
    nOutside_(0),
    particleVolume_(0),
    solidVolumeError_(0),
    nClamped_(0),
    clampedVolume_(0),
    minUnclampedVoidage_(1),
    nLarger_(0),
    largestDiameter_(0),
    smallestCell_(GREAT),
    nMappings_(0),
    nClampedMappings_(0),
    maxClamped_(0),
    lowestVoidage_(1),
    warnedLarger_(false),
    minRelaxationTime_(GREAT),
    momentumToParticles_(Zero),
    momentumToGas_(Zero),
    worstCellImbalance_(0),
    nPressureClamped_(0),
    pressureForceFraction_(mesh.nCells(), 1)
{
    readSettings(couplingDict);
}


void particleFluidCoupling::readSettings(const dictionary& dict)
{
    const word model = dict.getOrDefault<word>("momentumModel", "B");
    if (model == "A")
    {
        model_ = momentumModel::A;
    }
    else if (model != "B")
    {
        FatalIOErrorInFunction(dict)
            << "entry 'momentumModel' = " << model
            << " is not one of (A B)" << exit(FatalIOError);
    }

    const word gasVelocity = dict.getOrDefault<word>("gasVelocity", "cell");
    if (gasVelocity == "cellPoint")
    {
        gasVelocity_ = gasVelocityScheme::cellPoint;
        cellPoint_.reset(new cellPointInterpolator(mesh_));
    }
    else if (gasVelocity != "cell")
    {
        FatalIOErrorInFunction(dict)
            << "entry 'gasVelocity' = " << gasVelocity
            << " is not one of (cell cellPoint)" << exit(FatalIOError);
    }

    const dictionary& v = dict.subDict("voidage");
    const word scheme = v.get<word>("scheme");
    if (scheme == "divided")
    {
        scheme_ = voidageScheme::divided;
    }
    else if (scheme != "centre")
    {
        FatalIOErrorInFunction(v)
            << "entry 'scheme' = " << scheme
            << " is not one of (centre divided)" << exit(FatalIOError);
    }
    smoothingPasses_ = v.getOrDefault<label>("smoothingPasses", 0);
    if (smoothingPasses_ < 0 || smoothingPasses_ > 100)
    {
        FatalIOErrorInFunction(v)
            << "entry 'smoothingPasses' = " << smoothingPasses_
            << " is outside [0, 100]" << exit(FatalIOError);
    }
    minVoidage_ = v.getOrDefault<scalar>("minimum", 0.3);
    if (!(minVoidage_ > 0 && minVoidage_ < 1))      // (nan fails too)
    {
        FatalIOErrorInFunction(v)
            << "entry 'minimum' = " << minVoidage_
            << " is outside (0, 1) (lower clamp of the void fraction)"
            << exit(FatalIOError);
    }
    Info<< "Coupling: voidage scheme " << scheme << ", "
        << smoothingPasses_ << " smoothing passes, minimum " << minVoidage_
        << ", momentum model " << model << ", gas velocity at the particles "
        << gasVelocity << endl;
}


void particleFluidCoupling::locate(const dem::System& dem)
{
    static const std::vector<dem::Vec3> satellites = unitSatellites();

    const dem::ParticleStore& p = dem.particles();
    const dem::PeriodicBoundary& periodic = dem.periodic();
    const std::size_t n = p.nLocal;

    pairStart_.assign(1, 0);
    pairStart_.reserve(n + 1);
    pairCell_.clear();
    pairWeight_.clear();
    pairRotation_.clear();
    if (cellPoint_)
    {
        centrePoint_.resize(n);
    }
    nMapped_ = 0;
    nOutside_ = 0;
    nLarger_ = 0;
    largestDiameter_ = 0;
    smallestCell_ = GREAT;
    const scalarField& cellVolume = mesh_.V();

    // Satellites per cell of one particle (few cells: a short list)
    std::vector<std::pair<label, int>> counts;
    std::vector<Eigen::Matrix3d> countRotation;

    for (std::size_t i = 0; i < n; ++i)
    {
        Eigen::Matrix3d rotation;
        const dem::Vec3 x = periodic.wrappedPoint(p.position[i], rotation);
        // A halo copy (parallel runs) is mapped by its owner.
        const label celli = p.isHalo(i) ? -2 : cells_.find(p.id[i], x);
        if (celli < 0)
        {
            nOutside_ += celli == -1;
            pairStart_.push_back(label(pairCell_.size()));
            continue;
        }
        ++nMapped_;
        if (cellPoint_)
        {
            centrePoint_[i] = x;
        }
        const scalar cellSize = cbrt(cellVolume[celli]);
        if (2*p.radius[i] > cellSize)
        {
            ++nLarger_;
            largestDiameter_ = max(largestDiameter_, 2*p.radius[i]);
            smallestCell_ = min(smallestCell_, cellSize);
        }

        if (scheme_ == voidageScheme::centre)
        {
            pairCell_.push_back(celli);
            pairWeight_.push_back(1);
            pairRotation_.push_back(rotation);
        }
        else
        {
            counts.clear();
            countRotation.clear();
            for (const dem::Vec3& s : satellites)
            {
                Eigen::Matrix3d satelliteRotation;
                const dem::Vec3 xs = periodic.wrappedPoint
                (
                    p.position[i] + p.radius[i]*s, satelliteRotation
                );
                label cells = findCellFrom(search_, toVector(xs), celli);
                if (cells < 0)
                {
                    cells = celli;
                    satelliteRotation = rotation;
                }
                std::size_t k = 0;
                while (k < counts.size() && counts[k].first != cells)
                {
                    ++k;
                }
                if (k == counts.size())
                {
                    counts.push_back({cells, 0});
                    countRotation.push_back(satelliteRotation);
                }
                ++counts[k].second;
            }
            for (std::size_t k = 0; k < counts.size(); ++k)
            {
                pairCell_.push_back(counts[k].first);
                pairWeight_.push_back(scalar(counts[k].second)/nSatellites);
                pairRotation_.push_back(countRotation[k]);
            }
        }
        pairStart_.push_back(label(pairCell_.size()));
    }
    cells_.endPass();
    reduce(nMapped_, sumOp<label>());
    reduce(nOutside_, sumOp<label>());
    reduce(nLarger_, sumOp<label>());
    reduce(largestDiameter_, maxOp<scalar>());
    reduce(smallestCell_, minOp<scalar>());

    if (nLarger_ > 0 && !warnedLarger_)
    {
        WarningInFunction
            << nLarger_ << " particles are larger than their cells:"
            << " diameters up to " << largestDiameter_ << " m in cells down"
            << " to " << smallestCell_ << " m (cube root of the cell"
            << " volume). The void fraction of such cells is no local mean"
            << " (it jumps between cells and falls below the clamp); use"
            << " cells of 1.5-3 particle diameters with the divided scheme"
            << " and smoothing, or coarser cells. (Warned once; the log"
            << " counts them.)" << endl;
        warnedLarger_ = true;
    }
}


void particleFluidCoupling::smooth(scalarField& alpha) const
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


void particleFluidCoupling::map
(
    const dem::System& dem,
    const volVectorField& U
)
{
    locate(dem);

    const dem::ParticleStore& p = dem.particles();
    const std::size_t n = p.nLocal;
    const scalarField& volume = mesh_.V();

    // Solid volume per cell
    scalarField solid(mesh_.nCells(), Zero);
    particleVolume_ = 0;
    std::vector<scalar> particleVolume(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        particleVolume[i] =
            4.0/3.0*constant::mathematical::pi*pow3(p.radius[i]);
        if (pairStart_[i + 1] > pairStart_[i])
        {
            particleVolume_ += particleVolume[i];
        }
        for (label k = pairStart_[i]; k < pairStart_[i + 1]; ++k)
        {
            solid[pairCell_[k]] += pairWeight_[k]*particleVolume[i];
        }
    }

    reduce(particleVolume_, sumOp<scalar>());
    const scalarField alphaMapped(solid/volume);
    scalarField alpha(alphaMapped);
    pressureVoidage_.primitiveFieldRef() = 1 - alpha;
    smooth(alpha);
    solidVolumeError_ = particleVolume_ > 0
      ? mag(gSum(alpha*volume) - particleVolume_)/particleVolume_
      : 0;

    // Lower clamp
    scalarField& eps = voidage_.primitiveFieldRef();
    eps = 1 - alpha;
    nClamped_ = 0;
    clampedVolume_ = 0;
    minUnclampedVoidage_ = gMin(eps);
    forAll(eps, celli)
    {
        if (eps[celli] < minVoidage_)
        {
            ++nClamped_;
            clampedVolume_ += (minVoidage_ - eps[celli])*volume[celli];
            eps[celli] = minVoidage_;
        }
    }
    reduce(nClamped_, sumOp<label>());
    reduce(clampedVolume_, sumOp<scalar>());
    ++nMappings_;
    if (nClamped_ > 0)
    {
        if (nClampedMappings_ == 0)
        {
            WarningInFunction
                << "the void fraction fell below the clamp 'minimum' "
                << minVoidage_ << " in " << nClamped_ << " cells (lowest "
                << minUnclampedVoidage_ << "): the solid volume "
                << clampedVolume_ << " m^3 there is left out of continuity"
                << " and the drag. Particles packed denser than the clamp"
                << " allows, or cells too small for the particles. (Warned"
                << " once; the log counts the clamped cells each step.)"
                << endl;
        }
        ++nClampedMappings_;
        maxClamped_ = max(maxClamped_, nClamped_);
    }
    lowestVoidage_ = min(lowestVoidage_, minUnclampedVoidage_);
    voidage_.correctBoundaryConditions();
    if (model_ == momentumModel::A)
    {
        pressureVoidage_.primitiveFieldRef() = eps;
    }
    else
    {
        // Model B's factor is the unsmoothed mapped voidage (exact
        // reaction of the pressure-gradient force); clamped like eps.
        pressureVoidage_.primitiveFieldRef() =
            max(pressureVoidage_.primitiveField(), minVoidage_);
    }
    pressureVoidage_.correctBoundaryConditions();

    // Where the mapped voidage is clamped, the gas's pressure term sees the
    // solid fraction 1 - minimum, not the mapped solid/V_c: its particles
    // feel the pressure-gradient force of the solid volume (1 - minimum)
    // V_c the gas sees, shared by volume, so that the two phases exchange
    // equal and opposite forces in every cell, clamped or not.
    pressureForceFraction_ = 1;
    nPressureClamped_ = 0;
    forAll(solid, celli)
    {
        if (1 - alphaMapped[celli] < minVoidage_)
        {
            pressureForceFraction_[celli] =
                (1 - minVoidage_)*volume[celli]/solid[celli];
            ++nPressureClamped_;
        }
    }
    reduce(nPressureClamped_, sumOp<label>());

    // Drag coefficients at the particles, and their sums per cell
    scalarField& coefficient = dragCoefficient_.primitiveFieldRef();
    vectorField& explicitForce = dragForceExplicit_.primitiveFieldRef();
    vectorField& particleVelocity = particleVelocity_.primitiveFieldRef();
    coefficient = Zero;
    explicitForce = Zero;
    particleVelocity = Zero;
    particleK_.assign(n, 0);
    velocityOffset_.assign(n, dem::Vec3::Zero());
    minRelaxationTime_ = GREAT;
    const vectorField& Uc = U.primitiveField();
    tmp<pointVectorField> pointU;
    if (gasVelocity_ == gasVelocityScheme::cellPoint)
    {
        pointU = volPointInterpolation::New(mesh_).interpolate(U);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const label begin = pairStart_[i], end = pairStart_[i + 1];
        if (begin == end)
        {
            continue;
        }
        dem::Vec3 gasVelocity = dem::Vec3::Zero();
        scalar epsAt = 0;
        for (label k = begin; k < end; ++k)
        {
            const label c = pairCell_[k];
            gasVelocity += pairWeight_[k]
               *(pairRotation_[k].transpose()*toVec3(Uc[c]));
            epsAt += pairWeight_[k]*eps[c];
        }
        if (pointU.valid())
        {
            // The centre's cell is the first pair's (the centre scheme's
            // only one; for the divided scheme the centre is satellite 0),
            // its wrapped point in that pair's frame.
            const dem::Vec3 interpolated =
                pairRotation_[begin].transpose()*toVec3
                (
                    cellPoint_->interpolate
                    (
                        Uc, pointU().primitiveField(), pairCell_[begin],
                        toVector(centrePoint_[i])
                    )
                );
            velocityOffset_[i] = interpolated - gasVelocity;
            gasVelocity = interpolated;
        }
        const scalar slip = (gasVelocity - p.velocity[i]).norm();
        const scalar K = drag_->coefficient(epsAt, slip, 2*p.radius[i]);
        particleK_[i] = K;
        if (K > 0)
        {
            minRelaxationTime_ = min(minRelaxationTime_, p.mass[i]/K);
        }
        for (label k = begin; k < end; ++k)
        {
            const label c = pairCell_[k];
            const vector v = toVector(pairRotation_[k]*p.velocity[i]);
            const vector offset =
                toVector(pairRotation_[k]*velocityOffset_[i]);
            coefficient[c] += pairWeight_[k]*K;
            explicitForce[c] += pairWeight_[k]*K*(v - offset);
            particleVelocity[c] += pairWeight_[k]*particleVolume[i]*v;
        }
    }
    // The same on every processor: it sets the checks of the CFD step.
    reduce(minRelaxationTime_, minOp<scalar>());
    forAll(coefficient, celli)
    {
        coefficient[celli] /= volume[celli];
        explicitForce[celli] /= volume[celli];
        if (solid[celli] > 0)
        {
            particleVelocity[celli] /= solid[celli];
        }
    }
    dragCoefficient_.correctBoundaryConditions();
    dragForceExplicit_.correctBoundaryConditions();
    particleVelocity_.correctBoundaryConditions();
}


tmp<fvVectorMatrix> particleFluidCoupling::dragSource(volVectorField& U) const
{
    const dimensionedScalar rho("rho", dimDensity, rho_);
    return
        dragForceExplicit_/rho
      - fvm::Sp(dragCoefficient_/rho, U);
}


void particleFluidCoupling::setParticleForces
(
    dem::System& dem,
    const volVectorField& U,
    const volVectorField& gradP
)
{
    dem::ParticleStore& p = dem.particles();
    const std::size_t n = p.nLocal;
    if (n + 1 != pairStart_.size())
    {
        FatalErrorInFunction
            << "the DEM has " << n << " particles, the last mapping "
            << pairStart_.size() - 1 << ": map() must come first"
            << exit(FatalError);
    }
    const vectorField& Uc = U.primitiveField();
    const vectorField& gradPc = gradP.primitiveField();

    // Particles' side: the share of each cell, w_ic (K_i (U_c + o_i - v_i) -
    // s_c V_i rho grad(p)_c) in the cell's frame (v_i turned into it; s_c
    // the pressureForceFraction), is what that cell's gas gives; the
    // particle gets the shares turned back into its own frame. (Across a
    // rotational cyclic face the frames differ, and only the shares
    // balance term by term.)
    vectorField toParticles(mesh_.nCells(), Zero);
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar volume =
            4.0/3.0*constant::mathematical::pi*pow3(p.radius[i]);
        dem::Vec3 force = dem::Vec3::Zero();
        for (label k = pairStart_[i]; k < pairStart_[i + 1]; ++k)
        {
            const label c = pairCell_[k];
            const Eigen::Matrix3d& toCell = pairRotation_[k];
            const dem::Vec3 share = pairWeight_[k]
               *(
                    particleK_[i]
                   *(
                        toVec3(Uc[c])
                      + toCell*(velocityOffset_[i] - p.velocity[i])
                    )
                  - pressureForceFraction_[c]*volume*rho_*toVec3(gradPc[c])
                );
            toParticles[c] += toVector(share);
            force += toCell.transpose()*share;
        }
        p.externalForce[i] = force;
    }

    // Gas side per cell: the drag source and the reaction to the
    // pressure-gradient force ((1 - pressureVoidage) grad(p) of its
    // pressure term), N
    const vectorField toGas
    (
        (
            dragForceExplicit_.primitiveField()
          - dragCoefficient_.primitiveField()*Uc
          + rho_*(1 - pressureVoidage_.primitiveField())*gradPc
        )*mesh_.V()
    );
    momentumToParticles_ = gSum(toParticles);
    momentumToGas_ = gSum(toGas);
    const scalar largestCellRate =
        max(gMax(mag(toParticles)), gMax(mag(toGas)));
    worstCellImbalance_ = largestCellRate > 0
      ? gMax(mag(toParticles + toGas))/largestCellRate
      : 0;
}


void particleFluidCoupling::report(Ostream& os) const
{
    const scalar scale =
        max(mag(momentumToParticles_), mag(momentumToGas_));
    os  << "Coupling: " << nMapped_ << " particles mapped";
    if (nOutside_ > 0)
    {
        os  << " (" << nOutside_ << " outside the mesh)";
    }
    os  << ", volume " << particleVolume_ << " m^3, solid volume error "
        << solidVolumeError_ << ", voidage min "
        << gMin(voidage_.primitiveField()) << " (clamped cells "
        << nClamped_ << ", volume " << clampedVolume_ << " m^3; unsmoothed "
        << nPressureClamped_ << ")";
    if (nLarger_ > 0)
    {
        os  << ", " << nLarger_ << " particles larger than their cells";
    }
    os
        << ", particle relaxation time min " << minRelaxationTime_ << " s"
        << nl
        << "Coupling: momentum rate to particles " << momentumToParticles_
        << " N (over the next step), to gas " << momentumToGas_
        << " N, imbalance "
        << (scale > 0 ? mag(momentumToParticles_ + momentumToGas_)/scale : 0)
        << " (|sum of the two| over the larger), worst cell "
        << worstCellImbalance_ << " (over the largest cell's rate)" << endl;
}

void particleFluidCoupling::summary(Ostream& os) const
{
    os  << "Coupling summary: " << nMappings_ << " mappings, the void"
        << " fraction clamped (minimum " << minVoidage_ << ") in "
        << nClampedMappings_ << " of them, at most " << maxClamped_
        << " cells; lowest void fraction before the clamp " << lowestVoidage_
        << endl;
}

} // End namespace Foam
