// Periodic boundaries (doc/theory.md §6): a particle crossing the cyclic faces of a
// sector keeps its speed and angular momentum about the axis; contacts
// across the faces give the same collision as inside the sector, springs
// included; the axis region loses nothing; with e = 1 and no friction a
// dense periodic system conserves energy.
#include "Simulation.H"
#include "TestScenes.H"

#include <gtest/gtest.h>
#include <random>

using namespace dem;

namespace
{

const int nSectors = 8;

PeriodicBoundary sector()
{
    return test::eighthSector();
}

Vec3 atAzimuth(double rho, double phi, double z)
{
    return Vec3(rho*std::cos(phi), rho*std::sin(phi), z);
}

Vec3 tangential(double phi)
{
    return Vec3(-std::sin(phi), std::cos(phi), 0);
}

double angularMomentumZ(const ParticleStore& p)
{
    double l = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        const Vec3& x = p.position[i];
        const Vec3& v = p.velocity[i];
        l += p.mass[i]*(x.x()*v.y() - x.y()*v.x())
           + p.inertia[i]*p.angularVelocity[i].z();
    }
    return l;
}

// Two spheres approaching along the circle of radius rho, meeting at
// azimuth phiMeet, with an oblique offset so friction spins them.
System seamCollision(double phiMeet, double skinFactor, double rolling)
{
    Material p = test::dri(0.5);
    p.slidingFriction = 0.5;
    p.rollingFriction = rolling;
    const double r = 0.004, rho = 0.3;
    System system
    (
        MaterialTable({p}, {}, "test"), WallSet(), sector(), Vec3::Zero(),
        0.05*test::rayleighTime(p, r), skinFactor*r
    );
    const double halfGap = 1.2*r/rho;    // angle to each centre
    const Vec3 lift(0, 0, 0.8*r);        // oblique: centres offset in z
    system.addParticle
    (
        1, atAzimuth(rho, phiMeet - halfGap, 0),
        0.5*tangential(phiMeet - halfGap), Vec3::Zero(), r, 0, 0
    );
    system.addParticle
    (
        2, atAzimuth(rho, phiMeet + halfGap, 0) + lift,
        -0.5*tangential(phiMeet + halfGap), Vec3::Zero(), r, 0, 0
    );
    return system;
}


// Every touching pair, over all periodic images, with at least one awake
// particle, against the neighbour list: counts of live contacts, those not
// listed, listed pairs that appear twice, and live contacts across a face
// with a particle of id >= `watchedIds`.
struct ListCheck
{
    std::size_t live = 0, missing = 0, duplicated = 0, acrossFaces = 0;
};

void checkListedContacts(const System& system, Label watchedIds, ListCheck& c)
{
    const ParticleStore& ps = system.particles();
    const PeriodicBoundary& periodic = system.periodic();
    std::vector<ListedPair> listed = system.listedPairs();
    c.duplicated += listed.size()
      - (std::unique(listed.begin(), listed.end()) - listed.begin());
    listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        for (std::size_t j = 0; j < ps.nLocal; ++j)
        {
            if (ps.id[j] < ps.id[i] || (ps.asleep[i] && ps.asleep[j]))
            {
                continue;   // each pair once, smaller id first
            }
            const double reach = ps.radius[i] + ps.radius[j];
            for (int k = -1; k < periodic.nTransforms(); ++k)
            {
                if (j == i)
                {
                    continue;   // own images never touch here
                }
                const Vec3 xj = k < 0
                  ? ps.position[j] : periodic.transformPoint(k, ps.position[j]);
                if ((ps.position[i] - xj).squaredNorm() >= reach*reach)
                {
                    continue;
                }
                ++c.live;
                c.acrossFaces += k >= 0
                  && (ps.id[i] >= watchedIds || ps.id[j] >= watchedIds);
                const ImageShift s =
                    k < 0 ? ImageShift::Zero() : periodic.shift(k);
                const ListedPair key
                {
                    ps.id[i], ps.id[j], {{s.x(), s.y(), s.z()}}
                };
                c.missing +=
                    !std::binary_search(listed.begin(), listed.end(), key);
            }
        }
    }
}

} // namespace

