#include "particleFluidCoupling.H"
#include "entryChecks.H"

#include "fvm.H"
#include "fvMatrices.H"
#include "syncTools.H"
#include "zeroGradientFvPatchFields.H"
#include "mathematicalConstants.H"
#include "volPointInterpolation.H"

namespace Foam
{

const Enum<particleFluidCoupling::momentumModel>
particleFluidCoupling::momentumModelNames
({
    {momentumModel::A, "A"},
    {momentumModel::B, "B"},
});

const Enum<particleFluidCoupling::gasVelocityScheme>
particleFluidCoupling::gasVelocityNames
({
    {gasVelocityScheme::cell, "cell"},
    {gasVelocityScheme::cellPoint, "cellPoint"},
});

namespace
{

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
    scalar nu,
    const dem::System& dem
)
:
    mesh_(mesh),
    rho_(rho),
    minVoidage_(0.3),
    model_(momentumModel::B),
    gasVelocity_(gasVelocityScheme::cell),
    drag_(dragModel::New(couplingDict, rho, rho*nu)),
    search_(mesh),
    scheme_(voidageScheme::New(mesh, search_, couplingDict.subDict("voidage"), dem)),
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
    pressureForceFraction_(mesh.nCells(), 1),
    down_(gravityDirection(dem))
{
    readSettings(couplingDict);
}


void particleFluidCoupling::readSettings(const dictionary& dict)
{
    model_ = selectedEnum
    (
        momentumModelNames, "momentumModel", dict, momentumModel::B
    );
    gasVelocity_ = selectedEnum
    (
        gasVelocityNames, "gasVelocity", dict, gasVelocityScheme::cell
    );
    if (gasVelocity_ == gasVelocityScheme::cellPoint)
    {
        cellPoint_.reset(new cellPointInterpolator(mesh_));
    }
    const dictionary& v = dict.subDict("voidage");
    minVoidage_ = v.getOrDefault<scalar>("minimum", 0.3);
    if (!(minVoidage_ > 0 && minVoidage_ < 1))      // (nan fails too)
    {
        FatalIOErrorInFunction(v)
            << "entry 'minimum' = " << minVoidage_
            << " is outside (0, 1) (lower clamp of the void fraction)"
            << exit(FatalIOError);
    }
    Info<< "Coupling: voidage scheme ";
    scheme_->describe(Info);
    Info<< ", minimum " << minVoidage_ << ", momentum model "
        << momentumModelNames[model_] << ", gas velocity at the particles "
        << gasVelocityNames[gasVelocity_] << endl;
}


void particleFluidCoupling::locate(const dem::System& dem)
{
    const dem::ParticleStore& p = dem.particles();
    const dem::PeriodicBoundary& periodic = dem.periodic();
    const std::size_t n = p.nLocal;

    pairStart_.assign(1, 0);
    pairStart_.reserve(n + 1);
    pairs_.clear();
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

    for (std::size_t i = 0; i < n; ++i)
    {
        Eigen::Matrix3d rotation;
        const dem::Vec3 x = periodic.wrappedPoint(p.position[i], rotation);
        // A halo copy (parallel runs) is mapped by its owner.
        const label celli = p.isHalo(i) ? -2 : cells_.find(p.id[i], x);
        if (celli < 0)
        {
            nOutside_ += celli == -1;
            pairStart_.push_back(pairs_.size());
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

        scheme_->addWeights
        (
            periodic, p.position[i], p.radius[i], celli, rotation, pairs_
        );
        pairStart_.push_back(pairs_.size());
    }
    cells_.endPass();
    reduce(nMapped_, sumOp<label>());
    reduce(nOutside_, sumOp<label>());
    reduce(nLarger_, sumOp<label>());
    reduce(largestDiameter_, maxOp<scalar>());
    reduce(smallestCell_, minOp<scalar>());

    // (A scheme that averages over physical lengths is meant for such
    // cells: they are counted, not warned of.)
    if (nLarger_ > 0 && !warnedLarger_ && !scheme_->averagedExchange())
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
            solid[pairs_.cell[k]] += pairs_.weight[k]*particleVolume[i];
        }
    }

    reduce(particleVolume_, sumOp<scalar>());
    scalarField alpha(solid/volume);
    pressureVoidage_.primitiveFieldRef() = 1 - alpha;
    scheme_->average(alpha);
    // The solid fraction the gas's pressure term sees (voidageScheme.H)
    const scalarField pressureSolid
    (
        scheme_->averagedExchange() ? alpha : scalarField(solid/volume)
    );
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
    if (model_ == momentumModel::A || scheme_->averagedExchange())
    {
        pressureVoidage_.primitiveFieldRef() = eps;
    }
    else
    {
        // Model B's factor is the unaveraged mapped voidage (exact
        // reaction of the pressure-gradient force); clamped like eps.
        pressureVoidage_.primitiveFieldRef() =
            max(pressureVoidage_.primitiveField(), minVoidage_);
    }
    pressureVoidage_.correctBoundaryConditions();

