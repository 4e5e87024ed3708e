#include "Simulation.H"
#include "Decomposition.H"
#include "InputError.H"

#include <algorithm>
#include <unordered_set>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dem
{

namespace
{

const char* const stateHeader = "burdenFoamDemState 1";

// Exact text form of a double, and its reader.
std::string hex(double value)
{
    char buffer[40];
    std::snprintf(buffer, sizeof(buffer), "%a", value);
    return buffer;
}

double readHex(std::istream& is)
{
    std::string token;
    is >> token;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0')
    {
        is.setstate(std::ios::failbit);
    }
    return value;
}

void writeVec(std::ostream& os, const Vec3& v)
{
    os << ' ' << hex(v.x()) << ' ' << hex(v.y()) << ' ' << hex(v.z());
}

Vec3 readVec(std::istream& is)
{
    const double x = readHex(is);
    const double y = readHex(is);
    const double z = readHex(is);
    return Vec3(x, y, z);
}

void expectWord(std::istream& is, const std::string& word, const std::string& file)
{
    std::string token;
    is >> token;
    if (token != word)
    {
        throw InputError
        (
            file, word, "expected '" + word + "', found '" + token + "'"
        );
    }
}

} // namespace

Simulation::Simulation
(
    System system,
    std::vector<Inserter> inserters,
    std::vector<Sink> sinks,
    const Vec3& domainLower,
    const Vec3& domainUpper
)
:
    system_(std::move(system)),
    inserters_(std::move(inserters)),
    sinks_(std::move(sinks)),
    domainLower_(domainLower),
    domainUpper_(domainUpper)
{
    const ParticleStore& p = system_.particles();
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        nextId_ = std::max(nextId_, p.id[i] + 1);
    }
}

void Simulation::setInitialFromPresent()
{
    initialCount_ = long(system_.particles().nOwned());
    initialMass_ = system_.particles().totalMass();
    if (Decomposition* d = system_.decomposition())
    {
        initialCount_ = long(d->communicator().sum(double(initialCount_)));
        initialMass_ = d->communicator().sum(initialMass_);
    }
}

void Simulation::distribute()
{
    Decomposition* d = system_.decomposition();
    if (!d)
    {
        return;
    }
    d->distribute(system_);
    if (d->rank() != 0)
    {
        for (Sink& sink : sinks_)
        {
            sink.count = 0;
            sink.mass = 0;
        }
    }
}

void Simulation::step()
{
    for (Inserter& inserter : inserters_)
    {
        inserter.insertDue(system_, nextId_, system_.decomposition());
    }
    system_.step();
    drainAndCheck();
}

void Simulation::drainAndCheck()
{
    const ParticleStore& p = system_.particles();
    // Only the particles the step moved can have entered a sink or left
    // the domain, unless a sink has opened since the last check: resting
    // particles may lie in it. (Halo copies: their owners check them.)
    bool sinkOpened = false;
    for (const Sink& sink : sinks_)
    {
        sinkOpened = sinkOpened
         || (sink.startTime > lastCheckTime_ && system_.time() >= sink.startTime);
    }
    lastCheckTime_ = system_.time();
    std::vector<int> owned;
    if (sinkOpened)
    {
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            if (!p.isHalo(i))
            {
                owned.push_back(int(i));
            }
        }
    }
    const std::vector<int>& candidates =
        sinkOpened ? owned : system_.movingParticles();
    std::vector<std::size_t> removed;
    for (const int i : candidates)
    {
        const Vec3& x = p.position[i];
        bool drained = false;
        for (Sink& sink : sinks_)
        {
            if (system_.time() >= sink.startTime && sink.contains(x))
            {
                ++sink.count;
                sink.mass += p.mass[i];
                removed.push_back(i);
                drained = true;
                break;
            }
        }
        const bool outside =
            (x.array() < domainLower_.array()).any()
         || (x.array() > domainUpper_.array()).any();
        if (!drained && (outside || !x.allFinite()))
        {
            std::ostringstream msg;
            msg << "DEM: particle " << p.id[i] << " left the domain at ("
                << x.transpose() << ") at time " << system_.time()
                << " s without passing a sink; domain box ("
                << domainLower_.transpose() << ") .. ("
                << domainUpper_.transpose() << ")";
            throw std::runtime_error(msg.str());
        }
    }
    if (!removed.empty())
    {
        system_.removeParticles(removed);
    }
}