TEST(RotationalPeriodic, crossingKeepsSpeedSpinAndAngularMomentum)
{
    const Material p = test::dri();
    const double r = 0.004;
    System system
    (
        MaterialTable({p}, {}, "test"), WallSet(), sector(), Vec3::Zero(),
        1e-4, 0.5*r
    );
    const Vec3 x0 = atAzimuth(0.2, 0.7, 0.05);
    const Vec3 v0 = 3.0*tangential(0.7) + Vec3(0.1, 0, 0.2);
    const Vec3 w0(5, -2, 7);
    system.addParticle(7, x0, v0, w0, r, 0, 0);
    const ParticleStore& ps = system.particles();
    const double l0 = angularMomentumZ(ps);

    int wraps = 0;
    for (int n = 0; n < 3000; ++n)
    {
        system.step();
        wraps = std::max(wraps, ps.image[0].x());
    }
    EXPECT_GE(wraps, 2);
    EXPECT_NEAR(ps.velocity[0].norm(), v0.norm(), 1e-12*v0.norm());
    EXPECT_NEAR(angularMomentumZ(ps), l0, 1e-10*std::abs(l0));
    EXPECT_NEAR(ps.angularVelocity[0].norm(), w0.norm(), 1e-12*w0.norm());
    EXPECT_NEAR(ps.angularVelocity[0].z(), w0.z(), 1e-12*w0.norm());
    // Axial position and height are untouched by the rotation.
    EXPECT_NEAR(ps.position[0].z(), x0.z() + v0.z()*system.time(), 1e-12);
    EXPECT_LT(system.periodic().distanceToDomain(ps.position[0]), 0.02);
}

// The same oblique, frictional collision at the seam (azimuth 0) and in the
// middle of the sector; the tight skin rebuilds the list, and wraps
// particles, several times during the contact, so the tangential springs
// must be carried across the seam. Returns the largest difference of the
// spins in the frame of each collision, relative to the spin.
double seamAgainstInside(double rolling)
{
    const double sectorAngle = 2*M_PI/nSectors;
    System atSeam = seamCollision(0.0, 0.02, rolling);
    System inside = seamCollision(0.5*sectorAngle, 0.02, rolling);
    const double l0 = angularMomentumZ(atSeam.particles());
    for (int n = 0; n < 4000; ++n)
    {
        atSeam.step();
        inside.step();
    }
    EXPECT_GT(atSeam.nRebuilds(), 10);

    const ParticleStore& a = atSeam.particles();
    const ParticleStore& b = inside.particles();
    EXPECT_EQ(a.nLocal, 2u);
    double worst = 0;
    for (const Label id : {1, 2})
    {
        const int ia = a.id[0] == id ? 0 : 1;
        const int ib = b.id[0] == id ? 0 : 1;
        const double phiA = std::atan2(a.position[ia].y(), a.position[ia].x());
        const double phiB = std::atan2(b.position[ib].y(), b.position[ib].x());
        const Eigen::Matrix3d toA =
            Eigen::AngleAxisd(-phiA, Vec3::UnitZ()).toRotationMatrix();
        const Eigen::Matrix3d toB =
            Eigen::AngleAxisd(-phiB, Vec3::UnitZ()).toRotationMatrix();
        const Vec3 va = toA*a.velocity[ia], vb = toB*b.velocity[ib];
        const Vec3 wa = toA*a.angularVelocity[ia];
        const Vec3 wb = toB*b.angularVelocity[ib];
        EXPECT_LT((va - vb).norm(), 1e-3*vb.norm()) << "id " << id;
        EXPECT_GT(wb.norm(), 1.0) << "friction spun the spheres";
        worst = std::max(worst, (wa - wb).norm()/wb.norm());
    }
    const double scale = a.mass[0]*0.5*0.3;
    EXPECT_NEAR(angularMomentumZ(a), l0, 1e-12*scale);
    return worst;
}

TEST(RotationalPeriodic, collisionAcrossTheSeamEqualsOneInsideTheSector)
{
    // Without rolling friction the two agree to round-off. With it, the
    // static rolling branch (VelocityVerlet.H) is a threshold that round-off may
    // cross one step earlier or later: agreement to 1e-3.
    EXPECT_LT(seamAgainstInside(0.0), 1e-7);
    EXPECT_LT(seamAgainstInside(0.05), 1e-3);
}

