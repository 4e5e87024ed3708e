/*---------------------------------------------------------------------------*\
  burdenFoam: flapGeometry

Description
    Writes the walls of the one-eighth melter-gasifier scene (doc/theory.md §4)
    as ASCII STL, from one dictionary (system/flapGeometryDict, or -dict
    FILE):

        constant/geometry/vessel.stl     sector of the vessel: cylindrical
                                         wall r = radius, floor z = 0 and a
                                         flat top z = height (no dome)
        constant/geometry/innerPipe.stl  open tube (side surface only)
        constant/geometry/outerPipe.stl  open tube (side surface only)
        constant/geometry/flap.stl       the flap, a surface of no thickness

    and prints the flap's area (formula and summed STL triangles) and the
    areas all four shapes would have with the dimensions in the dictionary.
    A user's CAD STL may replace any of these files: demProperties only
    names the file.

Coordinates and conventions
    z up, the vessel axis is the z axis, the sector is 0 <= phi <=
    sectorAngle (phi from the x axis). Everything of the distributor lies in
    the vertical plane through the axis at phi = pipes.azimuth (default
    22.5 deg, the mid-plane of a 45 deg sector). In that plane
        e_r = (cos azimuth, sin azimuth, 0)   outward radial
        e_t = (-sin azimuth, cos azimuth, 0)  normal to the plane
        e_z                                    up
    beta = pipes.inclination, alpha = flap.angle, R_o, R_i = outer, inner
    pipe inner radius.

    Pipes: both coaxial, axis direction (flow) d = -sin(beta) e_r -
    cos(beta) e_z, i.e. pointing down and towards the vessel axis. The inner
    pipe outlet centre is O = outletRadius e_r + outletHeight e_z; the inner
    pipe runs from O back (up, outward) over innerPipe.length. The outer pipe
    ends at C = O + s d and runs back over outerPipe.length. Both ends are
    cut square (perpendicular to d).

    Hinge: the hinge axis is the horizontal line through H parallel to
    e_t, where H is the crown of the outer pipe's mouth, the point of its
    end rim nearest to the vessel axis and highest:
        H = C + R_o p,   p = -cos(beta) e_r + sin(beta) e_z.
    It lies flap.hingeDrop below the inner pipe outlet centre,
        z_H = outletHeight - hingeDrop,
    which fixes how far the outer pipe reaches past the inner one:
        s = (hingeDrop + R_o sin(beta))/cos(beta)
    (57.7 mm for the defaults). Why the crown: a hinge on the pipe's own
    rim needs no bracket dimension that the paper does not give, and from
    the axis side of the mouth the flap hangs under the stream.

    Flap: hangs from the hinge, its centre line going down along
        f = sin(alpha) e_r - cos(alpha) e_z,
    i.e. tilted by alpha from vertical with its lower end AWAY from the
    vessel axis, across the mouth. Why: the stream leaves the pipe at beta
    = 30 deg from vertical moving inwards; the flap catches it (the stream
    meets the flap at alpha + beta) and turns it to slide off the lower
    end moving outwards at alpha from vertical, so the larger alpha, the
    further out the DRI lands. This is how the distributor puts the peak
    between the axis and the wall (the experiment's ore-to-coal peak at
    550-650 mm of a 760 mm bed) instead of throwing it across the axis.
    The stream enters the flap plane
        R_o / sin(alpha + beta)
    below the hinge along f (70 mm for the defaults), +-R_i/sin(alpha +
    beta) for the stream's width, so a 150 mm flap takes all of it. The
    face towards the stream (outward, upper side) has the normal
        n = cos(alpha) e_r + sin(alpha) e_z;
    the STL facet normals of the flap point to that side.
    The flap plane is the plane through the hinge axis containing f; its
    two long edges (flat, arc, V) lie in it. The top corners of every shape
    lie on the hinge axis (the flap is hung by them), the lower end lies
    flap.length below the hinge along f, so its lowest point is at
    z_H - length cos(alpha) for every shape. With w = width, L = length:

      flat       rectangle w x L in the flap plane.
                 area A = w L
      trapezoid  in the flap plane, width w at the hinge narrowing linearly
                 to bottomWidth b at the lower end (symmetric about the
                 centre line), L along the centre line.
                 area A = (w + b) L / 2
      vShape     two planes meeting along the centre line (the crease),
                 which lies vDepth = h behind the flap plane (away from the
                 stream, along -n); the long edges lie in the flap plane.
                 vAngle, the included angle at the crease, may be given
                 instead: h = (w/2)/tan(vAngle/2).
                 area A = L sqrt(w^2 + 4 h^2)
      arc        a trough curved about an axis parallel to f: the cross
                 section is a circular arc of radius arcRadius = R and chord
                 w (so it spans 2 phi, sin(phi) = w/(2R)), concave side
                 facing the stream, its bottom line sagitta R(1 - cos(phi))
                 behind the flap plane.
                 area A = 2 R asin(w/(2R)) L
                 tessellated with N = arcSegments equal-angle strips (planar
                 rectangles): A_N = 2 N R sin(phi/N) L, so the STL area is
                 short of A by the relative error
                 1 - sin(x)/x < x^2/6, x = phi/N
                 (4.5e-5 for the defaults R = 0.1, w = 0.1, N = 32).

    The shapes bulge away from the stream (-n), i.e. away from the pipe;
    every point of the outer pipe's rim lies on the stream side of the
    flap plane, R_o cos(alpha + beta)(1 - cos t) in front of it, so a flap
    hung at the crown clears the outer pipe while alpha + beta < 90 deg
    (checked by sampling, which also refuses larger angles). It can cut the inner pipe when a negative hingeDrop
    makes the inner pipe stick out of the outer one (s < 0); that is
    refused naming 'hingeDrop' and the allowed range (found by bisection).

Bad input
    FatalIOError naming the entry and the allowed range: unknown shape,
    out-of-range numbers (e.g. "entry 'angle' = -3 is outside [0, 60]
    deg"), a flap that cuts a pipe's volume, parts outside the vessel
    (radius, height, sector; azimuth) or below the bed surface, a bed
    thicker than the vessel.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "dictionary.H"
#include "entryChecks.H"

#include "TriangleMeshWall.H"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace Foam;

namespace
{

using dem::Vec3;
using Tri = dem::TriangleMeshWall::Triangle;
const double degToRad = dem::pi/180.0;
const double inf = std::numeric_limits<double>::infinity();

std::string num(double x, int precision = 6)
{
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << std::setprecision(precision) << x;
    return os.str();
}

// num() for an Ostream (a std::string would be written in quotes).
struct NumText { std::string s; };
Ostream& operator<<(Ostream& os, const NumText& n)
{
    return os << n.s.c_str();
}
NumText numc(double x, int precision = 6) { return NumText{num(x, precision)}; }

std::string range(double lo, double hi, bool loClosed, bool hiClosed)
{
    return std::string(loClosed ? "[" : "(") + num(lo) + ", " + num(hi)
        + (hiClosed ? "]" : ")");
}

// Reads a scalar and refuses it outside the range, naming the entry.
double getInRange
(
    const dictionary& d, const word& key, double lo, double hi,
    bool loClosed, bool hiClosed, const std::string& unit
)
{
    const double v = d.get<scalar>(key);
    const bool ok =
        std::isfinite(v)
     && (loClosed ? v >= lo : v > lo)
     && (hiClosed ? v <= hi : v < hi);
    if (!ok)
    {
        FatalIOErrorInFunction(d)
            << "entry '" << key << "' = " << numc(v, 10) << " is outside "
            << range(lo, hi, loClosed, hiClosed).c_str() << ' ' << unit.c_str()
            << exit(FatalIOError);
    }
    return v;
}

label getCount(const dictionary& d, const word& key, label def, label lo)
{
    const label n = d.lookupOrDefault<label>(key, def);
    if (n < lo)
    {
        FatalIOErrorInFunction(d)
            << "entry '" << key << "' = " << n << " is outside ["
            << lo << ", inf)" << exit(FatalIOError);
    }
    return n;
}

struct Params
{
    // vessel
    double vesselRadius, vesselHeight, sectorAngle, bedThickness;
    // pipes
    double innerRadius, innerLength, outerRadius, outerLength;
    double inclination, outletRadius, outletHeight, azimuth;
    // flap
    word shape;
    double angle, width, length, hingeDrop;
    double arcRadius = 0, vDepth = 0, bottomWidth = 0;
    // tessellation
    label pipeSegments, arcSegments, vesselSegments;
    double maxEdge, vesselMaxEdge;
};

// Frame and key points of the distributor (see the header comment).
struct Frame
{
    Vec3 er, et, ez{0, 0, 1};
    Vec3 d, p, f, n, bulge;       // bulge = -n
    Vec3 innerOutlet, outerEnd, hinge;
    double s;                     // outer pipe reach past the inner outlet

    explicit Frame(const Params& P)
    {
        const double az = P.azimuth*degToRad;
        const double b = P.inclination*degToRad;
        const double a = P.angle*degToRad;
        er = Vec3(std::cos(az), std::sin(az), 0);
        et = Vec3(-std::sin(az), std::cos(az), 0);
        d = -std::sin(b)*er - std::cos(b)*ez;
        p = -std::cos(b)*er + std::sin(b)*ez;
        f = std::sin(a)*er - std::cos(a)*ez;
        n = std::cos(a)*er + std::sin(a)*ez;
        bulge = -n;
        innerOutlet = P.outletRadius*er + P.outletHeight*ez;
        s = (P.hingeDrop + P.outerRadius*std::sin(b))/std::cos(b);
        outerEnd = innerOutlet + s*d;
        hinge = outerEnd + P.outerRadius*p;
    }
};

// Flap surface point at u in [0, 1] across (from -e_t to +e_t) and v in
// [0, 1] along (hinge to lower end).
Vec3 flapPoint(const Params& P, const Frame& F, double u, double v)
{
    double t = 0, g = 0;
    const double w = P.width;
    if (P.shape == "arc")
    {
        const double phi = std::asin(w/(2*P.arcRadius));
        const double th = -phi + 2*phi*u;
        t = P.arcRadius*std::sin(th);
        g = P.arcRadius*(std::cos(th) - std::cos(phi));
    }
    else if (P.shape == "trapezoid")
    {
        const double halfWidth = 0.5*(w + (P.bottomWidth - w)*v);
        t = (2*u - 1)*halfWidth;
    }
    else
    {
        t = (u - 0.5)*w;
        if (P.shape == "vShape")
        {
            g = P.vDepth*(1 - 2*std::abs(t)/w);
        }
    }
    return F.hinge + t*F.et + P.length*v*F.f + g*F.bulge;
}

label flapAcross(const Params& P)
{
    if (P.shape == "arc") return P.arcSegments;
    label n = label(std::ceil(P.width/P.maxEdge - 1e-9));
    n = std::max<label>(n, 2);
    return n + n % 2;             // even: a vertex line on the centre line
}

label flapAlong(const Params& P)
{
    return std::max<label>(1, label(std::ceil(P.length/P.maxEdge - 1e-9)));
}

dem::TriangleMeshWall buildFlap(const Params& P, const Frame& F)
{
    const label nu = flapAcross(P), nv = flapAlong(P);
    std::vector<Vec3> pts;
    std::vector<Tri> tris;
    for (label j = 0; j <= nv; ++j)
    {
        for (label i = 0; i <= nu; ++i)
        {
            pts.push_back(flapPoint(P, F, double(i)/nu, double(j)/nv));
        }
    }
    auto id = [nu](label i, label j) { return int(j*(nu + 1) + i); };
    for (label j = 0; j < nv; ++j)
    {
        for (label i = 0; i < nu; ++i)
        {
            const int a = id(i, j), b = id(i + 1, j);
            const int c = id(i + 1, j + 1), e = id(i, j + 1);
            // (b - a) x (e - a) ~ e_t x f = -n: reversed, normals to +n
            tris.push_back({a, c, b});
            tris.push_back({a, e, c});
        }
    }
    return dem::TriangleMeshWall(std::move(pts), std::move(tris));
}

// Open tube ending at centre `end`, running back along -d over `length`;
// normals point into the tube.
dem::TriangleMeshWall buildTube
(
    const Frame& F, const Vec3& end, double radius, double length,
    label nAround, double maxEdge
)
{
    const label nAlong =
        std::max<label>(1, label(std::ceil(length/maxEdge - 1e-9)));
    std::vector<Vec3> pts;
    std::vector<Tri> tris;
    for (label k = 0; k <= nAlong; ++k)
    {
        const Vec3 c = end - F.d*(length*k/nAlong);
        for (label i = 0; i < nAround; ++i)
        {
            const double th = 2*dem::pi*i/nAround;
            pts.push_back
            (
                c + radius*(std::cos(th)*F.p + std::sin(th)*F.et)
            );
        }
    }
    auto id = [nAround](label i, label k)
    {
        return int(k*nAround + (i % nAround));
    };
    for (label k = 0; k < nAlong; ++k)
    {
        for (label i = 0; i < nAround; ++i)
        {
            // (b - a) ~ e_t at th = 0, (e - a) ~ -d: e_t x -d = -p, inward
            const int a = id(i, k), b = id(i + 1, k);
            const int c = id(i + 1, k + 1), e = id(i, k + 1);
            tris.push_back({a, b, c});
            tris.push_back({a, c, e});
        }
    }
    return dem::TriangleMeshWall(std::move(pts), std::move(tris));
}

// Sector wall r = R, floor z = 0 and top z = H; normals point inside.
dem::TriangleMeshWall buildVessel(const Params& P)
{
    const double R = P.vesselRadius, H = P.vesselHeight;
    const double span = P.sectorAngle*degToRad;
    const label nPhi = P.vesselSegments;
    const label nZ =
        std::max<label>(1, label(std::ceil(H/P.vesselMaxEdge - 1e-9)));
    const label nR =
        std::max<label>(1, label(std::ceil(R/P.vesselMaxEdge - 1e-9)));
    std::vector<Vec3> pts;
    std::vector<Tri> tris;
    auto dir = [&](label j)
    {
        const double ph = span*j/nPhi;
        return Vec3(std::cos(ph), std::sin(ph), 0);
    };

    // Wall: (b - a) ~ e_phi, (e - a) ~ e_z, e_phi x e_z = e_r: reversed
    const int w0 = int(pts.size());
    for (label k = 0; k <= nZ; ++k)
        for (label j = 0; j <= nPhi; ++j)
            pts.push_back(R*dir(j) + Vec3(0, 0, H*k/nZ));
    auto wid = [&](label j, label k) { return int(w0 + k*(nPhi + 1) + j); };
    for (label k = 0; k < nZ; ++k)
        for (label j = 0; j < nPhi; ++j)
        {
            const int a = wid(j, k), b = wid(j + 1, k);
            const int c = wid(j + 1, k + 1), e = wid(j, k + 1);
            tris.push_back({a, c, b});
            tris.push_back({a, e, c});
        }

    // Floor (normal +z) and top (normal -z): polar grid with a centre fan.
    for (const double z : {0.0, H})
    {
        const bool up = (z == 0.0);
        const int centre = int(pts.size());
        pts.push_back(Vec3(0, 0, z));
        const int r0 = int(pts.size());
        for (label k = 1; k <= nR; ++k)
            for (label j = 0; j <= nPhi; ++j)
                pts.push_back(R*k/nR*dir(j) + Vec3(0, 0, z));
        auto rid = [&](label j, label k)
        {
            return int(r0 + (k - 1)*(nPhi + 1) + j);
        };
        auto add = [&](int a, int b, int c)
        {
            // (b - a) ~ e_r, (c - a) ~ e_phi: e_r x e_phi = +z
            if (up) tris.push_back({a, b, c});
            else tris.push_back({a, c, b});
        };
        for (label j = 0; j < nPhi; ++j)
        {
            add(centre, rid(j, 1), rid(j + 1, 1));
            for (label k = 1; k < nR; ++k)
            {
                add(rid(j, k), rid(j, k + 1), rid(j + 1, k + 1));
                add(rid(j, k), rid(j + 1, k + 1), rid(j + 1, k));
            }
        }
    }
    return dem::TriangleMeshWall(std::move(pts), std::move(tris));
}

// How deep a point lies inside a solid cylinder ending at `end` (axis d,
// running back over `length`): > 0 inside.
double depthInTube
(
    const Vec3& x, const Vec3& end, const Vec3& d, double radius,
    double length
)
{
    const Vec3 rel = x - end;
    const double a = rel.dot(d);            // <= 0 along the tube
    const double rho = (rel - a*d).norm();
    return std::min({-a, a + length, radius - rho});
}

// Largest depth of the flap surface (sampled finely) inside either pipe's
// volume; which pipe in `which`.
double flapCutDepth(const Params& P, std::string& which)
{
    const Frame F(P);
    const int n = 200;
    double worst = -inf;
    for (int j = 0; j <= n; ++j)
    {
        for (int i = 0; i <= n; ++i)
        {
            const Vec3 x = flapPoint(P, F, double(i)/n, double(j)/n);
            const double di = depthInTube
            (
                x, F.innerOutlet, F.d, P.innerRadius, P.innerLength
            );
            const double dout = depthInTube
            (
                x, F.outerEnd, F.d, P.outerRadius, P.outerLength
            );
            if (di > worst) { worst = di; which = "inner pipe"; }
            if (dout > worst) { worst = dout; which = "outer pipe"; }
        }
    }
    return worst;
}

// Exact area of a shape with the dimensions of P (shape overridden).
double shapeArea(const Params& P, const word& shape)
{
    const double w = P.width, L = P.length;
    if (shape == "flat") return w*L;
    if (shape == "trapezoid") return 0.5*(w + P.bottomWidth)*L;
    if (shape == "vShape") return L*std::sqrt(w*w + 4*P.vDepth*P.vDepth);
    if (shape == "arc") return 2*P.arcRadius*std::asin(w/(2*P.arcRadius))*L;
    return 0;
}

const wordList shapes{"flat", "arc", "vShape", "trapezoid"};

} // namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Writes the melter-gasifier sector vessel, the DRI-flap distributor"
        " pipes and the flap as STL (constant/geometry/) from"
        " system/flapGeometryDict and prints the flap's area"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "read this dictionary instead");
    #include "setRootCase.H"

    const fileName dictFile =
        args.found("dict")
      ? args.get<fileName>("dict")
      : args.path()/"system"/"flapGeometryDict";
    IFstream is(dictFile);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot open " << dictFile << exit(FatalError);
    }
    const dictionary dict(is);

    Params P;

    // --- input, each entry refused outside its range ---------------------
    checkKeywords
    (
        dict,
        {"vessel", "innerPipe", "outerPipe", "pipes", "flap", "tessellation"},
        true
    );
    const dictionary& vd = dict.subDict("vessel");
    checkKeywords(vd, {"radius", "height", "sectorAngle", "bedThickness"});
    P.vesselRadius = getInRange(vd, "radius", 0, inf, false, false, "m");
    P.vesselHeight = getInRange(vd, "height", 0, inf, false, false, "m");
    P.sectorAngle = getInRange(vd, "sectorAngle", 0, 120, false, true, "deg");
    {
        const double N = 360/P.sectorAngle;
        if (std::abs(N - std::round(N)) > 1e-9*N)
        {
            FatalIOErrorInFunction(vd)
                << "entry 'sectorAngle' = " << numc(P.sectorAngle, 10)
                << " is not 360/N for an integer N >= 3"
                << exit(FatalIOError);
        }
    }
    P.bedThickness = getInRange
    (
        vd, "bedThickness", 0, P.vesselHeight, true, false,
        "m (below the vessel top, height " + num(P.vesselHeight) + " m)"
    );

    const dictionary& ipd = dict.subDict("innerPipe");
    const dictionary& opd = dict.subDict("outerPipe");
    checkKeywords(ipd, {"innerDiameter", "length"});
    checkKeywords(opd, {"innerDiameter", "length"});
    P.innerRadius =
        0.5*getInRange(ipd, "innerDiameter", 0, inf, false, false, "m");
    P.innerLength = getInRange(ipd, "length", 0, inf, false, false, "m");
    P.outerRadius = 0.5*getInRange
    (
        opd, "innerDiameter", 2*P.innerRadius, inf, false, false,
        "m (wider than the inner pipe)"
    );
    P.outerLength = getInRange(opd, "length", 0, inf, false, false, "m");

    const dictionary& pd = dict.subDict("pipes");
    checkKeywords
    (
        pd, {"inclination", "outletRadius", "outletHeight", "azimuth"}
    );
    P.inclination = getInRange(pd, "inclination", 0, 75, true, true, "deg");
    P.outletRadius = getInRange(pd, "outletRadius", 0, inf, true, false, "m");
    P.outletHeight = getInRange(pd, "outletHeight", 0, inf, false, false, "m");
    P.azimuth = getInRange(pd, "azimuth", -360, 360, true, true, "deg");

    const dictionary& fd = dict.subDict("flap");
    checkKeywords
    (
        fd,
        {
            "shape", "angle", "width", "length", "hingeDrop", "arcRadius",
            "vDepth", "vAngle", "bottomWidth"
        }
    );
    P.shape = fd.get<word>("shape");
    if (!shapes.found(P.shape))
    {
        FatalIOErrorInFunction(fd)
            << "entry 'shape' = " << P.shape
            << " is not one of (flat arc vShape trapezoid)"
            << exit(FatalIOError);
    }
    P.angle = getInRange(fd, "angle", 0, 60, true, true, "deg");
    P.width = getInRange(fd, "width", 0, inf, false, false, "m");
    P.length = getInRange(fd, "length", 0, inf, false, false, "m");
    P.hingeDrop = getInRange(fd, "hingeDrop", -inf, inf, false, false, "m");

    // Shape entries: required for the chosen shape, optional (area table)
    // otherwise.
    bool haveArc = false, haveV = false, haveTrap = false;
    if (P.shape == "arc" || fd.found("arcRadius"))
    {
        P.arcRadius = getInRange
        (
            fd, "arcRadius", 0.5*P.width, inf, true, false,
            "m (at least half the width " + num(P.width) + " m)"
        );
        haveArc = true;
    }
    if (P.shape == "vShape" || fd.found("vDepth") || fd.found("vAngle"))
    {
        if (fd.found("vAngle"))
        {
            const double va =
                getInRange(fd, "vAngle", 0, 180, false, false, "deg");
            P.vDepth = 0.5*P.width/std::tan(0.5*va*degToRad);
        }
        else
        {
            P.vDepth = getInRange(fd, "vDepth", 0, inf, false, false, "m");
        }
        haveV = true;
    }
    if (P.shape == "trapezoid" || fd.found("bottomWidth"))
    {
        P.bottomWidth = getInRange
        (
            fd, "bottomWidth", 0, P.width, false, false,
            "m (narrower than the width " + num(P.width) + " m)"
        );
        haveTrap = true;
    }

    const dictionary td = dict.subOrEmptyDict("tessellation");
    checkKeywords
    (
        td,
        {
            "pipeSegments", "arcSegments", "maxEdge", "vesselSegments",
            "vesselMaxEdge"
        }
    );
    P.pipeSegments = getCount(td, "pipeSegments", 48, 8);
    P.arcSegments = getCount(td, "arcSegments", 32, 2);
    if (P.arcSegments % 2)
    {
        FatalIOErrorInFunction(td)
            << "entry 'arcSegments' = " << P.arcSegments
            << " must be even (a vertex line on the flap's centre line)"
            << exit(FatalIOError);
    }
    P.vesselSegments = getCount(td, "vesselSegments", 45, 2);
    P.maxEdge = td.found("maxEdge")
      ? getInRange(td, "maxEdge", 0, inf, false, false, "m") : 0.02;
    P.vesselMaxEdge = td.found("vesselMaxEdge")
      ? getInRange(td, "vesselMaxEdge", 0, inf, false, false, "m") : 0.05;

    // --- the flap must not cut a pipe ------------------------------------
    {
        std::string which;
        const double depth = flapCutDepth(P, which);
        if (depth > 1e-9)
        {
            const Frame F(P);
            // s < 0: the inner pipe sticks out. Bisect the smallest
            // hingeDrop that clears it (s = 0 always does).
            const double safe = -P.outerRadius*std::sin(P.inclination*degToRad);
            std::string rangeText = "unknown";
            if (P.hingeDrop < safe)
            {
                Params Q = P;
                double lo = P.hingeDrop, hi = safe;
                for (int it = 0; it < 60; ++it)
                {
                    Q.hingeDrop = 0.5*(lo + hi);
                    std::string w;
                    (flapCutDepth(Q, w) > 1e-9 ? lo : hi) = Q.hingeDrop;
                }
                rangeText = "[" + num(hi, 4) + ", inf) m";
            }
            FatalIOErrorInFunction(fd)
                << "entry 'hingeDrop' = " << numc(P.hingeDrop, 10)
                << " (with 'angle' = " << numc(P.angle, 10) << " deg, shape "
                << P.shape << ") makes the flap cut the " << which.c_str()
                << ": a flap point lies " << numc(depth, 4)
                << " m inside its volume"
                << (F.s < 0
                    ? "; the inner pipe sticks out of the outer pipe by "
                      + num(-F.s, 4) + " m" : std::string()).c_str()
                << ". Allowed range of 'hingeDrop' with these pipes and"
                << " this flap: " << rangeText.c_str()
                << exit(FatalIOError);
        }
    }

    // --- build -----------------------------------------------------------
    const Frame F(P);
    const dem::TriangleMeshWall flap = buildFlap(P, F);
    const dem::TriangleMeshWall inner = buildTube
    (
        F, F.innerOutlet, P.innerRadius, P.innerLength, P.pipeSegments,
        P.maxEdge
    );
    const dem::TriangleMeshWall outer = buildTube
    (
        F, F.outerEnd, P.outerRadius, P.outerLength, P.pipeSegments,
        P.maxEdge
    );

    // --- every part inside the vessel, above the bed ---------------------
    {
        struct Extent { double rMax = 0, zMax = -inf, zMin = inf;
            double phiMin = inf, phiMax = -inf; std::string rPart, zPart; };
        Extent e;
        const std::vector<std::pair<std::string, const dem::TriangleMeshWall*>>
            parts{{"inner pipe", &inner}, {"outer pipe", &outer},
                  {"flap", &flap}};
        std::string lowPart;
        for (const auto& part : parts)
        {
            for (const Vec3& x : part.second->vertices())
            {
                const double r = std::hypot(x.x(), x.y());
                if (r > e.rMax) { e.rMax = r; e.rPart = part.first; }
                if (x.z() > e.zMax) { e.zMax = x.z(); e.zPart = part.first; }
                if (x.z() < e.zMin) { e.zMin = x.z(); lowPart = part.first; }
                // azimuth relative to the distributor plane, unwrapped
                const double rel = std::atan2(x.dot(F.et), x.dot(F.er));
                const double ph = P.azimuth + rel/degToRad;
                e.phiMin = std::min(e.phiMin, ph);
                e.phiMax = std::max(e.phiMax, ph);
            }
        }
        const double tol = 1e-12;
        if (e.rMax > P.vesselRadius*(1 + tol))
        {
            FatalIOErrorInFunction(vd)
                << "entry 'radius' = " << numc(P.vesselRadius, 10)
                << " is outside [" << numc(e.rMax) << ", inf) m: the "
                << e.rPart.c_str() << " reaches r = " << numc(e.rMax)
                << " m, outside the vessel (or move the pipes inwards:"
                << " pipes.outletRadius = " << numc(P.outletRadius) << ")"
                << exit(FatalIOError);
        }
        if (e.zMax > P.vesselHeight*(1 + tol))
        {
            FatalIOErrorInFunction(vd)
                << "entry 'height' = " << numc(P.vesselHeight, 10)
                << " is outside [" << numc(e.zMax) << ", inf) m: the "
                << e.zPart.c_str() << " reaches z = " << numc(e.zMax)
                << " m, above the vessel top (or lower pipes.outletHeight"
                << " = " << numc(P.outletHeight) << " or shorten the pipe)"
                << exit(FatalIOError);
        }
        if (e.zMin <= P.bedThickness)
        {
            FatalIOErrorInFunction(vd)
                << "entry 'bedThickness' = " << numc(P.bedThickness, 10)
                << " is outside [0, " << numc(std::min(e.zMin, P.vesselHeight))
                << ") m: the " << lowPart.c_str() << " reaches down to z = "
                << numc(e.zMin) << " m, into the bed (or raise"
                << " pipes.outletHeight = " << numc(P.outletHeight) << ")"
                << exit(FatalIOError);
        }
        const double phiTol = 1e-9;
        if (e.phiMin < -phiTol || e.phiMax > P.sectorAngle + phiTol)
        {
            FatalIOErrorInFunction(pd)
                << "entry 'azimuth' = " << numc(P.azimuth, 10)
                << " is outside ["
                << numc(P.azimuth - e.phiMin) << ", "
                << numc(P.azimuth + P.sectorAngle - e.phiMax)
                << "] deg: the parts span azimuths " << numc(e.phiMin)
                << " to " << numc(e.phiMax) << " deg, outside the sector [0, "
                << numc(P.sectorAngle) << "] deg (vessel.sectorAngle)"
                << exit(FatalIOError);
        }
    }

    const dem::TriangleMeshWall vessel = buildVessel(P);

    // --- write -----------------------------------------------------------
    const fileName outDir = args.path()/"constant"/"geometry";
    mkDir(outDir);
    try
    {
        vessel.writeStl(outDir/"vessel.stl", "vessel");
        inner.writeStl(outDir/"innerPipe.stl", "innerPipe");
        outer.writeStl(outDir/"outerPipe.stl", "outerPipe");
        flap.writeStl(outDir/"flap.stl", "flap");
    }
    catch (const std::exception& ex)
    {
        FatalErrorInFunction << ex.what() << exit(FatalError);
    }

    // --- report ----------------------------------------------------------
    auto vec = [](const Vec3& x)
    {
        return "(" + num(x.x(), 10) + " " + num(x.y(), 10) + " "
            + num(x.z(), 10) + ")";
    };
    const double tipZ = F.hinge.z() - P.length*std::cos(P.angle*degToRad);
    Info<< "Vessel: radius " << numc(P.vesselRadius) << " m, height "
        << numc(P.vesselHeight) << " m, sector 0 to " << numc(P.sectorAngle)
        << " deg, bed " << numc(P.bedThickness) << " m thick" << nl
        << "Pipes: inclination " << numc(P.inclination)
        << " deg from vertical towards the axis, azimuth "
        << numc(P.azimuth) << " deg" << nl
        << "  inner pipe outlet centre " << vec(F.innerOutlet).c_str()
        << ", inner diameter " << numc(2*P.innerRadius) << " m" << nl
        << "  outer pipe end centre " << vec(F.outerEnd).c_str()
        << " (" << numc(F.s, 6) << " m past the inner outlet), inner diameter "
        << numc(2*P.outerRadius) << " m" << nl
        << "Flap: shape " << P.shape << ", angle " << numc(P.angle, 10)
        << " deg from vertical (lower end away from the axis)" << nl
        << "  hinge axis through " << vec(F.hinge).c_str() << " along "
        << vec(F.et).c_str() << ", " << numc(P.hingeDrop, 10)
        << " m below the inner pipe outlet" << nl
        << "  lower end at z = " << numc(tipZ, 10) << " m, "
        << numc(tipZ - P.bedThickness, 6)
        << " m above the bed surface" << nl;

    const double exact = shapeArea(P, P.shape);
    const double stl = flap.area();
    Info<< "  area (formula)       " << numc(exact, 15) << " m^2" << nl
        << "  area (STL triangles) " << numc(stl, 15) << " m^2, "
        << flap.nTriangles() << " triangles, relative difference "
        << numc((stl - exact)/exact, 3) << nl;
    if (P.shape == "arc")
    {
        const double phi = std::asin(P.width/(2*P.arcRadius));
        const double x = phi/P.arcSegments;
        const double tess = 2*P.arcSegments*P.arcRadius*std::sin(x)*P.length;
        Info<< "  area (tessellated)   " << numc(tess, 15)
            << " m^2 = 2 N R sin(phi/N) L, N = " << P.arcSegments
            << "; tessellation error bound x^2/6 = " << numc(x*x/6, 3)
            << " (relative, x = phi/N)" << nl;
    }
    Info<< "Flap areas with these dimensions:";
    for (const word& sh : shapes)
    {
        if
        (
            sh == "flat" || (sh == "arc" && haveArc) || (sh == "vShape" && haveV)
         || (sh == "trapezoid" && haveTrap)
        )
        {
            Info<< "  " << sh << ' ' << numc(shapeArea(P, sh), 10);
        }
    }
    Info<< " m^2" << nl
        << "Wrote " << (outDir/"vessel.stl").c_str() << " (" << vessel.nTriangles()
        << " triangles), innerPipe.stl (" << inner.nTriangles()
        << "), outerPipe.stl (" << outer.nTriangles() << "), flap.stl ("
        << flap.nTriangles() << ")" << nl << nl
        << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
