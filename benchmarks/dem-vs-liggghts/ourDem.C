// benchmarks/dem-vs-liggghts/ourDem.C -- our engine's side of the benchmark.
//
// Runs the scene of makeScene.py with the burdenFoam DEM core (src/dem,
// libburdenDEM) exactly as liggghts/in.bench runs it in LIGGGHTS:
//   same box (floor z = 0 and the four planes x = 0, x = L, y = 0, y = L),
//   same materials, dt, gravity, neighbour skin (rebuild when a particle
//   has moved more than skin/2; checked every step), same three phases with
//   the same step counts; the stream particles of stream.csv are added all
//   at once at the start of phase 3.
// Only each phase's stepping loop is timed (wall: steady_clock, CPU:
// CLOCK_PROCESS_CPUTIME_ID), as LIGGGHTS' "Loop time" does.
//
// Usage:
//   ourDem SCENE_DIR OUT_DIR [--steps N1,N2,N3] [--init DUMP] [--no-dumps]
//     SCENE_DIR  made by makeScene.py: scene.txt (= scene.json flattened to
//                key=value lines), particles.csv, stream.csv
//     OUT_DIR    gets rows.tsv (one timing row per phase, the format of
//                benchTools.py: engine phase particles steps wall_s cpu_s)
//                and end_{pour,static,stream}.dump (LIGGGHTS text dump
//                format, for `benchTools.py bed`)
//     --steps    other step counts per phase (a shortened run, e.g. for a
//                profile); 0 skips a phase
//     --init     start from the particles of a dump written by this program
//                (positions, velocities, spins; contact springs start at 0)
//                instead of particles.csv, e.g. a settled bed to profile the
//                static phase
//     --no-dumps write no end-of-phase dumps
//
// Build (done by ./run):
//   g++ -O3 -march=x86-64-v2 -std=c++17 -I<burdenFoam>/src/dem
//       -I/usr/include/eigen3 ourDem.C -L<burdenFoam>/platforms/lib
//       -lburdenDEM -Wl,-rpath,<burdenFoam>/platforms/lib -o ourDem

#include "System.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

[[noreturn]] void fail(const std::string& message)
{
    throw std::runtime_error(message);
}

// ------------------------------------------------------------ scene.txt

class Scene
{
public:
    explicit Scene(const std::string& file) : file_(file)
    {
        std::ifstream in(file);
        if (!in)
        {
            fail("cannot read " + file + " (made by makeScene.py)");
        }
        std::string line;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#')
            {
                continue;
            }
            const std::size_t eq = line.find('=');
            if (eq == std::string::npos)
            {
                fail(file + ": not a key=value line: " + line);
            }
            values_[line.substr(0, eq)] = line.substr(eq + 1);
        }
    }

    const std::string& text(const std::string& key) const
    {
        const auto found = values_.find(key);
        if (found == values_.end())
        {
            fail(file_ + ": no entry '" + key + "'");
        }
        return found->second;
    }

    double number(const std::string& key) const
    {
        const std::string& t = text(key);
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
        {
            fail(file_ + ": entry '" + key + "' = '" + t + "' is not a number");
        }
        return v;
    }

    bool has(const std::string& key) const { return values_.count(key) > 0; }

private:
    std::string file_;
    std::map<std::string, std::string> values_;
};

// ------------------------------------------------------------ csv files

// Rows of a csv file with a header line, as columns by name.
struct Table
{
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;

    int column(const std::string& name, const std::string& file) const
    {
        for (std::size_t k = 0; k < names.size(); ++k)
        {
            if (names[k] == name)
            {
                return int(k);
            }
        }
        fail(file + ": no column '" + name + "'");
    }
};

std::vector<std::string> split(const std::string& line, char sep)
{
    std::vector<std::string> out;
    std::string field;
    std::istringstream is(line);
    while (std::getline(is, field, sep))
    {
        out.push_back(field);
    }
    return out;
}