TEST(RotationalPeriodic, particlesAtTheAxisAreNotLostNorJammed)
{
    // Spheres dropped onto a floor around the axis of the sector settle
    // without loss, overlap or blow-up, held off the axis by the core.
    const Material p = test::dri(), w = test::steel();
    const double r = 0.004;
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1), sector(),
        Vec3(0, 0, -9.81), 0.2*test::rayleighTime(p, r), 0.5*r
    );
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(0, 1);
    const double sectorAngle = 2*M_PI/nSectors;
    int id = 0;
    for (int layer = 0; layer < 6; ++layer)
    {
        for (int k = 0; k < 3; ++k)
        {
            const double rho = 2.7*r + 3*r*k;
            const double phi = sectorAngle*(0.2 + 0.6*unit(random));
            system.addParticle
            (
                id++, atAzimuth(rho, phi, r + 3*r*layer), Vec3::Zero(),
                Vec3::Zero(), r, 0, 0
            );
        }
    }
    system.advance(20000);
    const ParticleStore& ps = system.particles();
    ASSERT_EQ(ps.nLocal, 18u);
    double maxSpeed = 0;
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        ASSERT_TRUE(ps.position[i].allFinite());
        EXPECT_GT(ps.position[i].z(), 0.9*r);
        maxSpeed = std::max(maxSpeed, ps.velocity[i].norm());
    }
    EXPECT_LT(maxSpeed, 0.01);
    EXPECT_NEAR(system.axisCoreRadius(), r*(1/std::sin(M_PI/8) - 1), 1e-12);
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        for (std::size_t j = 0; j < ps.nLocal; ++j)
        {
            const double d = (ps.position[i] - ps.position[j]).norm();
            if (i != j)
            {
                EXPECT_GT(d, 1.98*r) << "deep overlap";
            }
        }
    }
}

TEST(TranslationalPeriodic, elasticFrictionlessDenseSystemConservesEnergy)
{
    // e = 1, mu_s = mu_r = 0, no gravity: kinetic plus Hertz elastic energy
    // is conserved by velocity Verlet up to its O(dt^2) error. At 10% of
    // the Rayleigh time that error is about 1e-3 here and varies with the
    // trajectory (the order of the particles in memory changes it); at 5%
    // it is 1e-5 to 2e-4, so the 1e-3 tolerance has a margin.
    Material p = test::dri(1.0);
    p.slidingFriction = 0;
    p.rollingFriction = 0;
    const double r = 0.0025, spacing = 2.04*r;
    const int nPerSide = 7;
    const double length = nPerSide*spacing;
    System system
    (
        MaterialTable({p}, {}, "test"), WallSet(),
        PeriodicBoundary::translational
        (
            Vec3::Zero(), Vec3::Constant(length), {{true, true, true}}
        ),
        Vec3::Zero(), 0.05*test::rayleighTime(p, r), 0.3*r
    );
    std::mt19937 random(11);
    std::normal_distribution<double> gauss(0, 0.5);
    int id = 0;
    for (int i = 0; i < nPerSide; ++i)
    for (int j = 0; j < nPerSide; ++j)
    for (int k = 0; k < nPerSide; ++k)
    {
        system.addParticle
        (
            id++, Vec3(i + 0.5, j + 0.5, k + 0.5)*spacing,
            Vec3(gauss(random), gauss(random), gauss(random)),
            Vec3::Zero(), r, 0, 0
        );
    }
    system.step();
    const double e0 =
        system.particles().kineticEnergy() + system.elasticEnergy();
    system.advance(100000);
    const double e1 =
        system.particles().kineticEnergy() + system.elasticEnergy();
    EXPECT_GT(system.nContacts(), 10u);
    EXPECT_NEAR(e1, e0, 1e-3*e0);
}

