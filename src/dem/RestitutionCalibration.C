#include "RestitutionCalibration.H"

#include <algorithm>
#include <cmath>

namespace dem
{

double textbookDampingBeta(double restitution)
{
    const double logE = std::log(restitution);
    return logE/std::sqrt(logE*logE + M_PI*M_PI);
}

namespace
{

// Acceleration of the dimensionless contact.
double contactAcceleration(double x, double v, double c, bool clamp)
{
    const double rootX = std::sqrt(std::max(x, 0.0));
    const double force = x*rootX + c*std::sqrt(rootX)*v;
    return clamp ? -std::max(force, 0.0) : -force;
}

} // namespace

double hertzRestitution(double beta, bool clampAttraction)
{
    // Classical RK4; the undamped contact lasts about 3.2 time units. The
    // x^(1/4) term is not smooth at x = 0, which limits the accuracy to
    // about 1e-6 in e at this step (checked against h/4): ample for the 1%
    // the restitution tests ask.
    const double c = -std::sqrt(5.0)*beta;
    const double h = 1e-4;
    double x = 0, v = 1;
    for (int step = 0; step < 10000000; ++step)
    {
        const double k1x = v;
        const double k1v = contactAcceleration(x, v, c, clampAttraction);
        const double k2x = v + 0.5*h*k1v;
        const double k2v =
            contactAcceleration(x + 0.5*h*k1x, k2x, c, clampAttraction);
        const double k3x = v + 0.5*h*k2v;
        const double k3v =
            contactAcceleration(x + 0.5*h*k2x, k3x, c, clampAttraction);
        const double k4x = v + h*k3v;
        const double k4v =
            contactAcceleration(x + h*k3x, k4x, c, clampAttraction);
        const double xNew = x + h/6*(k1x + 2*k2x + 2*k3x + k4x);
        const double vNew = v + h/6*(k1v + 2*k2v + 2*k3v + k4v);
        if (xNew <= 0 && step > 0)
        {
            // Separation inside this step: the velocity at x = 0 by linear
            // interpolation in x.
            const double w = x/(x - xNew);
            return -(v + w*(vNew - v));
        }
        x = xNew;
        v = vNew;
    }
    return 0;   // over-damped: never separates
}

double clampedDampingBeta(double restitution)
{
    if (restitution >= 1)
    {
        return 0;
    }
    // hertzRestitution falls monotonically as beta decreases from 0; the
    // clamped contact needs beta below -1 for e < 0.15 or so.
    double betaHigh = 0;            // e = 1
    double betaLow = -1;
    while (hertzRestitution(betaLow, true) > restitution && betaLow > -100)
    {
        betaHigh = betaLow;
        betaLow *= 2;
    }
    for (int iter = 0; iter < 40; ++iter)
    {
        const double beta = 0.5*(betaHigh + betaLow);
        if (hertzRestitution(beta, true) > restitution)
        {
            betaHigh = beta;
        }
        else
        {
            betaLow = beta;
        }
    }
    return 0.5*(betaHigh + betaLow);
}

} // namespace dem
