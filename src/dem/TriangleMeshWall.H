// Static triangle-mesh wall (STL geometry) for DEM spheres.
//
// The mesh is read from ASCII or binary STL, or built from vertices and
// triangles; duplicate STL corners are merged so triangles share vertices.
// Per-triangle data (edges, unit normal, plane offset, bounding sphere) are
// stored once in a flat array, and prepare(maxRadius) bins the triangles in a
// uniform grid, so findTouches() visits only the triangles that can reach
// the sphere's centre. findTouches() is const and keeps its scratch list per
// thread, so several threads may query one wall at once.
//
// Which touches are returned (one per physical contact)
// -----------------------------------------------------
// A sphere touching the wall is usually within reach of several triangles
// that describe the same contact: the two triangles of a square split along
// its diagonal, the eight triangles of a fan around a vertex, the two faces
// of a convex edge, the neighbours of the facet it rests on. For every
// triangle within reach a candidate is computed: its closest point c_k
// (Ericson, Real-Time Collision Detection, 5.1.5, classified as face
// interior, edge or vertex), the distance d_k < r and the unit normal n_k
// from c_k towards the centre x. Two steps reduce them to contacts:
//
// 1. Keep a candidate only if c_k is a local minimum of the distance from x
//    over the whole mesh surface, i.e. the surface turns away from the
//    sphere in every direction from c_k:
//      - face interior: always (foot of the perpendicular);
//      - a point c on an edge: iff (x - c) . (w - c) <= 0 for the vertex w
//        opposite the edge in every triangle sharing it (moving from c into
//        that triangle brings no point nearer; along the edge c is already
//        the nearest point);
//      - a vertex v: iff (x - v) . (w - v) <= 0 for every vertex w joined to
//        v by an edge (these edges span the directions into all triangles
//        around v).
//    An edge or vertex point that fails is only the end of one triangle's
//    search; a neighbouring triangle has a nearer point, where the contact
//    is found. The nearest candidate is the mesh's closest point, hence a
//    local minimum: it is accepted untested, so rounding cannot lose it.
// 2. Sort the kept candidates by increasing d_k; accept k only if, for every
//    touch j accepted before it,  n_j . (c_k - c_j) > tol  (tol: rounding,
//    see appendContacts in the .C). The tangent plane of touch j cuts
//    from the sphere the cap that touch j counts as overlap; a c_k on or
//    behind it lies in that cap, within the overlap already counted. This
//    removes the same point found from several triangles (an edge from both
//    sides, a vertex from its fan, a centre exactly over a shared edge,
//    coincident facets) and minima hidden behind a nearer contact (the far
//    face of a thin plate).
//
// Consequences, with no per-mesh special cases or angle thresholds:
//   - flat wall, any tessellation: one touch, whether the centre is over a
//     triangle, a shared edge, a vertex fan, or over one triangle but within
//     reach of its neighbour's edge.
//   - convex edges, vertices and ridges of any angle: one touch, at the
//     nearest face, edge or vertex (outside a convex solid the distance has
//     one minimum, and the solid lies behind its tangent plane).
//   - concave corners (floor meeting a wall, V-groove, inside corner of a
//     box, a sphere resting on two ridges): one touch per face or ridge.
//   - curved concave tessellations (inside of a meshed cylinder or bowl):
//     the edges and vertices of facets beyond the nearest one are not local
//     minima. Step 2 alone would keep them, because the surface curves up
//     in front of the nearest tangent plane (measured: 0.42 spurious touches
//     per touching sphere inside a 10k-triangle cylinder, 0.17 on a gently
//     wavy plane).
// Step 1 needs connectivity; the constructor therefore merges coincident
// vertices, so triangle soups work too.
//
// Known limitation, inherent to one-touch-per-facet contacts: at a shallow
// concave edge (facet normals differing by a small angle t, e.g. inside a
// tessellated cylinder), a centre between the two facets' normal planes
// through the shared edge (a band of width about d*tan(t)) has its foot
// inside both facets, two genuine local minima each in front of the other's
// plane: two touches of nearly equal overlap, so the wall force doubles in
// that band and jumps at its borders. On a cylinder of radius R this affects
// a fraction of about d/R of the wall positions at any tessellation, d the
// centre's distance to the wall; an analytic CylinderWall (AnalyticWalls.H)
// or area-weighted facet contacts avoid it.
#pragma once