Table readCsv(const std::string& file)
{
    std::ifstream in(file);
    if (!in)
    {
        fail("cannot read " + file);
    }
    Table t;
    std::string line;
    if (!std::getline(in, line))
    {
        fail(file + " is empty");
    }
    t.names = split(line, ',');
    long lineNo = 1;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (line.empty())
        {
            continue;
        }
        const std::vector<std::string> f = split(line, ',');
        if (f.size() != t.names.size())
        {
            fail(file + ":" + std::to_string(lineNo) + ": expected "
               + std::to_string(t.names.size()) + " fields");
        }
        std::vector<double> row(f.size());
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            char* end = nullptr;
            row[k] = std::strtod(f[k].c_str(), &end);
            if (end == f[k].c_str())
            {
                fail(file + ":" + std::to_string(lineNo) + ": bad number '"
                   + f[k] + "'");
            }
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

// A LIGGGHTS/LAMMPS text dump as written by writeDump: the ITEM: ATOMS
// header names the columns.
Table readDump(const std::string& file)
{
    std::ifstream in(file);
    if (!in)
    {
        fail("cannot read " + file);
    }
    Table t;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.rfind("ITEM: ATOMS", 0) == 0)
        {
            std::istringstream is(line.substr(11));
            std::string name;
            while (is >> name)
            {
                t.names.push_back(name);
            }
            break;
        }
    }
    if (t.names.empty())
    {
        fail(file + ": no 'ITEM: ATOMS' line");
    }
    while (std::getline(in, line))
    {
        std::istringstream is(line);
        std::vector<double> row;
        double v;
        while (is >> v)
        {
            row.push_back(v);
        }
        if (row.empty())
        {
            continue;
        }
        if (row.size() != t.names.size())
        {
            fail(file + ": a line with the wrong number of columns");
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

// ------------------------------------------------------------ diagnostics

struct BedStats
{
    double height, phiBulk, top, zMean;
};

// The same definition as bed_stats() of benchTools.py: solid fraction
// profile phi(z) in slabs of dz (exact sphere/slab volumes), phi_bulk the
// median of phi over 0.25..0.65 of the highest particle top, bed height the
// first slab centre above half that top where phi < phi_bulk/2.
BedStats bedStats(const dem::ParticleStore& p, double floorArea, double dz)
{
    const std::size_t n = p.nLocal;
    double top = -1e300, zSum = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        top = std::max(top, p.position[i].z() + p.radius[i]);
        zSum += p.position[i].z();
    }
    // numpy.arange(0, top + dz, dz): ceil((top + dz)/dz) edges
    const long nEdges = long(std::ceil((top + dz)/dz));
    const long nSlabs = nEdges - 1;
    std::vector<double> vol(std::max(nSlabs, 0L), 0.0);
    auto edge = [dz](long k) { return k*dz; };
    for (std::size_t i = 0; i < n; ++i)
    {
        const double zi = p.position[i].z(), ri = p.radius[i];
        const double a = zi - ri, b = zi + ri;
        const long k0 = long(std::floor(a/dz)), k1 = long(std::floor(b/dz));
        for (long k = std::max(k0, 0L); k <= std::min(k1, nSlabs - 1); ++k)
        {
            const double lo = std::max(edge(k), a) - zi;
            const double hi = std::min(edge(k + 1), b) - zi;
            if (hi > lo)
            {
                vol[k] += dem::pi
                   *(ri*ri*(hi - lo) - (hi*hi*hi - lo*lo*lo)/3.0);
            }
        }
    }
    std::vector<double> phi(vol.size()), zc(vol.size()), mid;
    for (std::size_t k = 0; k < vol.size(); ++k)
    {
        phi[k] = vol[k]/(floorArea*dz);
        zc[k] = 0.5*(edge(k) + edge(k + 1));
        if (zc[k] > 0.25*top && zc[k] < 0.65*top)
        {
            mid.push_back(phi[k]);
        }
    }
    double phiBulk = 0;
    if (!mid.empty())
    {
        std::sort(mid.begin(), mid.end());
        const std::size_t m = mid.size();
        phiBulk = m % 2 ? mid[m/2] : 0.5*(mid[m/2 - 1] + mid[m/2]);
    }
    double height = top;
    for (std::size_t k = 0; k < vol.size(); ++k)
    {
        if (zc[k] > 0.5*top && phi[k] < 0.5*phiBulk)
        {
            height = zc[k];
            break;
        }
    }
    return {height, phiBulk, top, n ? zSum/n : 0.0};
}

void writeDump
(
    const std::string& file,
    const dem::System& s,
    double floorSide
)
{
    const dem::ParticleStore& p = s.particles();
    std::FILE* f = std::fopen(file.c_str(), "w");
    if (!f)
    {
        fail("cannot write " + file);
    }
    std::fprintf(f, "ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%zu\n",
                 s.stepCount(), p.nLocal);
    std::fprintf(f, "ITEM: BOX BOUNDS ff ff ff\n0 %.10g\n0 %.10g\n0 1\n",
                 floorSide, floorSide);
    std::fprintf(f, "ITEM: ATOMS id type radius x y z vx vy vz "
                    "omegax omegay omegaz\n");
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        const dem::Vec3& x = p.position[i];
        const dem::Vec3& v = p.velocity[i];
        const dem::Vec3& w = p.angularVelocity[i];
        std::fprintf(f, "%lld 1 %.9g %.12g %.12g %.12g %.9g %.9g %.9g "
                        "%.9g %.9g %.9g\n",
                     (long long)p.id[i], p.radius[i], x.x(), x.y(), x.z(),
                     v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
    }
    std::fclose(f);
}

double cpuSeconds()
{
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9*t.tv_nsec;
}

int sizeClassOf(double diameter, const std::vector<double>& diameters)
{
    for (std::size_t k = 0; k < diameters.size(); ++k)
    {
        if (std::abs(diameter - diameters[k]) <= 1e-9)
        {
            return int(k);
        }
    }
    fail("particle diameter " + std::to_string(diameter)
       + " is not one of the scene's diameters");
}

// ------------------------------------------------------------ main

int run(int argc, char** argv)
{
    if (argc < 3)
    {
        std::cerr << "usage: ourDem SCENE_DIR OUT_DIR [--steps N1,N2,N3] "
                     "[--init DUMP] [--no-dumps]\n";
        return 2;
    }
    const std::string sceneDir = argv[1], outDir = argv[2];
    std::vector<long> stepsOverride;
    std::string initDump;
    bool dumps = true;
    for (int a = 3; a < argc; ++a)
    {
        const std::string arg = argv[a];
        if (arg == "--steps" && a + 1 < argc)
        {
            for (const std::string& s : split(argv[++a], ','))
            {
                stepsOverride.push_back(std::stol(s));
            }
            if (stepsOverride.size() != 3)
            {
                fail("--steps needs three counts, e.g. --steps 1000,500,500");
            }
        }
        else if (arg == "--init" && a + 1 < argc)
        {
            initDump = argv[++a];
        }
        else if (arg == "--no-dumps")
        {
            dumps = false;
        }
        else
        {
            fail("unknown argument " + arg);
        }
    }

    const Scene scene(sceneDir + "/scene.txt");

    // Materials (paper Table 1). Our rolling friction arm is 2R* for two
    // particles (= R for equal spheres) and R for a wall, so the paper's
    // mu_r is used as it is (LIGGGHTS gets 2 x mu_r for particle pairs).
    dem::Material dri;
    dri.name = "DRI";
    dri.density = scene.number("particles.density");
    dri.shearModulus = scene.number("material.particle.G");
    dri.poissonRatio = scene.number("material.particle.nu");
    dri.restitution = scene.number("material.particle_particle.restitution");
    dri.slidingFriction =
        scene.number("material.particle_particle.sliding_friction");
    dri.rollingFriction =
        scene.number("material.particle_particle.rolling_friction_paper");

    dem::Material steel;
    steel.name = "steel";
    steel.wall = true;
    steel.density = 7800;       // unused: walls have infinite mass
    steel.poissonRatio = scene.number("material.wall.nu");
    steel.shearModulus =
        scene.number("material.wall.E")/(2*(1 + steel.poissonRatio));
    // a wall material's e, mu_s, mu_r are its values against particles
    steel.restitution = scene.number("material.particle_wall.restitution");
    steel.slidingFriction =
        scene.number("material.particle_wall.sliding_friction");
    steel.rollingFriction =
        scene.number("material.particle_wall.rolling_friction_paper");

    dem::MaterialTable table({dri, steel}, {}, sceneDir + "/scene.txt");

    // The box: five analytic planes, inward normals, in LIGGGHTS' order.
    const double z0 = scene.number("container.floor.z");
    const double x0 = scene.number("container.walls.x.0");
    const double x1 = scene.number("container.walls.x.1");
    const double y0 = scene.number("container.walls.y.0");
    const double y1 = scene.number("container.walls.y.1");
    const int wallMat = 1;
    dem::WallSet walls;
    walls.addPlane({dem::Vec3(0, 0, z0), dem::Vec3(0, 0, 1)}, wallMat, "floor");
    walls.addPlane({dem::Vec3(x0, 0, 0), dem::Vec3(1, 0, 0)}, wallMat, "xlo");
    walls.addPlane({dem::Vec3(x1, 0, 0), dem::Vec3(-1, 0, 0)}, wallMat, "xhi");
    walls.addPlane({dem::Vec3(0, y0, 0), dem::Vec3(0, 1, 0)}, wallMat, "ylo");
    walls.addPlane({dem::Vec3(0, y1, 0), dem::Vec3(0, -1, 0)}, wallMat, "yhi");
    const double floorSide = x1 - x0;
    const double floorArea = (x1 - x0)*(y1 - y0);

    const dem::Vec3 gravity
    (
        scene.number("gravity.0"), scene.number("gravity.1"),
        scene.number("gravity.2")
    );
    const double dt = scene.number("dt");
    const double skin = scene.number("neighbour.skin");

    std::vector<double> diameters;
    for (int k = 0; scene.has("particles.diameters." + std::to_string(k)); ++k)
    {
        diameters.push_back
        (
            scene.number("particles.diameters." + std::to_string(k))
        );
    }

    const char* phaseName[3] = {"pour", "static", "stream"};  // as in.bench
    long steps[3];
    for (int k = 0; k < 3; ++k)
    {
        steps[k] = stepsOverride.empty()
          ? long(scene.number("phases." + std::to_string(k) + ".steps"))
          : stepsOverride[k];
    }

    dem::System system
    (
        std::move(table), std::move(walls), dem::PeriodicBoundary(), gravity,
        dt, skin
    );
    // No shortcuts (README "Every shortcut is off"): sleeping of resting
    // particles is off by default; switched off here explicitly all the same.
    {
        dem::SleepSettings sleep = system.sleep();
        sleep.enabled = false;
        system.setSleep(sleep);
    }

    // Bed particles
    std::set<long long> ids;
    auto add = [&](const Table& t, const std::vector<double>& row,
                   const std::string& file, bool fromDump)
    {
        const long long id = (long long)row[t.column("id", file)];
        double radius, density = dri.density;
        if (fromDump)
        {
            radius = row[t.column("radius", file)];
        }
        else
        {
            radius = 0.5*row[t.column("diameter", file)];
            density = row[t.column("density", file)];
        }
        if (std::abs(density - dri.density) > 1e-9*dri.density)
        {
            fail(file + ": particle density differs from the scene's");
        }
        const dem::Vec3 x
        (
            row[t.column("x", file)], row[t.column("y", file)],
            row[t.column("z", file)]
        );
        dem::Vec3 v = dem::Vec3::Zero(), w = dem::Vec3::Zero();
        if (std::find(t.names.begin(), t.names.end(), "vx") != t.names.end())
        {
            v = dem::Vec3
            (
                row[t.column("vx", file)], row[t.column("vy", file)],
                row[t.column("vz", file)]
            );
        }
        if (std::find(t.names.begin(), t.names.end(), "omegax")
         != t.names.end())
        {
            w = dem::Vec3
            (
                row[t.column("omegax", file)], row[t.column("omegay", file)],
                row[t.column("omegaz", file)]
            );
        }
        if (!ids.insert(id).second)
        {
            fail(file + ": particle id " + std::to_string(id) + " twice");
        }
        system.addParticle
        (
            id, x, v, w, radius, 0, sizeClassOf(2*radius, diameters)
        );
    };
    {
        const std::string file = initDump.empty()
          ? sceneDir + "/" + scene.text("files.bed") : initDump;
        const Table t = initDump.empty() ? readCsv(file) : readDump(file);
        for (const auto& row : t.rows)
        {
            add(t, row, file, !initDump.empty());
        }
    }
    const std::string streamFile = sceneDir + "/" + scene.text("files.stream");
    const Table stream = readCsv(streamFile);

    std::printf("ourDem: burdenFoam DEM core, serial; %zu particles, dt %.10g s,"
                " skin %.6g m, %d walls\n", system.particles().nLocal, dt,
                skin, system.walls().size());
    std::printf("ourDem: steps per phase %ld %ld %ld%s\n", steps[0], steps[1],
                steps[2], initDump.empty() ? "" : (" (from " + initDump + ")").c_str());
    std::fflush(stdout);

    std::ofstream rows(outDir + "/rows.tsv");
    if (!rows)
    {
        fail("cannot write " + outDir + "/rows.tsv");
    }

    for (int k = 0; k < 3; ++k)
    {
        if (steps[k] <= 0)
        {
            continue;
        }
        if (k == 2)
        {
            // the falling stream, all at once, as stream.in does in LIGGGHTS
            int added = 0;
            for (const auto& row : stream.rows)
            {
                if (!ids.count((long long)row[stream.column("id", streamFile)]))
                {
                    add(stream, row, streamFile, false);
                    ++added;
                }
            }
            std::printf("ourDem: added %d stream particles\n", added);
        }
        const long rebuilds0 = system.nRebuilds();
        const std::size_t n = system.particles().nLocal;

        // ---- the timed loop
        const double cpu0 = cpuSeconds();
        const auto wall0 = std::chrono::steady_clock::now();
        for (long s = 0; s < steps[k]; ++s)
        {
            system.step();
        }
        const auto wall1 = std::chrono::steady_clock::now();
        const double cpu1 = cpuSeconds();
        // ----

        const double wall = std::chrono::duration<double>(wall1 - wall0).count();
        const double cpu = cpu1 - cpu0;
        char row[256];
        std::snprintf(row, sizeof row, "burdenFoam\t%s\t%zu\t%ld\t%.6g\t%.6g",
                      phaseName[k], n, steps[k], wall, cpu);
        rows << row << '\n';
        rows.flush();

        const dem::ParticleStore& p = system.particles();
        double vMax = 0, vSum = 0;
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            const double v = p.velocity[i].norm();
            vMax = std::max(vMax, v);
            vSum += v;
        }
        const BedStats b = bedStats(p, floorArea, 0.001);
        std::printf("ROW %s\n", row);
        std::printf("phase %-6s: %ld steps in %.2f s wall, %.2f s CPU "
                    "(%.4g particle-steps/s); neighbour builds %ld, "
                    "pairs %zu (%.2f per particle), contacts %zu, asleep %zu\n",
                    phaseName[k], steps[k], wall, cpu, n*double(steps[k])/wall,
                    system.nRebuilds() - rebuilds0, system.nPairs(),
                    double(system.nPairs())/n, system.nContacts(),
                    system.nAsleep());
        std::printf("end of %-6s: particles %zu; bed height (phi drops to "
                    "phi_bulk/2) %.4f m; bulk solid fraction %.3f; highest "
                    "particle top %.4f m; mean centre height %.4f m; speed "
                    "max %.3g m/s, mean %.3g m/s\n",
                    phaseName[k], p.nLocal, b.height, b.phiBulk, b.top,
                    b.zMean, vMax, vSum/p.nLocal);
        std::fflush(stdout);
        if (dumps)
        {
            writeDump
            (
                outDir + "/end_" + phaseName[k] + ".dump", system, floorSide
            );
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "ourDem: error: %s\n", e.what());
        return 1;
    }
}