    // Where the pressure term's voidage is clamped, the gas sees the solid
    // fraction 1 - minimum, not pressureSolid: its particles feel the
    // pressure-gradient force of the solid volume (1 - minimum) V_c the gas
    // sees, shared by volume, so that the two phases exchange equal and
    // opposite forces, clamped or not.
    pressureForceFraction_ = 1;
    nPressureClamped_ = 0;
    forAll(solid, celli)
    {
        if (1 - pressureSolid[celli] < minVoidage_)
        {
            pressureForceFraction_[celli] =
                (1 - minVoidage_)/pressureSolid[celli];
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
    const vectorField& Uc = gasVelocitySeen(U);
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
            const label c = pairs_.cell[k];
            gasVelocity += pairs_.weight[k]
               *(pairs_.rotation[k].transpose()*toVec3(Uc[c]));
            epsAt += pairs_.weight[k]*eps[c];
        }
        if (pointU.valid())
        {
            // The centre's cell is the first pair's (the centre scheme's
            // only one; for the divided scheme the centre is satellite 0),
            // its wrapped point in that pair's frame.
            const dem::Vec3 interpolated =
                pairs_.rotation[begin].transpose()*toVec3
                (
                    cellPoint_->interpolate
                    (
                        U.primitiveField(), pointU().primitiveField(),
                        pairs_.cell[begin],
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
            const label c = pairs_.cell[k];
            const vector v = toVector(pairs_.rotation[k]*p.velocity[i]);
            const vector offset =
                toVector(pairs_.rotation[k]*velocityOffset_[i]);
            coefficient[c] += pairs_.weight[k]*K;
            explicitForce[c] += pairs_.weight[k]*K*(v - offset);
            particleVelocity[c] += pairs_.weight[k]*particleVolume[i]*v;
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
    if (scheme_->averagedExchange())
    {
        scheme_->average(coefficient);
        scheme_->averageVector(explicitForce);
    }
    dragCoefficient_.correctBoundaryConditions();
    dragForceExplicit_.correctBoundaryConditions();
    particleVelocity_.correctBoundaryConditions();
}


const vectorField& particleFluidCoupling::gasVelocitySeen
(
    const volVectorField& U
)
{
    if (!scheme_->averagedExchange())
    {
        return U.primitiveField();
    }
    // The forces of a step and the next step's mapping see the same U: one
    // average for both. (Decided by all processors together: the average
    // is a collective solve.)
    if (returnReduce(averagedOf_ != U.primitiveField(), orOp<bool>()))
    {
        averagedOf_ = U.primitiveField();
        averagedU_ = U.primitiveField();
        scheme_->averageVector(averagedU_);
    }
    return averagedU_;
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
    const vectorField& seen = gasVelocitySeen(U);
    const vectorField& gradPc = gradP.primitiveField();

    // The pressure gradient the particles feel: s_c grad(p)_c (s_c the
    // pressureForceFraction), averaged when the gas's pressure term uses
    // the averaged voidage (voidageScheme.H)
    vectorField felt(pressureForceFraction_*gradPc);
    if (scheme_->averagedExchange())
    {
        scheme_->averageVector(felt);
    }

    // Particles' side: the share of each cell, w_ic (K_i (seen_c + o_i -
    // v_i) - V_i rho felt_c) in the cell's frame (v_i turned into it), is
    // what that cell's gas gives (seen = U, or G(U) when the exchange is
    // averaged); the particle gets the shares turned back into its own
    // frame. (Across a rotational cyclic face the frames differ, and only
    // the shares balance term by term.)
    vectorField toParticles(mesh_.nCells(), Zero);
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar volume =
            4.0/3.0*constant::mathematical::pi*pow3(p.radius[i]);
        dem::Vec3 force = dem::Vec3::Zero();
        for (label k = pairStart_[i]; k < pairStart_[i + 1]; ++k)
        {
            const label c = pairs_.cell[k];
            const Eigen::Matrix3d& toCell = pairs_.rotation[k];
            const dem::Vec3 share = pairs_.weight[k]
               *(
                    particleK_[i]
                   *(
                        toVec3(seen[c])
                      + toCell*(velocityOffset_[i] - p.velocity[i])
                    )
                  - volume*rho_*toVec3(felt[c])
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
        << " (relative: |sum of the two| over the larger), ";
    if (scheme_->averagedExchange())
    {
        // Across rotational cyclic faces the averaged horizontal vectors
        // are turned with the faces, so only the component along gravity
        // (the axis) balances to round-off there (voidageScheme.H).
        const scalar toP = momentumToParticles_ & down_;
        const scalar toG = momentumToGas_ & down_;
        const scalar along = max(mag(toP), mag(toG));
        os  << "along gravity "
            << (along > 0 ? mag(toP + toG)/along : 0)
            << "; averaged exchange (voidage scheme), balanced over the"
            << " mesh, not cell by cell";
    }
    else
    {
        os  << "worst cell " << worstCellImbalance_
            << " (relative: over the largest cell's rate)";
    }
    os  << endl;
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
