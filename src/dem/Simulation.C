#include "Simulation.H"
#include "Decomposition.H"
#include "Checksum.H"
#include "InputError.H"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <zlib.h>

namespace dem
{

namespace
{

const char* const stateHeader = "burdenFoamDemState 2";

// The fields of a particle line, in order (named in the file's header):
// each wall slot is a wall index, followed, when it is >= 0, by the contact
// normal and the tangential spring.
const char* const particleColumns =
    "id material sizeClass radius x y z vx vy vz wx wy wz fx fy fz tx ty tz"
    " rtx rty rtz rollingLimit imageX imageY imageZ asleep quietSteps"
    " 4*(wall [nx ny nz sx sy sz])";

// Exact text form of a double, and its reader.
std::string hex(double value)
{
    // (+0, the most common value of a resting bed, as "0": a sixth of the
    // characters; -0 keeps its sign)
    if (value == 0 && !std::signbit(value))
    {
        return "0";
    }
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

// The first fields of a particle line: its id, material and size class
// (the state's indices), radius, position, velocity and spin.
struct ParticleHead
{
    Label id;
    int material;
    int sizeClass;
    double radius;
    Vec3 x, v, w;
};

ParticleHead readParticleHead(std::istream& is)
{
    ParticleHead h;
    is >> h.id >> h.material >> h.sizeClass;
    h.radius = readHex(is);
    h.x = readVec(is);
    h.v = readVec(is);
    h.w = readVec(is);
    return h;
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

void Simulation::setDecomposition(Decomposition* d)
{
    decomposition_ = d;
    system_.setRankExchange(d);
}

void Simulation::setInitialFromPresent()
{
    initialCount_ = long(system_.particles().nOwned());
    initialMass_ = system_.particles().totalMass();
    if (Decomposition* d = decomposition_)
    {
        initialCount_ = long(d->communicator().sum(double(initialCount_)));
        initialMass_ = d->communicator().sum(initialMass_);
    }
}

void Simulation::distribute()
{
    Decomposition* d = decomposition_;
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
        inserter.insertDue(system_, nextId_, decomposition_);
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
        // What a sink takes from a resting bed, the particles below it no
        // longer carry: they wake and settle again (asleep, they would keep
        // the overlaps of their former load, and press on the walls with it).
        system_.wakeAll();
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
    if (Decomposition* d = decomposition_)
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
    std::ostringstream os;
    const ParticleStore& p = system_.particles();
    const Decomposition* d = decomposition_;
    os << stateHeader << '\n'
       << "time " << hex(system_.time()) << " steps " << system_.stepCount()
       << " nextId " << nextId_ << '\n'
       << "initial " << initialCount_ << ' ' << hex(initialMass_) << '\n'
       << "part " << (d ? d->rank() : 0) << " of " << (d ? d->nRanks() : 1)
       << '\n';
    const MaterialTable& materials = system_.materials();
    os << "materials " << materials.size() << '\n';
    for (int m = 0; m < materials.size(); ++m)
    {
        const Material& mat = materials.material(m);
        os << mat.name << " density " << hex(mat.density)
           << " shearModulus " << hex(mat.shearModulus)
           << " poissonRatio " << hex(mat.poissonRatio)
           << " restitution " << hex(mat.restitution)
           << " slidingFriction " << hex(mat.slidingFriction)
           << " rollingFriction " << hex(mat.rollingFriction)
           << " wall " << int(mat.wall) << '\n';
    }
    os << "sizeClasses " << sizeClasses_.size() << '\n';
    for (const SizeClass& c : sizeClasses_)
    {
        os << c.name << " diameter " << hex(c.diameter) << " material "
           << materials.material(c.material).name << '\n';
    }
    os << "columns " << particleColumns << '\n'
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
    std::vector<PairSpring> springs = system_.pairSprings();
    springs.erase
    (
        std::remove_if
        (
            springs.begin(), springs.end(),
            [&](const PairSpring& s)
            {
                return !owned.count(s.idA) && !owned.count(s.idB);
            }
        ),
        springs.end()
    );
    os << "springs " << springs.size() << '\n';
    for (const PairSpring& s : springs)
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
    const std::string body = os.str();
    char checksum[40];
    std::snprintf(checksum, sizeof(checksum), "checksum %08x\n", crc32(body));

    // Written beside and renamed into place, so a run stopped while writing
    // leaves no truncated state: the file is whole or not there
    const std::string partial = fileName + ".writing";
    bool written = false;
    if (compressState_)
    {
        // gzip's fastest level: a resting bed's state shrinks about three
        // times, and the readers (gzread, Python's gzip) take either form.
        const std::string text = body + checksum;
        gzFile file = gzopen(partial.c_str(), "wb1");
        written = file
         && gzwrite(file, text.data(), unsigned(text.size())) == int(text.size());
        written = file && gzclose(file) == Z_OK && written;
    }
    else
    {
        std::ofstream file(partial, std::ios::binary);
        file << body << checksum;
        file.close();
        written = bool(file);
    }
    if (!written || std::rename(partial.c_str(), fileName.c_str()) != 0)
    {
        std::remove(partial.c_str());
        throw std::runtime_error
        (
            "cannot write the DEM state " + fileName + " (" + partial
          + " could not be written and renamed: folder not writable, or"
            " disk full?)"
        );
    }
}

namespace
{

// The text of a state file before its checksum line, checked against it.
std::string verifiedStateText(const std::string& fileName)
{
    // gzread reads a gzip-compressed state and a plain one alike.
    gzFile is = gzopen(fileName.c_str(), "rb");
    if (!is)
    {
        throw InputError(fileName, "", "cannot open the DEM state file");
    }
    std::string text;
    char chunk[1 << 16];
    int n = 0;
    while ((n = gzread(is, chunk, sizeof(chunk))) > 0)
    {
        text.append(chunk, std::size_t(n));
    }
    int error = Z_OK;
    const char* message = gzerror(is, &error);
    const std::string reason = n < 0 ? message : "";
    gzclose(is);
    if (n < 0)
    {
        throw InputError
        (
            fileName, "checksum",
            "not reached: the compressed state is cut short or damaged"
            " (gzip: " + reason + ")"
        );
    }
    if (text.compare(0, std::strlen(stateHeader), stateHeader) != 0)
    {
        throw InputError
        (
            fileName, "header",
            "not a burdenFoam DEM state of version 2 (first line '"
          + text.substr(0, std::min(text.find('\n'), std::size_t(40)))
          + "'; states of version 1 must be written again by this version)"
        );
    }
    const std::size_t last = text.rfind("\nchecksum ");
    unsigned long stored = 0;
    char* end = nullptr;
    if (last != std::string::npos)
    {
        stored = std::strtoul(text.c_str() + last + 10, &end, 16);
    }
    if (last == std::string::npos || end == text.c_str() + last + 10)
    {
        throw InputError
        (
            fileName, "checksum",
            "missing: the file is cut short or not written by burdenFoam"
        );
    }
    text.resize(last + 1);
    if (crc32(text) != stored)
    {
        throw InputError
        (
            fileName, "checksum",
            "does not match the contents: the file was changed or damaged"
            " after it was written"
        );
    }
    return text;
}

} // namespace

std::vector<Vec3> statePositions(const std::string& fileName)
{
    std::istringstream is(verifiedStateText(fileName));
    std::string line;
    while (std::getline(is, line) && line.compare(0, 10, "particles ") != 0)
    {}
    const std::size_t n = std::stoul(line.substr(10));
    std::vector<Vec3> x(n);
    for (std::size_t i = 0; i < n && is; ++i)
    {
        x[i] = readParticleHead(is).x;
        std::getline(is, line);
    }
    if (!is)
    {
        throw InputError(fileName, "particles", "truncated or malformed");
    }
    return x;
}

ParticleStore stateParticles(const std::string& fileName)
{
    std::istringstream is(verifiedStateText(fileName));
    std::string line;
    while (std::getline(is, line) && line.compare(0, 10, "materials ") != 0)
    {}
    std::vector<double> density(std::stoul(line.substr(10)));
    for (double& rho : density)
    {
        std::string name, key;
        is >> name >> key;
        rho = readHex(is);
        std::getline(is, line);
    }
    while (std::getline(is, line) && line.compare(0, 10, "particles ") != 0)
    {}
    const std::size_t n = std::stoul(line.substr(10));
    ParticleStore p;
    for (std::size_t i = 0; i < n && is; ++i)
    {
        const ParticleHead h = readParticleHead(is);
        std::getline(is, line);
        if (h.material < 0 || h.material >= int(density.size()))
        {
            throw InputError(fileName, "particles", "material index out of range");
        }
        p.addLocal
        (
            h.id, h.x, h.v, h.w, h.radius, density[h.material], h.material,
            h.sizeClass
        );
    }
    if (!is)
    {
        throw InputError(fileName, "particles", "truncated or malformed");
    }
    return p;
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
    // A decomposed run reads its own processor's part; everything else (a
    // serial restart, a merge of the processors' files, an initial bed)
    // must hold every part of the state.
    const Decomposition* d = decomposition_;
    const bool ownPart = d && parts.nParts == d->nRanks()
        && fileNames.size() == 1 && parts.partRead[d->rank()];
    if (!ownPart)
    {
        std::string missing;
        for (int r = 0; r < parts.nParts; ++r)
        {
            if (!parts.partRead[r])
            {
                missing += (missing.empty() ? "" : " ") + std::to_string(r);
            }
        }
        if (!missing.empty())
        {
            throw InputError
            (
                fileNames[0], "part",
                "the state was written by " + std::to_string(parts.nParts)
              + " processors, and the part of processor(s) " + missing
              + " is missing (processorN/<time>/demState): every part is"
                " needed, or run in parallel on " + std::to_string(parts.nParts)
              + " processors"
            );
        }
    }
    system_.setPairSprings(parts.springs);
    system_.setLoads
    (
        parts.force, parts.torque, parts.rollingTorque, parts.rollingLimit
    );
    if (parts.wokenUnloaded)
    {
        system_.invalidateLoads();
    }
    system_.setTime(parts.time, parts.steps);
}

namespace
{

// The case's index of each material of a state, by name; refuses one the
// case lacks or gives another density (the particles' masses would change
// behind the ledger). Other properties may change on purpose (a restart
// with another friction) and are used as the case gives them.
std::vector<int> mapMaterials
(
    std::istream& is,
    const MaterialTable& table,
    const std::string& fileName
)
{
    expectWord(is, "materials", fileName);
    std::size_t n = 0;
    is >> n;
    std::vector<int> index(n, -1);
    for (std::size_t k = 0; k < n && is; ++k)
    {
        std::string name, key;
        is >> name >> key;
        const double density = readHex(is);
        std::string rest;
        std::getline(is, rest);
        const int m = table.index(name);
        if (m < 0)
        {
            throw InputError
            (
                fileName, "materials",
                "the state's material '" + name + "' is not among the"
                " case's materials"
            );
        }
        // (a wall's density is not used)
        if (!table.material(m).wall && table.material(m).density != density)
        {
            std::ostringstream msg;
            msg << "material '" << name << "' has density " << density
                << " kg/m3 in the state and " << table.material(m).density
                << " in the case: the particles' masses would change";
            throw InputError(fileName, "materials", msg.str());
        }
        index[k] = m;
    }
    return index;
}

// The case's index of each size class of a state, by name and diameter
// (a case without size classes, a library test, takes them as they are).
std::vector<int> mapSizeClasses
(
    std::istream& is,
    const std::vector<SizeClass>& classes,
    const std::string& fileName
)
{
    expectWord(is, "sizeClasses", fileName);
    std::size_t n = 0;
    is >> n;
    std::vector<int> index(n, -1);
    for (std::size_t k = 0; k < n && is; ++k)
    {
        std::string name, key, materialKey, material;
        is >> name >> key;
        const double diameter = readHex(is);
        is >> materialKey >> material;
        if (classes.empty())
        {
            index[k] = int(k);
            continue;
        }
        for (std::size_t c = 0; c < classes.size(); ++c)
        {
            if (classes[c].name == name)
            {
                index[k] = int(c);
            }
        }
        if (index[k] < 0)
        {
            throw InputError
            (
                fileName, "sizeClasses",
                "the state's size class '" + name + "' is not among the"
                " case's sizeClasses"
            );
        }
        if (classes[index[k]].diameter != diameter)
        {
            std::ostringstream msg;
            msg << "size class '" << name << "' has diameter " << diameter
                << " m in the state and " << classes[index[k]].diameter
                << " m in the case";
            throw InputError(fileName, "sizeClasses", msg.str());
        }
    }
    return index;
}

} // namespace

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
    std::istringstream is(verifiedStateText(fileName));
    std::string header;
    std::getline(is, header);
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
    expectWord(is, "part", fileName);
    int part = -1, nParts = 0;
    is >> part;
    expectWord(is, "of", fileName);
    is >> nParts;
    if (!is || nParts < 1 || part < 0 || part >= nParts
     || (!first && nParts != parts.nParts))
    {
        throw InputError
        (
            fileName, "part", "malformed, or not of the same decomposition"
            " as the other processors' files"
        );
    }
    if (first)
    {
        parts.nParts = nParts;
        parts.partRead.assign(nParts, 0);
    }
    if (parts.partRead[part])
    {
        throw InputError
        (
            fileName, "part", "processor " + std::to_string(part)
          + "'s part is read twice"
        );
    }
    parts.partRead[part] = 1;
    const std::vector<int> materialOf =
        mapMaterials(is, system_.materials(), fileName);
    const std::vector<int> sizeClassOf =
        mapSizeClasses(is, sizeClasses_, fileName);
    expectWord(is, "columns", fileName);
    std::string columns;
    std::getline(is, columns);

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
    auto refuse = [&](Label id, const std::string& what)
    {
        throw InputError
        (
            fileName, "particles",
            "particle " + std::to_string(id) + " " + what
        );
    };
    for (std::size_t i = 0; i < n && is; ++i)
    {
        const ParticleHead h = readParticleHead(is);
        const Label id = h.id;
        const int material = h.material, sizeClass = h.sizeClass;
        force[base + i] = readVec(is);
        torque[base + i] = readVec(is);
        rollingTorque[base + i] = readVec(is);
        rollingLimit[base + i] = readHex(is);
        is >> image[i].x() >> image[i].y() >> image[i].z() >> asleep[i]
           >> quietSteps[i];
        for (int s = 0; s < WallContactHistory::nSlots; ++s)
        {
            is >> history[i].wall[s];
            if (history[i].wall[s] >= int(system_.walls().size()))
            {
                refuse(id, "touches wall " + std::to_string(history[i].wall[s])
                  + ", but the case has " + std::to_string(system_.walls().size())
                  + " walls");
            }
            if (history[i].wall[s] >= 0)
            {
                history[i].normal[s] = readVec(is);
                history[i].tangentialOverlap[s] = readVec(is);
            }
        }
        if (!is)
        {
            break;
        }
        if (material < 0 || material >= int(materialOf.size()))
        {
            refuse(id, "has material index " + std::to_string(material)
              + " not in the state's " + std::to_string(materialOf.size())
              + " materials");
        }
        // (A library run without size classes keeps its indices.)
        const bool classesNamed = !sizeClassOf.empty() || !sizeClasses_.empty();
        if (sizeClass < 0
         || (classesNamed && sizeClass >= int(sizeClassOf.size())))
        {
            refuse(id, "has size class index " + std::to_string(sizeClass)
              + " not in the state's " + std::to_string(sizeClassOf.size())
              + " size classes");
        }
        if (!(h.radius > 0 && std::isfinite(h.radius)) || !h.x.allFinite()
         || !h.v.allFinite() || !h.w.allFinite() || !force[base + i].allFinite()
         || !torque[base + i].allFinite())
        {
            refuse(id, "has a radius, position, velocity, spin or load that"
              " is not a finite number (radius must be > 0)");
        }
        if (!parts.ids.insert(id).second)
        {
            refuse(id, "appears twice");
        }
        system_.addParticle
        (
            id, h.x, h.v, h.w, h.radius, materialOf[material],
            classesNamed ? sizeClassOf[sizeClass] : sizeClass
        );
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
        parts.wokenUnloaded = parts.wokenUnloaded
         || (asleep[i] && !system_.sleep().enabled);
        p.quietSteps[base + i] = quietSteps[i];
        p.wallHistory[base + i] = history[i];
    }

    expectWord(is, "springs", fileName);
    std::size_t nSprings = 0;
    is >> nSprings;
    for (std::size_t k = 0; k < nSprings && is; ++k)
    {
        PairSpring s;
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