#include "Types.H"
#include "WallTouch.H"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dem
{

// The part of a triangle that holds the point closest to a query point.
enum class TriangleFeature
{
    face,
    edge,
    vertex
};

struct TriangleClosestPoint
{
    Vec3 point;
    TriangleFeature feature;
    // Which edge or vertex: edges 0, 1, 2 = ab, bc, ca; vertices 0, 1, 2 =
    // a, b, c; 0 for the face.
    int index;
};

class TriangleMeshWall
{
public:

    // Vertex indices of one triangle; its normal follows the right-hand rule.
    using Triangle = std::array<int, 3>;

    // Reads ASCII or binary STL into the constructor below. Throws
    // InputError naming the file for a missing, truncated or malformed
    // file, or one with no usable facet.
    static TriangleMeshWall readStl(const std::string& fileName);

    // Vertices closer than 1e-12 of the bounding-box diagonal are merged
    // into the first of them (STL stores every facet's corners separately),
    // keeping the order of the others. Triangles of zero area (height below
    // 1e-10 of their longest edge, which includes repeated vertices) are
    // dropped and counted. Throws std::invalid_argument for an index out of
    // range, a non-finite vertex or no triangle of non-zero area.
    TriangleMeshWall
    (
        std::vector<Vec3> vertices, std::vector<Triangle> triangles
    );

    // Closest point of triangle (a, b, c) to p, by Voronoi region of the
    // triangle's features (Ericson, Real-Time Collision Detection, 5.1.5).
    static TriangleClosestPoint closestPointOnTriangle
    (
        const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c
    );

    // STL output with 17 significant digits, so that reading it back gives
    // the same coordinates bit for bit.
    void writeStl
    (
        const std::string& fileName, const std::string& solidName
    ) const;

    // Binary STL output (single precision, as the format prescribes). The
    // 80-byte header holds solidName but never starts with "solid", so that
    // readers which sniff the first bytes do not take it for ASCII.
    void writeStlBinary
    (
        const std::string& fileName, const std::string& solidName
    ) const;

    // Moves, rotates or scales the mesh (the linear part must be
    // invertible). Rebuilds the bins if prepare() was called before.
    void transform(const Eigen::Affine3d& transformation);

    // Builds the bins for spheres of radius up to maxRadius. Must be called
    // before findTouches(), and again to allow larger spheres.
    void prepare(double maxRadius);

    // Appends one WallTouch per physical contact of the sphere with the
    // mesh (rule in the header comment). Needs prepare(R) with radius <= R.
    void findTouches
    (
        const Vec3& centre, double radius, std::vector<WallTouch>& out
    ) const;

    // The same result as findTouches(), found by testing every triangle: the
    // reference that the bins are verified against; needs no prepare().
    void findTouchesBruteForce
    (
        const Vec3& centre, double radius, std::vector<WallTouch>& out
    ) const;

    std::size_t nTriangles() const { return triangles_.size(); }
    std::size_t nDroppedDegenerate() const { return nDroppedDegenerate_; }
    const std::vector<Vec3>& vertices() const { return vertices_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }

    double area() const { return area_; }
    const Vec3& boundingBoxMin() const { return boundingBoxMin_; }
    const Vec3& boundingBoxMax() const { return boundingBoxMax_; }

    // Largest sphere radius the bins were built for; 0 before prepare().
    double preparedRadius() const { return maxRadius_; }

private:

    // What a contact query needs of one triangle, stored contiguously.
    struct PackedTriangle
    {
        Vec3 a;
        Vec3 ab;                // b - a
        Vec3 ac;                // c - a
        Vec3 normal;            // unit, right-hand rule over (a, b, c)
        double planeOffset;     // normal . a
        Vec3 centroid;
        double boundingRadius;  // largest distance centroid to a vertex
    };

    // The closest point of one triangle to a query centre, within reach.
    struct Candidate
    {
        WallTouch touch;
        std::int32_t triangle;
        TriangleFeature feature;
        int index;              // edge or vertex, as in TriangleClosestPoint
    };

    // Builds the edge and vertex-neighbour tables from the triangles.
    void computeConnectivity();

    // Recomputes packed triangles, area and bounding box from the vertices.
    void computeTriangleData();

    // Appends the candidate of triangle t if it is within reach.
    void addCandidate
    (
        std::size_t t,
        const Vec3& centre,
        double radius,
        std::vector<Candidate>& candidates
    ) const;

    // Step 1 of the rule for an edge or vertex candidate.
    bool isLocalMinimum
    (
        const Candidate& candidate, const Vec3& centre, double radius
    ) const;

    // Applies the rule to the candidates and appends the contacts to out.
    void appendContacts
    (
        std::vector<Candidate>& candidates,
        const Vec3& centre,
        double radius,
        std::vector<WallTouch>& out
    ) const;

    std::vector<Vec3> vertices_;
    std::vector<Triangle> triangles_;
    std::size_t nDroppedDegenerate_ = 0;

    // Connectivity, as compressed rows. triangleEdges_[t] are the edges ab,
    // bc, ca of triangle t. The triangles sharing edge e have the vertices
    // edgeOpposite_[edgeStart_[e] .. edgeStart_[e+1]) opposite it. Vertex v
    // is joined by an edge to the vertices
    // vertexNeighbours_[neighbourStart_[v] .. neighbourStart_[v+1]).
    std::vector<std::array<int, 3>> triangleEdges_;
    std::vector<int> edgeStart_;
    std::vector<int> edgeOpposite_;
    std::vector<int> neighbourStart_;
    std::vector<int> vertexNeighbours_;

    std::vector<PackedTriangle> packed_;
    double area_ = 0;
    Vec3 boundingBoxMin_ = Vec3::Zero();
    Vec3 boundingBoxMax_ = Vec3::Zero();
    double coordinateScale_ = 0;    // largest |coordinate|, sets rounding

    // Uniform grid over the bounding box grown by maxRadius_. Bin b lists,
    // in binTriangles_[binStart_[b] .. binStart_[b+1]), every triangle that
    // comes within maxRadius_ of some point of the bin, so a query reads only
    // the bin holding the sphere's centre.
    double maxRadius_ = 0;
    Vec3 gridOrigin_ = Vec3::Zero();
    double inverseBinSize_ = 0;
    std::array<int, 3> binCount_ = {0, 0, 0};
    std::vector<std::int32_t> binStart_;
    std::vector<std::int32_t> binTriangles_;
};

} // namespace dem
