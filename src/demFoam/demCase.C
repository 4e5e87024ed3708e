#include "demCase.H"

#include "InputError.H"
#include "entryChecks.H"
#include "TimeStep.H"
#include "VtkWriter.H"

#include "OSspecific.H"
#include "cyclicPolyPatch.H"
#include "unitConversion.H"
#include "sigFpe.H"

#include <cmath>
#include <fstream>
#include <sstream>

namespace Foam
{

namespace
{

dem::Vec3 toVec3(const vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

vector toVector(const dem::Vec3& v)
{
    return vector(v.x(), v.y(), v.z());
}

// Runs f; a dem::InputError from it becomes a FatalIOError on dict.
template<class F>
auto checked(const dictionary& dict, F f) -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const dem::InputError& e)
    {
        FatalIOErrorInFunction(dict) << e.what() << exit(FatalIOError);
        throw;
    }
}

dem::Material readMaterial(const word& name, const dictionary& d)
{
    checkKeywords
    (
        d,
        {
            "wall", "rigid", "density", "poissonRatio", "shearModulus",
            "youngsModulus", "restitution", "slidingFriction",
            "rollingFriction"
        }
    );
    dem::Material m;
    m.name = name;
    m.wall = d.lookupOrDefault<bool>("wall", false);
    m.rigid = d.lookupOrDefault<bool>("rigid", false);
    if (m.rigid && !m.wall)
    {
        FatalIOErrorInFunction(d)
            << "entry 'rigid': only a wall material can be rigid (add"
            << " 'wall true;')" << exit(FatalIOError);
    }
    // (a wall's density is not used)
    if (!m.wall || d.found("density"))
    {
        m.density = finiteScalar(d, "density");
    }
    if (m.rigid)
    {
        for (const word key : {"shearModulus", "youngsModulus", "poissonRatio"})
        {
            if (d.found(key))
            {
                FatalIOErrorInFunction(d)
                    << "entry '" << key << "': a rigid wall has no elastic"
                    << " property (its contacts take the particle's alone)"
                    << exit(FatalIOError);
            }
        }
    }
    else
    {
        m.poissonRatio = finiteScalar(d, "poissonRatio");
        if (d.found("shearModulus"))
        {
            m.shearModulus = finiteScalar(d, "shearModulus");
        }
        else
        {
            // (checked as given: a negative E is named as E, not as G)
            const scalar youngs = positiveScalar(d, "youngsModulus");
            m.shearModulus = youngs/(2*(1 + m.poissonRatio));
        }
    }
    m.restitution = finiteScalar(d, "restitution");
    m.slidingFriction = finiteScalar(d, "slidingFriction");
    m.rollingFriction = finiteScalar(d, "rollingFriction");
    // Validation names the entry of this file (range errors).
    checked(d, [&]() { m.validate(d.name()); return 0; });
    return m;
}


dem::InsertionRegion readRegion(const dictionary& d)
{
    dem::InsertionRegion r;
    const word type = d.get<word>("type");
    if (type == "box")
    {
        checkKeywords(d, {"type", "lower", "upper"});
        r.shape = dem::InsertionRegion::Shape::box;
        r.lower = toVec3(finiteVector(d, "lower"));
        r.upper = toVec3(finiteVector(d, "upper"));
        if ((r.upper - r.lower).minCoeff() <= 0)
        {
            FatalIOErrorInFunction(d)
                << "entry 'upper' must exceed 'lower' in every component"
                << exit(FatalIOError);
        }
    }
    else if (type == "cylinder")
    {
        checkKeywords(d, {"type", "base", "axis", "radius", "length"});
        r.shape = dem::InsertionRegion::Shape::cylinder;
        r.base = toVec3(finiteVector(d, "base"));
        r.axis = toVec3(unitDirection(d, "axis"));
        r.radius = positiveScalar(d, "radius");
        r.length = positiveScalar(d, "length");
    }
    else
    {
        FatalIOErrorInFunction(d)
            << "entry 'type' = " << type << " is not one of (box cylinder)"
            << exit(FatalIOError);
    }
    return r;
}

// An inserter of demProperties insertion; its region must lie in the
// domain, and its speed within maxImpactSpeed (the step is chosen for it).
dem::Inserter readInserter
(
    const word& name,
    const dictionary& d,
    const std::vector<dem::SizeClass>& classes,
    double maxImpactSpeed,
    const dem::Vec3& domainLower,
    const dem::Vec3& domainUpper
)
{
    checkKeywords
    (
        d,
        {
            "region", "massFlowRate", "startTime", "endTime", "velocity",
            "seed", "interval"
        }
    );
    const dem::InsertionRegion region = readRegion(d.subDict("region"));
    dem::Vec3 lower, upper;
    region.bounds(lower, upper);
    if ((lower.array() < domainLower.array()).any()
     || (upper.array() > domainUpper.array()).any())
    {
        FatalIOErrorInFunction(d.subDict("region"))
            << "the insertion region (" << toVector(lower) << ") .. ("
            << toVector(upper) << ") is not inside the domain box ("
            << toVector(domainLower) << ") .. (" << toVector(domainUpper)
            << "): its particles would leave the domain at once"
            << exit(FatalIOError);
    }
    const vector velocity = finiteVector(d, "velocity");
    if (mag(velocity) > maxImpactSpeed)
    {
        FatalIOErrorInFunction(d)
            << "entry 'velocity' = " << velocity << " (" << mag(velocity)
            << " m/s) exceeds maxImpactSpeed " << maxImpactSpeed
            << " m/s, for which the time step is chosen: raise"
            << " maxImpactSpeed, or insert slower" << exit(FatalIOError);
    }
    const scalar startTime =
        d.found("startTime") ? finiteScalar(d, "startTime") : 0;
    const scalar endTime =
        d.found("endTime") ? finiteScalar(d, "endTime") : GREAT;
    if (!(endTime > startTime))
    {
        FatalIOErrorInFunction(d)
            << "entry 'endTime' = " << endTime << " must exceed 'startTime' = "
            << startTime << exit(FatalIOError);
    }
    const label seed = d.lookupOrDefault<label>("seed", 1);
    if (seed < 0)
    {
        FatalIOErrorInFunction(d)
            << "entry 'seed' = " << seed << " must be >= 0" << exit(FatalIOError);
    }
    const scalar interval = d.found("interval")
      ? scalarInRange(d, "interval", 0, GREAT, "[0, inf) s") : 0;
    return dem::Inserter
    (
        name, region, classes, positiveScalar(d, "massFlowRate"), startTime,
        endTime, toVec3(velocity), std::uint64_t(seed), interval
    );
}


// An STL's vertices far outside the domain are most likely in millimetres
// (CAD's unit) where the case is in metres.
void checkStlScale
(
    const dem::TriangleMeshWall& mesh,
    const dictionary& d,
    const fileName& file,
    const dem::Vec3& domainLower,
    const dem::Vec3& domainUpper
)
{
    const dem::Vec3 size = domainUpper - domainLower;
    const dem::Vec3 below = domainLower - mesh.boundingBoxMin();
    const dem::Vec3 above = mesh.boundingBoxMax() - domainUpper;
    if (below.maxCoeff() > 10*size.maxCoeff() || above.maxCoeff() > 10*size.maxCoeff())
    {
        FatalIOErrorInFunction(d)
            << "entry 'file': " << file << " spans ("
            << toVector(mesh.boundingBoxMin()) << ") .. ("
            << toVector(mesh.boundingBoxMax()) << "), more than ten times"
            << " the domain's size outside the domain box: is it in"
            << " millimetres? The case is in metres (surfaceTransformPoints"
            << " -scale 0.001 converts an STL)" << exit(FatalIOError);
    }
}

// constant/demProperties, parsed with the floating-point trap off: an entry
// that evaluates to inf or nan (1e400, #eval{ sqrt(-1.0) }) then reaches
// the entry checks, which name it, instead of ending the parse in a trap.
IOdictionary readProperties(const Time& runTime)
{
    sigFpe::ignore untrapped;
    return IOdictionary
    (
        IOobject
        (
            "demProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
}

// The DEM's sector must be the gas mesh's: a cyclic patch pair that turns by
// another angle than the periodic entry's sectors would put the particles'
// images elsewhere than the gas's.
void checkSectorAngle
(
    const polyMesh& mesh,
    const dem::PeriodicBoundary& periodic,
    const dictionary& dict
)
{
    scalar meshAngle = -1;
    word patchName;
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        const cyclicPolyPatch* cyclic = isA<cyclicPolyPatch>(patch);
        if (cyclic && !cyclic->parallel() && cyclic->forwardT().size())
        {
            const tensor& T = cyclic->forwardT()[0];
            meshAngle = std::acos(max(-1.0, min(1.0, 0.5*(tr(T) - 1))));
            patchName = patch.name();
        }
    }
    reduce(meshAngle, maxOp<scalar>());
    if (meshAngle < 0)
    {
        return;         // no rotational cyclic patch (on any processor)
    }
    const bool sector =
        periodic.kind() == dem::PeriodicBoundary::Kind::rotational;
    if (!sector || std::abs(periodic.sectorAngle() - meshAngle) > 1e-6)
    {
        FatalIOErrorInFunction(dict)
            << "the mesh's cyclic patches (" << patchName << ") turn by "
            << radToDeg(meshAngle) << " deg, but entry 'periodic' gives "
            << (sector ? radToDeg(periodic.sectorAngle()) : 0)
            << " deg: the DEM's sector must be the mesh's (periodic"
            << " { type rotational; sectors "
            << std::round(2*constant::mathematical::pi/meshAngle)
            << "; })" << exit(FatalIOError);
    }
}

} // namespace


demCase::demCase(const Time& runTime, const polyMesh* mesh, bool coupled)
:
    runTime_(runTime),
    properties_(readProperties(runTime)),
    writeVtk_(true),
    rayleighTime_(0),
    contactTime_(0),
    springLimit_(0),
    restitutionLimit_(0),
    impactSpeed_(0),
    wallClockStart_(std::chrono::steady_clock::now()),
    lastReport_{0, runTime.value(), 0, 0, 0}
{
    if (mesh)
    {
        cloud_.reset(new demCloud(*mesh, "particles"));
    }
    if (Pstream::parRun())
    {
        if (!mesh)
        {
            FatalErrorInFunction
                << "a parallel DEM run needs the decomposed mesh"
                << " (processorN/constant/polyMesh): its particles are"
                << " owned by the processor whose cells hold them"
                << exit(FatalError);
        }
        communicator_.reset(new pstreamCommunicator());
        partition_.reset(new meshPartition(*mesh));
    }
    read();
    if (mesh)
    {
        checkSectorAngle(*mesh, simulation_->system().periodic(), properties_);
    }
    if (Pstream::parRun())
    {
        if (!coupled && wedgeBalance_)
        {
            const pstreamCommunicator& comm = *communicator_;
            wedges_.reset
            (
                new dem::BalancedWedges
                (
                    simulation_->system().periodic(),
                    Pstream::myProcNo(), Pstream::nProcs(),
                    [&comm]() { return comm.busySeconds(); },
                    *wedgeBalance_
                )
            );
        }
        dem::Partition& owner =
            wedges_ ? static_cast<dem::Partition&>(*wedges_) : *partition_;
        decomposition_.reset(new dem::Decomposition(*communicator_, owner));
        Info<< "DEM: particles owned by "
            << (wedges_ ? "azimuthal wedges that follow the load" : "the processors' cells")
            << nl << endl;
    }
    simulation_->setDecomposition(decomposition_.get());
    restart();
    lastReport_.time = simulation_->system().time();
    lastReport_.steps = simulation_->system().stepCount();
    lastReport_.rebuilds = simulation_->system().nRebuilds();
}


void demCase::readDecomposition()
{
    const dem::PeriodicBoundary& periodic = simulation_->system().periodic();
    const bool sector =
        periodic.kind() == dem::PeriodicBoundary::Kind::rotational;
    const dictionary empty;
    const dictionary& d = properties_.found("decomposition")
      ? properties_.subDict("decomposition") : empty;
    checkKeywords(d, {"method", "balanceInterval", "sleepingWeight"});
    const word method =
        d.lookupOrDefault<word>("method", sector ? "balancedWedges" : "cells");
    if (method == "cells")
    {
        return;
    }
    if (method != "balancedWedges")
    {
        FatalIOErrorInFunction(d)
            << "entry 'method' = " << method
            << " is not one of (balancedWedges cells)" << exit(FatalIOError);
    }
    if (!sector)
    {
        FatalIOErrorInFunction(d)
            << "entry 'method' = balancedWedges needs a rotational periodic"
            << " sector (entry 'periodic')" << exit(FatalIOError);
    }
    dem::WedgeBalance balance;
    balance.interval =
        d.lookupOrDefault<label>("balanceInterval", balance.interval);
    if (balance.interval < 1)
    {
        FatalIOErrorInFunction(d)
            << "entry 'balanceInterval' = " << balance.interval
            << " must be >= 1" << exit(FatalIOError);
    }
    if (d.found("sleepingWeight"))
    {
        balance.sleepingWeight =
            scalarInRange(d, "sleepingWeight", 0, 1, "[0, 1]");
    }
    wedgeBalance_ = balance;
}


void demCase::read()
{
    const dictionary& dict = properties_;
    checkKeywords
    (
        dict,
        {
            "gravity", "timeStep", "maxImpactSpeed", "skin", "materials",
            "interactions", "sizeClasses", "walls", "periodic", "insertion",
            "sleep", "sinks", "domain", "writeVtk", "reachHorizonSteps",
            "decomposition", "initialState"
        },
        true
    );

    // Domain: a particle whose centre leaves it other than through a sink
    // stops the run.
    const dictionary& domain = dict.subDict("domain");
    checkKeywords(domain, {"lower", "upper"});
    const dem::Vec3 domainLower = toVec3(finiteVector(domain, "lower"));
    const dem::Vec3 domainUpper = toVec3(finiteVector(domain, "upper"));
    if ((domainUpper - domainLower).minCoeff() <= 0)
    {
        FatalIOErrorInFunction(domain)
            << "entry 'upper' must exceed 'lower' in every component"
            << " (the domain box is empty or inverted)" << exit(FatalIOError);
    }

    // Materials
    std::vector<dem::Material> materials;
    const dictionary& materialsDict = dict.subDict("materials");
    for (const entry& e : materialsDict)
    {
        if (e.isDict())
        {
            materials.push_back(readMaterial(e.keyword(), e.dict()));
        }
    }
    std::vector<dem::InteractionOverride> overrides;
    if (dict.found("interactions"))
    {
        for (const entry& e : dict.subDict("interactions"))
        {
            const dictionary& d = e.dict();
            checkKeywords
            (
                d,
                {"materials", "restitution", "slidingFriction", "rollingFriction"}
            );
            const wordList pair = d.get<wordList>("materials");
            if (pair.size() != 2)
            {
                FatalIOErrorInFunction(d)
                    << "entry 'materials' must name two materials"
                    << exit(FatalIOError);
            }
            dem::InteractionOverride o;
            o.materialA = pair[0];
            o.materialB = pair[1];
            o.restitution = d.found("restitution") ? finiteScalar(d, "restitution") : -1;
            o.slidingFriction =
                d.found("slidingFriction") ? finiteScalar(d, "slidingFriction") : -1;
            o.rollingFriction =
                d.found("rollingFriction") ? finiteScalar(d, "rollingFriction") : -1;
            overrides.push_back(o);
        }
    }
    dem::MaterialTable table = checked
    (
        materialsDict,
        [&]()
        {
            return dem::MaterialTable(materials, overrides, dict.name());
        }
    );
    auto materialIndex = [&](const dictionary& d)
    {
        const word name = d.get<word>("material");
        const int index = table.index(name);
        if (index < 0)
        {
            FatalIOErrorInFunction(d)
                << "entry 'material' = " << name
                << " is not defined in 'materials'" << exit(FatalIOError);
        }
        return index;
    };

    // Size classes
    double massFractionSum = 0;
    double maxRadius = 0;
    for (const entry& e : dict.subDict("sizeClasses"))
    {
        const dictionary& d = e.dict();
        checkKeywords(d, {"diameter", "massFraction", "material"});
        dem::SizeClass c;
        c.name = e.keyword();
        c.diameter = positiveScalar(d, "diameter");
        c.massFraction = scalarInRange(d, "massFraction", 0, 1, "[0, 1]");
        c.material = materialIndex(d);
        if (table.material(c.material).wall)
        {
            FatalIOErrorInFunction(d)
                << "entry 'material' names the wall material "
                << table.material(c.material).name << exit(FatalIOError);
        }
        massFractionSum += c.massFraction;
        maxRadius = std::max(maxRadius, 0.5*c.diameter);
        sizeClasses_.push_back(c);
    }
    if (sizeClasses_.empty() || std::abs(massFractionSum - 1) > 1e-6)
    {
        FatalIOErrorInFunction(dict.subDict("sizeClasses"))
            << "the mass fractions add up to " << massFractionSum
            << ", not 1" << exit(FatalIOError);
    }

    // Walls
    dem::WallSet walls;
    if (dict.found("walls"))
    {
        for (const entry& e : dict.subDict("walls"))
        {
            const dictionary& d = e.dict();
            const word type = d.get<word>("type");
            const int material = materialIndex(d);
            if (type == "plane")
            {
                checkKeywords(d, {"type", "point", "normal", "material"});
                walls.addPlane
                (
                    {
                        toVec3(finiteVector(d, "point")),
                        toVec3(unitDirection(d, "normal"))
                    },
                    material, e.keyword()
                );
            }
            else if (type == "cylinder" || type == "cone")
            {
                if (type == "cylinder")
                {
                    checkKeywords
                    (
                        d,
                        {
                            "type", "origin", "axis", "radius", "extent",
                            "inside", "material"
                        }
                    );
                }
                else
                {
                    checkKeywords
                    (
                        d,
                        {
                            "type", "apex", "axis", "halfAngle", "extent",
                            "inside", "material"
                        }
                    );
                }
                const vector2D extent = d.get<vector2D>("extent");
                if (!(std::isfinite(extent.x()) && std::isfinite(extent.y())
                   && extent.y() > extent.x()))
                {
                    FatalIOErrorInFunction(d)
                        << "entry 'extent' (sMin sMax) needs sMax > sMin"
                        << exit(FatalIOError);
                }
                const dem::Vec3 axis = toVec3(unitDirection(d, "axis"));
                const bool inside = d.get<bool>("inside");
                if (type == "cylinder")
                {
                    walls.addCylinder
                    (
                        {
                            toVec3(finiteVector(d, "origin")), axis,
                            positiveScalar(d, "radius"), extent.x(), extent.y(),
                            inside
                        },
                        material, e.keyword()
                    );
                }
                else
                {
                    const scalar halfAngle =
                        scalarInRange(d, "halfAngle", 0.1, 89.9, "[0.1, 89.9] deg");
                    walls.addCone
                    (
                        {
                            toVec3(finiteVector(d, "apex")), axis,
                            halfAngle*M_PI/180, extent.x(), extent.y(),
                            inside
                        },
                        material, e.keyword()
                    );
                }
            }
            else if (type == "stl")
            {
                checkKeywords(d, {"type", "file", "material"});
                fileName file = d.get<fileName>("file");
                file.expand();
                if (!file.isAbsolute())
                {
                    file = runTime_.globalPath()/file;
                }
                dem::TriangleMeshWall mesh = checked
                (
                    d,
                    [&]() { return dem::TriangleMeshWall::readStl(file); }
                );
                checkStlScale(mesh, d, file, domainLower, domainUpper);
                walls.addMesh(std::move(mesh), maxRadius, material, e.keyword());
            }
            else
            {
                FatalIOErrorInFunction(d)
                    << "entry 'type' = " << type
                    << " is not one of (plane cylinder cone stl)"
                    << exit(FatalIOError);
            }
        }
    }

    // Periodicity
    dem::PeriodicBoundary periodic;
    if (dict.found("periodic"))
    {
        const dictionary& d = dict.subDict("periodic");
        const word type = d.get<word>("type");
        if (type == "rotational")
        {
            checkKeywords
            (
                d, {"type", "origin", "axis", "zeroDirection", "sectors"}
            );
            // A scalar entry, so that #eval{ 360/$sectorAngle } works.
            const scalar sectorsValue = finiteScalar(d, "sectors");
            const label sectors = label(std::round(sectorsValue));
            if (sectors < 2 || std::abs(sectorsValue - sectors) > 1e-9)
            {
                FatalIOErrorInFunction(d)
                    << "entry 'sectors' = " << sectorsValue
                    << " must be a whole number >= 2 (sector angle"
                    << " 360/sectors <= 180 deg)"
                    << exit(FatalIOError);
            }
            periodic = dem::PeriodicBoundary::rotational
            (
                toVec3(finiteVector(d, "origin")),
                toVec3(unitDirection(d, "axis")),
                toVec3(unitDirection(d, "zeroDirection")),
                int(sectors)
            );
        }
        else if (type == "translational")
        {
            checkKeywords(d, {"type", "lower", "upper", "periodic"});
            const List<bool> flags = d.get<List<bool>>("periodic");
            if (flags.size() != 3)
            {
                FatalIOErrorInFunction(d)
                    << "entry 'periodic' needs three flags (x y z)"
                    << exit(FatalIOError);
            }
            periodic = dem::PeriodicBoundary::translational
            (
                toVec3(finiteVector(d, "lower")),
                toVec3(finiteVector(d, "upper")),
                {{flags[0], flags[1], flags[2]}}
            );
        }
        else if (type != "none")
        {
            FatalIOErrorInFunction(d)
                << "entry 'type' = " << type
                << " is not one of (none rotational translational)"
                << exit(FatalIOError);
        }
    }

    // Time step: the library's rule (TimeStep.H), refused above its limit
    double smallest = sizeClasses_[0].diameter;
    for (const dem::SizeClass& c : sizeClasses_)
    {
        smallest = std::min(smallest, c.diameter);
    }
    impactSpeed_ = positiveScalar(dict, "maxImpactSpeed");
    const dem::StepRule rule = dem::stepRule(table, sizeClasses_, impactSpeed_);
    rayleighTime_ = rule.rayleighTime;
    contactTime_ = rule.contactTime;
    springLimit_ = rule.springLimit;
    springPair_ = rule.springPair;
    restitutionLimit_ = rule.restitutionLimit;
    restitutionPair_ = rule.restitutionPair;
    const double dtLimit = rule.stableLimit;
    double dt = rule.defaultStep;
    if (dict.found("timeStep"))
    {
        // "auto" or a number of seconds
        ITstream& is = dict.lookup("timeStep");
        const token first(is);
        if (!(first.isWord() && first.wordToken() == "auto"))
        {
            dt = positiveScalar(dict, "timeStep");
        }
    }
    // (a step a million times below the limit is a typo: a second of
    // simulated time would take over 1e10 steps)
    if (dt < dem::minStepFraction*dtLimit)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'timeStep' = " << dt << " s is below the allowed range ["
            << dem::minStepFraction*dtLimit << ", " << dtLimit << "] s (1e-6 of"
            << " the stable limit, and the limit)" << exit(FatalIOError);
    }
    if (dt > dtLimit)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'timeStep' = " << dt << " s is unstable: the limit is "
            << dtLimit << " s (" << 100*dem::maxRayleighFraction
            << "% of the Rayleigh time " << rayleighTime_ << " s of the "
            << smallest << " m particles, a fifth of the Hertz contact "
            << "time " << contactTime_ << " s at maxImpactSpeed "
            << impactSpeed_ << " m/s, and the spring stability limit "
            << springLimit_ << " s of " << springPair_.c_str() << ")"
            << exit(FatalIOError);
    }
    if (dt > restitutionLimit_)
    {
        WarningInFunction
            << "timeStep " << dt << " s is above the restitution limit "
            << restitutionLimit_ << " s of " << restitutionPair_.c_str()
            << " at maxImpactSpeed " << impactSpeed_ << " m/s: its rebounds"
            << " may miss the set restitution by more than 1%" << endl;
    }
    // A whole number of DEM steps per caller step.
    const double outer = runTime_.deltaTValue();
    if (!(outer > 0 && std::isfinite(outer)))
    {
        FatalIOErrorInFunction(runTime_.controlDict())
            << "entry 'deltaT' = " << outer << " must be a finite number > 0"
            << exit(FatalIOError);
    }
    const double nSub = std::ceil(outer/dt - 1e-9);
    dt = outer/nSub;