MassLedger Simulation::ledger() const
{
    MassLedger l;
    l.initialCount = initialCount_;
    l.initialMass = initialMass_;
    for (const Inserter& inserter : inserters_)
    {
        l.insertedCount += inserter.insertedCount();
        l.insertedMass += inserter.insertedMass();
    }
    l.presentCount = long(system_.particles().nOwned());
    l.presentMass = system_.particles().totalMass();
    for (const Sink& sink : sinks_)
    {
        l.removedCount += sink.count;
        l.removedMass += sink.mass;
    }
    // Inserters are the same on every rank; the rest is summed.
    if (Decomposition* d = system_.decomposition())
    {
        std::vector<double> local
        {
            double(l.presentCount), l.presentMass, double(l.removedCount),
            l.removedMass
        };
        d->communicator().sum(local);
        l.presentCount = long(local[0]);
        l.presentMass = local[1];
        l.removedCount = long(local[2]);
        l.removedMass = local[3];
    }
    return l;
}

void Simulation::writeState(const std::string& fileName)
{
    system_.checkpoint();
    // Written beside and renamed into place, so a run stopped while writing
    // leaves no truncated state: the file is whole or not there
    const std::string partial = fileName + ".writing";
    std::ofstream os(partial);
    if (!os)
    {
        throw InputError(fileName, "", "cannot open " + partial + " for writing");
    }
    const ParticleStore& p = system_.particles();
    os << stateHeader << '\n'
       << "time " << hex(system_.time()) << " steps " << system_.stepCount()
       << " nextId " << nextId_ << '\n'
       << "initial " << initialCount_ << ' ' << hex(initialMass_) << '\n'
       << "particles " << p.nOwned() << '\n';
    // A processor writes the particles it owns and their contacts.
    std::unordered_set<Label> owned;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        owned.insert(p.id[i]);
        os << p.id[i] << ' ' << p.material[i] << ' ' << p.sizeClass[i] << ' '
           << hex(p.radius[i]);
        writeVec(os, p.position[i]);
        writeVec(os, p.velocity[i]);
        writeVec(os, p.angularVelocity[i]);
        writeVec(os, p.force[i]);
        writeVec(os, p.torque[i]);
        writeVec(os, p.rollingTorque[i]);
        os << ' ' << hex(p.rollingLimit[i]);
        os << ' ' << p.image[i].x() << ' ' << p.image[i].y() << ' '
           << p.image[i].z() << ' ' << int(p.asleep[i]) << ' '
           << p.quietSteps[i];
        const WallContactHistory& h = p.wallHistory[i];
        for (int s = 0; s < WallContactHistory::nSlots; ++s)
        {
            os << ' ' << h.wall[s];
            if (h.wall[s] >= 0)
            {
                writeVec(os, h.normal[s]);
                writeVec(os, h.tangentialOverlap[s]);
            }
        }
        os << '\n';
    }
    std::vector<System::PairSpring> springs = system_.pairSprings();
    springs.erase
    (
        std::remove_if
        (
            springs.begin(), springs.end(),
            [&](const System::PairSpring& s)
            {
                return !owned.count(s.idA) && !owned.count(s.idB);
            }
        ),
        springs.end()
    );
    os << "springs " << springs.size() << '\n';
    for (const System::PairSpring& s : springs)
    {
        os << s.idA << ' ' << s.idB << ' ' << s.relativeImage.x() << ' '
           << s.relativeImage.y() << ' ' << s.relativeImage.z();
        writeVec(os, s.tangentialOverlap);
        os << '\n';
    }
    os << "inserters " << inserters_.size() << '\n';
    for (const Inserter& inserter : inserters_)
    {
        os << inserter.name() << ' ' << inserter.state() << '\n';
    }
    os << "sinks " << sinks_.size() << '\n';
    for (const Sink& sink : sinks_)
    {
        os << sink.name << ' ' << sink.count << ' ' << hex(sink.mass) << '\n';
    }
    os.close();
    if (!os || std::rename(partial.c_str(), fileName.c_str()) != 0)
    {
        throw InputError(fileName, "", "write failed");
    }
}