TEST(RotationalPeriodic, restingBedShowsNoJumpInContactForcesAtTheSeam)
{
    // A bed of the 5/8/11 mm mix poured into a sector of radius 0.1 m and
    // settled. The mean normal overlap (hence Hertz force) of contacts that
    // cross the cyclic faces equals that of contacts near the sector's
    // middle, and the particles fill the bins next to the seams as densely
    // as the middle, within the statistical scatter of a random packing
    // (20%).
    Simulation sim = test::sectorPour
    (
        test::walledSector(0.1), 0.08, 1.2, 0.3, Vec3::Zero(), 5
    );
    while (sim.system().time() < 1.0)
    {
        sim.step();
    }
    const System& s = sim.system();
    const ParticleStore& ps = s.particles();
    const PeriodicBoundary& periodic = s.periodic();
    ASSERT_GT(ps.nLocal, 1000u);

    // Contacts by brute force over particles and their images.
    double seamOverlap = 0, middleOverlap = 0;
    int nSeam = 0, nMiddle = 0;
    const double sectorAngle = 2*M_PI/nSectors;
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        for (std::size_t j = 0; j < ps.nLocal; ++j)
        {
            const double reach = ps.radius[i] + ps.radius[j];
            for (int k = -1; k < periodic.nTransforms(); ++k)
            {
                if (k < 0 && j <= i)
                {
                    continue;
                }
                const Vec3 xj = k < 0
                  ? ps.position[j] : periodic.transformPoint(k, ps.position[j]);
                const double overlap = reach - (ps.position[i] - xj).norm();
                if (overlap <= 0)
                {
                    continue;
                }
                if (k >= 0)
                {
                    // each seam contact is seen from both sides
                    seamOverlap += 0.5*overlap;
                    nSeam += 1;
                    continue;
                }
                const double phi =
                    std::atan2(ps.position[i].y(), ps.position[i].x());
                if (std::abs(phi - 0.5*sectorAngle) < 0.15*sectorAngle)
                {
                    middleOverlap += overlap;
                    ++nMiddle;
                }
            }
        }
    }
    ASSERT_GT(nSeam, 40);
    ASSERT_GT(nMiddle, 40);
    const double seamMean = seamOverlap/(0.5*nSeam);
    const double middleMean = middleOverlap/nMiddle;
    EXPECT_NEAR(seamMean, middleMean, 0.2*middleMean)
        << nSeam/2 << " seam contacts, " << nMiddle << " middle contacts";

    // Mass per azimuth bin next to each face and in the middle: the seam
    // neither gathers nor repels particles.
    double nearLow = 0, nearHigh = 0, middle = 0;
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        // Between neighbour-list rebuilds a particle may sit just across a
        // face before it is wrapped: bin its azimuth in the sector.
        const double phi = std::fmod
        (
            std::atan2(ps.position[i].y(), ps.position[i].x()) + 2*M_PI,
            sectorAngle
        );
        if (phi < 0.2*sectorAngle) nearLow += ps.mass[i];
        else if (phi > 0.8*sectorAngle) nearHigh += ps.mass[i];
        else if (std::abs(phi - 0.5*sectorAngle) < 0.1*sectorAngle)
        {
            middle += ps.mass[i];
        }
    }
    EXPECT_NEAR(nearLow, middle, 0.2*middle);
    EXPECT_NEAR(nearHigh, middle, 0.2*middle);
}