    const double skin = dict.found("skin")
      ? scalarInRange(dict, "skin", 0, 10*smallest, "[0, 10 x the smallest diameter]")
      : 0.5*0.5*smallest;

    dem::System system
    (
        std::move(table), std::move(walls), std::move(periodic),
        toVec3(finiteVector(dict, "gravity")), dt, skin
    );

    // Fast particles' neighbour reach (NeighbourList.H)
    if (dict.found("reachHorizonSteps"))
    {
        const label steps = dict.get<label>("reachHorizonSteps");
        if (steps < 0 || steps > 1000)
        {
            FatalIOErrorInFunction(dict)
                << "entry 'reachHorizonSteps' = " << steps
                << " is outside [0, 1000] (0: plain Verlet list)"
                << exit(FatalIOError);
        }
        system.setReachHorizonSteps(steps);
    }

    // Resting particles not integrated (Sleeping.H)
    if (dict.found("sleep"))
    {
        const dictionary& d = dict.subDict("sleep");
        checkKeywords(d, {"enabled", "speed", "steps", "wakeSpeed"});
        dem::SleepSettings sleep;
        sleep.enabled = d.get<bool>("enabled");
        if (d.found("speed"))
        {
            sleep.speed = finiteScalar(d, "speed");
        }
        sleep.steps = d.lookupOrDefault<label>("steps", sleep.steps);
        if (d.found("wakeSpeed"))
        {
            sleep.wakeSpeed = finiteScalar(d, "wakeSpeed");
        }
        if (!(sleep.speed > 0 && sleep.wakeSpeed >= sleep.speed && sleep.steps > 0))
        {
            FatalIOErrorInFunction(d)
                << "needs speed > 0, wakeSpeed >= speed and steps > 0"
                << exit(FatalIOError);
        }
        system.setSleep(sleep);
    }