std::vector<Vec3> statePositions(const std::string& fileName)
{
    std::ifstream is(fileName);
    std::string header;
    std::getline(is, header);
    if (!is || header != stateHeader)
    {
        throw InputError(fileName, "header", "not a burdenFoam DEM state (version 1)");
    }
    std::string line;
    while (std::getline(is, line) && line.compare(0, 10, "particles ") != 0)
    {}
    const std::size_t n = std::stoul(line.substr(10));
    std::vector<Vec3> x(n);
    for (std::size_t i = 0; i < n && is; ++i)
    {
        std::string id, material, sizeClass;
        is >> id >> material >> sizeClass;
        readHex(is);                            // radius
        x[i] = readVec(is);
        std::getline(is, line);
    }
    if (!is)
    {
        throw InputError(fileName, "particles", "truncated or malformed");
    }
    return x;
}

void Simulation::readState(const std::vector<std::string>& fileNames)
{
    read(fileNames, false);
}

void Simulation::readParticles(const std::vector<std::string>& fileNames)
{
    read(fileNames, true);
}

void Simulation::read
(
    const std::vector<std::string>& fileNames,
    bool particlesOnly
)
{
    if (system_.particles().nLocal != 0)
    {
        throw InputError
        (
            fileNames.at(0), "particles", "read into a system that has particles"
        );
    }
    StateParts parts;
    for (std::size_t f = 0; f < fileNames.size(); ++f)
    {
        readPart(fileNames[f], particlesOnly, f == 0, parts);
    }
    system_.setPairSprings(parts.springs);
    system_.setLoads
    (
        parts.force, parts.torque, parts.rollingTorque, parts.rollingLimit
    );
    system_.setTime(parts.time, parts.steps);
}

