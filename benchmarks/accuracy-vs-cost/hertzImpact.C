// accuracy-vs-cost: the Hertz impact of a 5 mm DRI sphere on the steel
// floor (the materials of doc/theory.md §2, tests/unit/TestScenes.H) at DEM time
// steps of 1-40% of its Rayleigh time T_R and at the default step of
// dem::stepRule (src/dem/TimeStep.H).
//
// For each step, as a fraction of T_R, one CSV line:
//   restitution error  max over v0 = 1, 3, 7 m/s and over 10 start phases
//                      of the contact within a step of |e_achieved - e|/e,
//                      for e = 0.5 and for e = 0.1 (achieved: rebound over
//                      impact speed)
//   contact time error max over the same speeds of |t - t_H|/t_H, e = 1
//                      (elastic), t_H = 2.868 (m*^2/(R* E*^2 v0))^(1/5);
//                      t from the first to the last step in contact, each
//                      end placed by linear interpolation of the overlap
//   overlap error      max of |d - d_H|/d_H, d_H = (15 m* v0^2/(16 E*
//                      sqrt(R*)))^(2/5), e = 1
//   steps per contact  t_H/dt at 7 m/s (the charge's largest impact)
//   cost               wall time per 1000 impacts (each speed and e,
//                      repeated); any scene's cost scales as 1/dt too.
//
// Usage: hertzImpact > hertzImpact.csv
#include "TestScenes.H"
#include "TimeStep.H"

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace dem;

namespace
{

struct Impact
{
    double restitution;
    double contactTime;
    double maxOverlap;
};

// The sphere starts `phase` of a step beyond the step at which the kick
// window of its contact first reaches the floor.
Impact impact(double e, double r, double v0, double dt, double phase)
{
    const Material p = test::dri(e), w = test::steel(e);
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1), PeriodicBoundary(),
        Vec3::Zero(), dt, 0.1*r
    );
    const double gap = (2 + phase)*v0*dt;
    system.addParticle
    (
        0, Vec3(0, 0, r + gap), Vec3(0, 0, -v0), Vec3::Zero(), r, 0, 0
    );
    const ParticleStore& ps = system.particles();
    Impact result{0, 0, 0};
    double previous = -gap, start = -1;
    double t = 0;
    for (int n = 0; n < 1000000; ++n)
    {
        system.step();
        t += dt;
        const double overlap = r - ps.position[0].z();
        if (overlap > 0 && start < 0)
        {
            start = t - dt*overlap/(overlap - previous);
        }
        result.maxOverlap = std::max(result.maxOverlap, overlap);
        if (overlap <= 0 && start >= 0)
        {
            const double end = t - dt*(-overlap)/(previous - overlap);
            result.contactTime = end - start;
            break;
        }
        previous = overlap;
    }
    result.restitution = ps.velocity[0].z()/v0;
    return result;
}

} // namespace

int main()
{
    const double r = 0.0025;
    const Material p = test::dri(1), w = test::steel(1);
    const double mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = test::effectiveYoungs(p, w);
    const double tR = test::rayleighTime(p, r);
    const double speeds[] = {1, 3, 7};
    auto hertzTime = [&](double v0)
    {
        return 2.868*std::pow(mass*mass/(r*eStar*eStar*v0), 0.2);
    };
    auto hertzOverlap = [&](double v0)
    {
        return std::pow(15*mass*v0*v0/(16*eStar*std::sqrt(r)), 0.4);
    };

    // The first system builds the damping calibration once (0.1 s): not
    // part of any impact's cost
    impact(0.5, r, 1, 0.2*tR, 0);
    impact(0.1, r, 1, 0.2*tR, 0);
    const double defaultStep = stepRule
    (
        test::particleAndWall(test::dri(0.5), test::steel(0.5)),
        {{"d5", 2*r, 1.0, 0}}, 7
    ).defaultStep;

    std::printf
    (
        "rayleighPercent,stepsPerContact7,restitutionError,"
        "restitutionError0.1,contactTimeError,overlapError,"
        "secondsPer1000Impacts\n"
    );
    const double defaultPercent = 100*defaultStep/tR;
    for
    (
        const double percent
      : {1.0, 2.0, 5.0, 10.0, defaultPercent, 20.0, 30.0, 40.0}
    )
    {
        const double dt = percent/100*tR;
        double eError = 0, eError01 = 0, tError = 0, dError = 0;
        int impacts = 0;
        const auto begin = std::chrono::steady_clock::now();
        double seconds = 0;
        for (int repeat = 0; seconds < 0.2 || repeat < 3; ++repeat)
        {
            for (const double v0 : speeds)
            {
                for (int k = 0; k < 10; ++k)
                {
                    const double phase = 0.1*k + 0.05;
                    eError = std::max(eError, std::abs
                    (
                        impact(0.5, r, v0, dt, phase).restitution/0.5 - 1
                    ));
                    eError01 = std::max(eError01, std::abs
                    (
                        impact(0.1, r, v0, dt, phase).restitution/0.1 - 1
                    ));
                }
                impacts += 20;
                const Impact elastic = impact(1, r, v0, dt, 0.37);
                tError = std::max
                (
                    tError,
                    std::abs(elastic.contactTime - hertzTime(v0))/hertzTime(v0)
                );
                dError = std::max
                (
                    dError,
                    std::abs(elastic.maxOverlap - hertzOverlap(v0))
                   /hertzOverlap(v0)
                );
                impacts += 1;
            }
            seconds = std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - begin
            ).count();
        }
        std::printf
        (
            "%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g\n", percent, hertzTime(7)/dt,
            eError, eError01, tError, dError, 1000*seconds/impacts
        );
    }
    return 0;
}