    // Insertion
    std::vector<dem::Inserter> inserters;
    if (dict.found("insertion"))
    {
        for (const entry& e : dict.subDict("insertion"))
        {
            const dictionary& d = e.dict();
            inserters.push_back
            (
                readInserter
                (
                    e.keyword(), d, sizeClasses_, impactSpeed_, domainLower,
                    domainUpper
                )
            );
        }
    }

    // Sinks
    std::vector<dem::Sink> sinks;
    if (dict.found("sinks"))
    {
        for (const entry& e : dict.subDict("sinks"))
        {
            const dictionary& d = e.dict();
            checkKeywords(d, {"lower", "upper", "startTime"});
            dem::Sink s;
            s.name = e.keyword();
            s.lower = toVec3(finiteVector(d, "lower"));
            s.upper = toVec3(finiteVector(d, "upper"));
            if ((s.upper - s.lower).minCoeff() < 0)
            {
                FatalIOErrorInFunction(d)
                    << "entry 'upper' must not be below 'lower' in any"
                    << " component" << exit(FatalIOError);
            }
            s.startTime =
                d.found("startTime") ? finiteScalar(d, "startTime") : 0;
            sinks.push_back(s);
        }
    }
    simulation_.reset
    (
        new dem::Simulation
        (
            std::move(system), std::move(inserters), std::move(sinks),
            domainLower, domainUpper
        )
    );
    simulation_->setSizeClasses(sizeClasses_);
    // demState compressed as the case's other files (controlDict
    // writeCompression)
    simulation_->setStateCompression
    (
        runTime_.writeCompression() == IOstream::COMPRESSED
    );
    writeVtk_ = dict.lookupOrDefault<bool>("writeVtk", true);
    readDecomposition();
}