TEST(RotationalPeriodic, everyLiveContactListedOnceWhileFastSpheresCrossTheSeam)
{
    // Fast particles reach ahead in the neighbour list (NeighbourList.H) also
    // next to the cyclic faces, meeting the particles beyond a face through
    // their ghosts. Checked against all pairs over all images: a shower of
    // fast spheres falls along both faces of the sector, crossing them as
    // it falls, onto a sleeping bed; every touching pair with an awake
    // particle is listed, and none twice.
    System system = test::walledSector(0.08);
    SleepSettings sleep;
    sleep.enabled = true;
    sleep.speed = 1e-3;
    sleep.steps = 500;
    sleep.wakeSpeed = 1e-2;
    system.setSleep(sleep);
    InsertionRegion region;
    region.lower = Vec3(0, 0, 0.01);
    region.upper = Vec3(0.08, 0.057, 0.05);
    std::vector<Inserter> inserters;
    inserters.emplace_back
    (
        "pour", region,
        std::vector<SizeClass>{{"d5", 0.005, 0.5, 0}, {"d11", 0.011, 0.5, 0}},
        0.3/0.2, 0.0, 0.2, Vec3::Zero(), 3
    );
    Simulation sim
    (
        std::move(system), std::move(inserters), {}, Vec3::Constant(-1),
        Vec3::Constant(1)
    );
    while (sim.system().time() < 1.0)
    {
        sim.step();
    }
    ASSERT_GT(sim.system().nAsleep(), 0.5*sim.system().particles().nLocal);

    // Spheres falling at 3-5 m/s within a few mm of either face, moving
    // across it.
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0, 1);
    const double sectorAngle = 2*M_PI/nSectors;
    for (int k = 0; k < 24; ++k)
    {
        const double rho = 0.02 + 0.05*unit(random);
        const bool low = k % 2 == 0;
        const double phi = low ? 0.004/rho : sectorAngle - 0.004/rho;
        const Vec3 across = (low ? -1.0 : 1.0)*0.3*tangential(phi);
        sim.system().addParticle
        (
            300000 + k, atAzimuth(rho, phi, 0.06 + 0.012*k),
            across + Vec3(0, 0, -3 - 2*unit(random)), Vec3::Zero(),
            k % 3 == 0 ? 0.0055 : 0.0025, 0, k % 3 == 0 ? 1 : 0
        );
    }

    std::size_t checks = 0, mostReaching = 0;
    ListCheck list;
    const long rebuildsBefore = sim.system().nRebuilds();
    const long steps = 4000;
    for (long step = 0; step < steps; ++step)
    {
        sim.step();
        mostReaching = std::max(mostReaching, sim.system().nReaching());
        if (step % 20 == 0 && sim.system().listIsCurrent())
        {
            ++checks;
            checkListedContacts(sim.system(), 300000, list);
        }
    }
    const double stepsPerRebuild =
        double(steps)/(sim.system().nRebuilds() - rebuildsBefore);
    std::cout << "    " << checks << " checks, " << list.live
              << " live contacts seen, " << list.acrossFaces
              << " of a shower sphere across a face, up to " << mostReaching
              << " reaching, " << stepsPerRebuild << " steps per rebuild\n";
    EXPECT_GE(mostReaching, 10u) << "fast spheres reached ahead";
    EXPECT_GT(list.acrossFaces, 20u) << "the shower touched particles across a face";
    EXPECT_EQ(list.missing, 0u);
    EXPECT_EQ(list.duplicated, 0u);
}

TEST(TranslationalPeriodic, everyLiveContactListedOnceWhileFastSpheresPourAcrossTheFaces)
{
    // The same check in a narrow column periodic in x and y (8 diameters
    // wide, as the fluidisation test): 3 mm spheres poured at 3 m/s onto
    // the floor reach ahead in the list and cross the periodic faces.
    const Material p = test::dri(), w = test::steel();
    const double width = 0.024;
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1),
        PeriodicBoundary::translational
        (
            Vec3::Zero(), Vec3(width, width, 1), {{true, true, false}}
        ),
        Vec3(0, 0, -9.81), 0.2*test::rayleighTime(p, 0.0015), 0.00075
    );
    InsertionRegion region;
    region.lower = Vec3(0, 0, 0.03);
    region.upper = Vec3(width, width, 0.06);
    std::vector<Inserter> inserters;
    inserters.emplace_back
    (
        "pour", region,
        std::vector<SizeClass>{{"d3", 0.003, 1.0, 0}},
        0.05/0.15, 0.0, 0.15, Vec3(0.5, 0.3, -3), 9
    );
    Simulation sim
    (
        std::move(system), std::move(inserters), {}, Vec3(-1, -1, -1),
        Vec3(1, 1, 1)
    );
    std::size_t checks = 0, mostReaching = 0;
    ListCheck list;
    while (sim.system().time() < 0.2)
    {
        sim.step();
        mostReaching = std::max(mostReaching, sim.system().nReaching());
        if (sim.system().stepCount() % 20 == 0 && sim.system().listIsCurrent())
        {
            ++checks;
            checkListedContacts(sim.system(), 0, list);
        }
    }
    std::cout << "    " << checks << " checks, " << list.live
              << " live contacts seen, " << list.acrossFaces
              << " across a face, up to " << mostReaching << " reaching, "
              << sim.system().particles().nLocal << " particles\n";
    EXPECT_GE(mostReaching, 20u) << "fast spheres reached ahead";
    EXPECT_GT(list.acrossFaces, 100u) << "contacts across the faces";
    EXPECT_EQ(list.missing, 0u);
    EXPECT_EQ(list.duplicated, 0u);
}