void Simulation::readPart
(
    const std::string& fileName,
    bool particlesOnly,
    bool first,
    StateParts& parts
)
{
    std::vector<Vec3>& force = parts.force;
    std::vector<Vec3>& torque = parts.torque;
    std::vector<Vec3>& rollingTorque = parts.rollingTorque;
    std::vector<double>& rollingLimit = parts.rollingLimit;
    std::ifstream is(fileName);
    if (!is)
    {
        throw InputError(fileName, "", "cannot open the DEM state file");
    }
    std::string header;
    std::getline(is, header);
    if (header != stateHeader)
    {
        throw InputError
        (
            fileName, "header", "not a burdenFoam DEM state (version 1)"
        );
    }
    expectWord(is, "time", fileName);
    const double partTime = readHex(is);
    long partSteps = 0;
    expectWord(is, "steps", fileName);
    is >> partSteps;
    if (first)
    {
        parts.time = partTime;
        parts.steps = partSteps;
    }
    else if (partTime != parts.time || partSteps != parts.steps)
    {
        throw InputError
        (
            fileName, "time", "differs from the other processors' states"
        );
    }
    expectWord(is, "nextId", fileName);
    Label nextId = 0;
    is >> nextId;
    nextId_ = std::max(nextId_, nextId);
    expectWord(is, "initial", fileName);
    long initialCount = 0;
    is >> initialCount;
    const double initialMass = readHex(is);
    if (!particlesOnly && first)
    {
        initialCount_ = initialCount;
        initialMass_ = initialMass;
    }

    expectWord(is, "particles", fileName);
    std::size_t n = 0;
    is >> n;
    const std::size_t base = system_.particles().nLocal;
    force.resize(base + n);
    torque.resize(base + n);
    rollingTorque.resize(base + n);
    rollingLimit.resize(base + n);
    std::vector<ImageShift> image(n);
    std::vector<int> asleep(n), quietSteps(n);
    std::vector<WallContactHistory> history(n);
    for (std::size_t i = 0; i < n && is; ++i)
    {
        Label id;
        int material, sizeClass;
        is >> id >> material >> sizeClass;
        const double radius = readHex(is);
        const Vec3 x = readVec(is);
        const Vec3 v = readVec(is);
        const Vec3 w = readVec(is);
        force[base + i] = readVec(is);
        torque[base + i] = readVec(is);
        rollingTorque[base + i] = readVec(is);
        rollingLimit[base + i] = readHex(is);
        is >> image[i].x() >> image[i].y() >> image[i].z() >> asleep[i]
           >> quietSteps[i];
        for (int s = 0; s < WallContactHistory::nSlots; ++s)
        {
            is >> history[i].wall[s];
            if (history[i].wall[s] >= 0)
            {
                history[i].normal[s] = readVec(is);
                history[i].tangentialOverlap[s] = readVec(is);
            }
        }
        if (material < 0 || material >= system_.materials().size())
        {
            throw InputError
            (
                fileName, "particles",
                "particle " + std::to_string(id) + " has material index "
              + std::to_string(material) + " not in [0, "
              + std::to_string(system_.materials().size()) + ")"
            );
        }
        system_.addParticle(id, x, v, w, radius, material, sizeClass);
    }
    if (!is)
    {
        throw InputError(fileName, "particles", "truncated or malformed");
    }
    ParticleStore& p = system_.particles();
    for (std::size_t i = 0; i < n; ++i)
    {
        p.image[base + i] = image[i];
        // A state written with sleeping on starts awake in a run without.
        p.asleep[base + i] = char(system_.sleep().enabled && asleep[i]);
        p.quietSteps[base + i] = quietSteps[i];
        p.wallHistory[base + i] = history[i];
    }

    expectWord(is, "springs", fileName);
    std::size_t nSprings = 0;
    is >> nSprings;
    for (std::size_t k = 0; k < nSprings && is; ++k)
    {
        System::PairSpring s;
        is >> s.idA >> s.idB >> s.relativeImage.x() >> s.relativeImage.y()
           >> s.relativeImage.z();
        s.tangentialOverlap = readVec(is);
        parts.springs.push_back(s);
    }
    if (particlesOnly)
    {
        return;
    }

    expectWord(is, "inserters", fileName);
    std::size_t nInserters = 0;
    is >> nInserters;
    if (nInserters != inserters_.size())
    {
        throw InputError
        (
            fileName, "inserters",
            "the state has " + std::to_string(nInserters)
          + " inserters, the case " + std::to_string(inserters_.size())
        );
    }
    is.ignore(1);
    for (Inserter& inserter : inserters_)
    {
        std::string line;
        std::getline(is, line);
        const std::string prefix = inserter.name() + ' ';
        if (line.compare(0, prefix.size(), prefix) != 0)
        {
            throw InputError
            (
                fileName, "inserters", "expected inserter " + inserter.name()
            );
        }
        // Inserters are the same on every processor (Decomposition.H).
        if (first)
        {
            inserter.setState(line.substr(prefix.size()));
        }
    }
    expectWord(is, "sinks", fileName);
    std::size_t nSinks = 0;
    is >> nSinks;
    if (nSinks != sinks_.size())
    {
        throw InputError(fileName, "sinks", "sink count differs from the case");
    }
    for (Sink& sink : sinks_)
    {
        std::string name;
        long count = 0;
        is >> name >> count;
        const double mass = readHex(is);
        // Processors count what they drained.
        sink.count = (first ? 0 : sink.count) + count;
        sink.mass = (first ? 0 : sink.mass) + mass;
        if (name != sink.name)
        {
            throw InputError(fileName, "sinks", "expected sink " + sink.name);
        }
    }
    if (!is)
    {
        throw InputError(fileName, "", "truncated or malformed");
    }
}

} // namespace dem