std::vector<std::string> demCase::stateFiles(bool& whole) const
{
    whole = false;
    const fileName own = runTime_.timePath()/"demState";
    if (isFile(own))
    {
        return {own};
    }
    if (Pstream::parRun())
    {
        const fileName global =
            runTime_.globalPath()/runTime_.timeName()/"demState";
        whole = true;
        return isFile(global) ? std::vector<std::string>{global}
          : std::vector<std::string>();
    }
    std::vector<std::string> parts;
    for (label proc = 0; ; ++proc)
    {
        const fileName part =
            runTime_.path()/("processor" + Foam::name(proc))
           /runTime_.timeName()/"demState";
        if (!isFile(part))
        {
            break;
        }
        parts.push_back(part);
    }
    return parts;
}


void demCase::restart()
{
    bool whole = false;
    const std::vector<std::string> states = stateFiles(whole);
    if (!states.empty())
    {
        checked
        (
            properties_,
            [&]() { simulation_->readState(states); return 0; }
        );
        if (whole)
        {
            simulation_->distribute();
        }
        Info<< "DEM: restarted from " << states.front().c_str();
        if (states.size() > 1)
        {
            Info<< " and " << label(states.size() - 1)
                << " more processors' files";
        }
        Info<< " (" << returnReduce
            (
                label(simulation_->system().particles().nOwned()), sumOp<label>()
            )
            << " particles)" << endl;
        return;
    }
    // A written time later than the start without a state: a run stopped
    // while it wrote that time. Starting it from initialState would lose
    // everything since.
    if (runTime_.value() > 0 && isDir(runTime_.timePath()))
    {
        FatalErrorInFunction
            << "time folder " << runTime_.timePath() << " has no demState"
            << " (a run stopped while writing it?): remove it to continue"
            << " from the written time before it" << exit(FatalError);
    }
    const dictionary& dict = properties_;
    if (dict.found("initialState"))
    {
        fileName initial = dict.get<fileName>("initialState");
        initial.expand();
        if (!initial.isAbsolute())
        {
            initial = runTime_.globalPath()/initial;
        }
        if (!isFile(initial))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'initialState': no file " << initial
                << exit(FatalIOError);
        }
        // The particles of another run (a bed), its time and ledger reset.
        checked
        (
            dict,
            [&]() { simulation_->readParticles({initial}); return 0; }
        );
        simulation_->distribute();
        simulation_->resetClock(runTime_.value());
        // (A run without sleep starts the particles of one that slept
        // awake: Simulation::readParticles.)
        Info<< "DEM: initial particles from " << initial << " ("
            << returnReduce
               (
                   label(simulation_->system().particles().nOwned()),
                   sumOp<label>()
               )
            << " particles)" << endl;
    }
    simulation_->setInitialFromPresent();
}


double demCase::timeStep() const
{
    return simulation_->system().timeStep();
}


void demCase::evolveTo(double t)
{
    dem::Simulation& sim = *simulation_;
    const double dt = sim.system().timeStep();
    try
    {
        while (sim.system().time() < t - 0.5*dt)
        {
            sim.step();
        }
    }
    catch (const std::runtime_error& e)
    {
        FatalErrorInFunction
            << e.what() << nl
            << "    The last written time holds the last good state."
            << exit(FatalError);
    }
}


void demCase::write() const
{
    const fileName dir = runTime_.timePath();
    try
    {
        mkDir(dir);
        simulation_->writeState(dir/"demState");
        if (writeVtk_)
        {
            dem::writeParticlesVtp
            (
                dir/"particles.vtp", simulation_->system().particles()
            );
            updatePvd();
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "time " << runTime_.timeName() << " not written: " << e.what()
            << exit(FatalError);
    }
    writeWallLoads();
    if (cloud_)
    {
        dem::System& system = simulation_->system();
        const label outside = returnReduce
        (
            wedges_
          ? cloud_->write
            (
                decomposition_->ownedBy(*partition_, system),
                system.periodic()
            )
          : cloud_->write(system.particles(), system.periodic()),
            sumOp<label>()
        );
        if (outside > 0)
        {
            Info<< "DEM: " << outside << " particles outside the mesh are"
                << " not in the cloud " << cloud_->name() << endl;
        }
    }
}


void demCase::writeWallLoads() const
{
    // Summed over the processors: each holds its owned particles' loads.
    const dem::System& system = simulation_->system();
    const std::vector<dem::Vec3> local = system.wallLoads();
    const dem::WallSet& walls = system.walls();
    List<vector> load(walls.size());
    forAll(load, w)
    {
        load[w] = vector(local[w].x(), local[w].y(), local[w].z());
    }
    Pstream::listCombineGather(load, plusEqOp<vector>());
    const scalar mass =
        returnReduce(system.particles().totalMass(), sumOp<scalar>());
    if (!Pstream::master())
    {
        return;
    }
    const dem::Vec3& g = system.gravity();
    const scalar weight = mass*g.norm();
    const vector down =
        g.norm() > 0 ? vector(g.x(), g.y(), g.z())/g.norm() : vector::zero;
    const fileName dir = runTime_.path()/"postProcessing"/"demWallLoads"
        /runTime_.timeName(runTime_.startTime().value());
    const fileName csv = dir/"wallLoads.csv";
    const bool fresh = !isFile(csv);
    mkDir(dir);
    std::ofstream out(csv.c_str(), std::ios::app);
    if (fresh)
    {
        out << "time_s,wall,Fx_N,Fy_N,Fz_N,weightShare\n";
    }
    out.precision(8);
    std::ostringstream line;
    line.precision(4);
    line<< "DEM: loads on the walls (N, share of the particles' weight "
        << weight << " N):";
    forAll(load, w)
    {
        // (+ 0: no "-0" for a wall without load)
        const scalar share = (weight > 0 ? (load[w] & down)/weight : 0) + 0.0;
        out << runTime_.value() << ',' << walls.name(w) << ','
            << load[w].x() << ',' << load[w].y() << ',' << load[w].z() << ','
            << share << '\n';
        if (mag(load[w]) > 0)
        {
            line<< ' ' << walls.name(w) << ' ' << mag(load[w]) << " ("
                << 100*share << "%)";
        }
    }
    if (!out)
    {
        FatalErrorInFunction
            << csv << " could not be written" << exit(FatalError);
    }
    Info<< line.str().c_str() << endl;
}


void demCase::updatePvd() const
{
    // Every written time with a state is listed; one whose particles.vtp a
    // stop or a full disk left missing or cut short gets it again from its
    // state first.
    std::vector<std::pair<double, std::string>> entries;
    for (const instant& t : runTime_.times())
    {
        const fileName dir = runTime_.path()/t.name();
        const fileName vtp = dir/"particles.vtp";
        if (!dem::completeVtkFile(vtp) && isFile(dir/"demState"))
        {
            try
            {
                dem::writeParticlesVtp
                (
                    vtp, dem::stateParticles(dir/"demState")
                );
                Info<< "DEM: " << vtp << " was missing or cut short; written"
                    << " again from " << dir/"demState" << endl;
            }
            catch (const dem::InputError& e)
            {
                WarningInFunction
                    << vtp << " is missing or cut short and cannot be"
                    << " written again (" << e.what() << "): time "
                    << t.name() << " is left out of particles.pvd" << endl;
                rm(vtp);
            }
        }
        if (dem::completeVtkFile(vtp))
        {
            entries.push_back({t.value(), t.name() + "/particles.vtp"});
        }
    }
    dem::writePvd(runTime_.path()/"particles.pvd", entries);
}


void demCase::report(Ostream& os) const
{
    const dem::System& system = simulation_->system();
    const dem::MassLedger ledger = simulation_->ledger();
    // Rates over the interval since the last report: the cost per step
    // grows while a charge piles up, so the run's mean would promise too
    // early an end.
    const double wall = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - wallClockStart_
    ).count();
    const double wallInterval = wall - lastReport_.wall;
    const long steps = system.stepCount() - lastReport_.steps;
    const double stepsPerSecond = wallInterval > 0 ? steps/wallInterval : 0;
    const double simulated = system.time() - lastReport_.time;
    // (round-off below a ns of simulated time is no time left)
    const double remaining = runTime_.endTime().value() - system.time();
    const double left = remaining > 1e-9 ? remaining : 0.0;
    const double eta = simulated > 0 ? wallInterval*left/simulated : 0;
    const long rebuilds = system.nRebuilds() - lastReport_.rebuilds;
    const double communication =
        communicator_ ? communicator_->seconds() : 0.0;
    const double communicationShare = wallInterval > 0
      ? (communication - lastReport_.communication)/wallInterval : 0;
    lastReport_ =
    {
        wall, system.time(), system.stepCount(), system.nRebuilds(),
        communication
    };
    const double dt = system.timeStep();

    std::ostringstream line;
    line.precision(4);
    // Summed over the processors of a parallel run
    const label nAsleep = returnReduce(label(system.nAsleep()), sumOp<label>());
    const scalar kineticEnergy =
        returnReduce(system.particles().kineticEnergy(), sumOp<scalar>());
    line<< "DEM: t = " << system.time() << " s, particles "
        << ledger.presentCount << " (" << nAsleep
        << " asleep), " << stepsPerSecond
        << " steps/s, listed pairs "
        << returnReduce(label(system.nPairs()), sumOp<label>())
        << ", periodic ghosts "
        << returnReduce(label(system.particles().nGhost()), sumOp<label>());
    if (rebuilds > 0)
    {
        line<< " (" << double(steps)/rebuilds << " per list build)";
    }
    line<< ", dt = " << 100*dt/rayleighTime_ << "% T_R = "
        << 100*dt/contactTime_ << "% t_c(" << impactSpeed_ << " m/s), KE "
        << kineticEnergy << " J, ledger "
        << ledger.initialCount << " + " << ledger.insertedCount << " = "
        << ledger.presentCount << " + " << ledger.removedCount
        << (ledger.countImbalance() == 0 ? " ok" : " LOST")
        << " (mass in " << ledger.insertedMass << " kg), left ";
    if (simulated > 0)
    {
        line<< eta << " s";
    }
    else
    {
        line<< "(not yet known)";
    }
    if (decomposition_)
    {
        // How the processors share the work: owned and awake particles
        const label owned = label(system.particles().nOwned());
        const label awake = owned - label(system.nAsleep());
        line<< ", processors: owned " << returnReduce(owned, minOp<label>())
            << "-" << returnReduce(owned, maxOp<label>()) << ", awake "
            << returnReduce(awake, minOp<label>()) << "-"
            << returnReduce(awake, maxOp<label>()) << ", listed pairs "
            << returnReduce(label(system.nPairs()), minOp<label>()) << "-"
            << returnReduce(label(system.nPairs()), maxOp<label>())
            << ", halo copies "
            << returnReduce(label(decomposition_->nHalo()), sumOp<label>())
            << ", periodic ghosts "
            << returnReduce(label(system.particles().nGhost()), minOp<label>())
            << "-"
            << returnReduce(label(system.particles().nGhost()), maxOp<label>())
            << ", in communication "
            << 100*returnReduce(communicationShare, minOp<scalar>()) << "-"
            << 100*returnReduce(communicationShare, maxOp<scalar>()) << "%"
            << ", migrations "
            << returnReduce(label(decomposition_->nMigrated()), sumOp<label>());
        if (wedges_)
        {
            line<< ", wedge cuts";
            for (const double cut : wedges_->cuts())
            {
                line<< " " << cut*180/dem::pi;
            }
            line<< " deg";
        }
    }
    long deferred = 0;
    for (const dem::Inserter& inserter : simulation_->inserters())
    {
        deferred += inserter.nDeferred();
    }
    if (deferred > 0)
    {
        line<< ", insertion deferred " << deferred
            << " times (no room in the region)";
    }
    os  << line.str().c_str() << endl;
    if (ledger.countImbalance() != 0)
    {
        FatalErrorInFunction
            << "mass ledger out of balance by " << ledger.countImbalance()
            << " particles" << exit(FatalError);
    }
}

autoPtr<polyMesh> readMeshIfPresent(const Time& runTime)
{
    if (!isDir(runTime.constantPath()/polyMesh::meshSubDir))
    {
        return nullptr;
    }
    Info<< "Mesh " << runTime.constantPath()/polyMesh::meshSubDir
        << " read for the particle cloud" << nl << endl;
    return autoPtr<polyMesh>::New
    (
        IOobject(polyMesh::defaultRegion, runTime.timeName(), runTime)
    );
}


void demCase::runAlone(Time& runTime)
{
    Info<< "DEM: time step " << timeStep() << " s = "
        << 100*timeStep()/rayleighTime_ << "% of the Rayleigh time, "
        << 100*timeStep()/contactTime_ << "% of the shortest Hertz contact, "
        << 100*timeStep()/springLimit_ << "% of the spring stability limit ("
        << springPair_.c_str() << " at " << impactSpeed_ << " m/s), "
        << 100*timeStep()/restitutionLimit_ << "% of the restitution limit ("
        << restitutionPair_.c_str() << ", "
        << std::round(100*contactTime_/timeStep())/100
        << " steps per shortest contact), "
        << label(std::round(runTime.deltaTValue()/timeStep()))
        << " steps per time step " << runTime.deltaTValue() << " s"
        << nl << endl;
    if (runTime.value() == runTime.startTime().value())
    {
        report(Info);
    }

    const scalar reportSeconds = 10;
    scalar lastReport = runTime.elapsedClockTime();
    bool reported = true;
    while (runTime.run())
    {
        ++runTime;
        evolveTo(runTime.value());
        // (the master's clock decides: a report is collective; it comes
        // before the write, which drops the contact list and ghosts as a
        // restart would)
        bool due = runTime.elapsedClockTime() - lastReport >= reportSeconds;
        Pstream::scatter(due);
        reported = runTime.writeTime() || due;
        if (reported)
        {
            report(Info);
            lastReport = runTime.elapsedClockTime();
        }
        if (runTime.writeTime())
        {
            write();
            runTime.write();
        }
    }
    if (!reported)
    {
        report(Info);   // the end, when it is no write time
    }
    reportStillMoving(Info);
}


void demCase::reportStillMoving(Ostream& os) const
{
    // 0.1 m/s is half of sqrt(g d) for 5 mm: a particle this slow can no
    // longer climb over its neighbour, so the burden's shape is settled.
    const scalar settledSpeed = 0.1;
    const dem::ParticleStore& p = simulation_->system().particles();
    label moving = 0;
    scalar fastest = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        const scalar speed = p.velocity[i].norm();
        moving += speed > settledSpeed;
        fastest = max(fastest, speed);
    }
    reduce(moving, sumOp<label>());
    reduce(fastest, maxOp<scalar>());
    std::ostringstream line;
    line.precision(3);
    if (moving == 0)
    {
        line<< "DEM: at the end every particle is slower than "
            << settledSpeed << " m/s (fastest " << fastest
            << " m/s): the burden is at rest";
    }
    else
    {
        line<< "DEM: at the end " << moving << " particles still move faster"
            << " than " << settledSpeed << " m/s (fastest " << fastest
            << " m/s): the burden is not yet at rest; a later endTime lets"
            << " them settle (a run continues from its last written time)";
    }
    os  << line.str().c_str() << endl;
}

} // End namespace Foam
