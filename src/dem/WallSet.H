// Every wall of a scene, by kind, each with its material. Walls are numbered
// in the order they are added, for contact histories and the per-wall load.
#pragma once

#include "AnalyticWalls.H"
#include "TriangleMeshWall.H"

#include <string>
#include <vector>

namespace dem
{

class WallSet
{
public:
    enum class Kind { plane, cylinder, cone, mesh };

    int addPlane(const PlaneWall& w, int material, const std::string& name);
    int addCylinder
    (
        const CylinderWall& w, int material, const std::string& name
    );
    int addCone(const ConeWall& w, int material, const std::string& name);
    // A triangle-mesh wall (e.g. from STL) for particles of radius up to
    // maxParticleRadius (its bins take touch queries up to
    // meshRadiusAllowance times it: the contacts' kick window,
    // HertzMindlin.H, searches a sphere larger by dt/2 |v|).
    static constexpr double meshRadiusAllowance = 1.25;
    int addMesh
    (
        TriangleMeshWall mesh,
        double maxParticleRadius,
        int material,
        const std::string& name
    );
    const TriangleMeshWall& mesh(int wall) const
    {
        return meshes_[entries_[wall].index];
    }
    Kind kind(int wall) const { return entries_[wall].kind; }
    // The largest sphere findTouches takes for the wall (infinite but for
    // a mesh).
    double largestTouchRadius(int wall) const;
    const PlaneWall& plane(int wall) const
    {
        return planes_[entries_[wall].index];
    }

    // Material of a wall; `likeParticle` (-1) makes the wall meet each
    // particle with the particle's own material, as another particle would.
    static constexpr int likeParticle = -1;

    int size() const { return int(entries_.size()); }
    int material(int wall) const { return entries_[wall].material; }
    // The material a particle of `particleMaterial` meets at the wall.
    int materialMeeting(int wall, int particleMaterial) const
    {
        const int m = material(wall);
        return m == likeParticle ? particleMaterial : m;
    }
    const std::string& name(int wall) const { return entries_[wall].name; }

    // Gap between the sphere and the wall (negative when touching); a
    // large value when the sphere is nowhere near.
    double gap(int wall, const Vec3& centre, double radius) const;

    // Resizes cylinder wall `wall` (the periodic axis core).
    void setCylinderRadius(int wall, double radius);

    // Whether the sphere overlaps the wall (exact for every kind).
    bool overlaps(int wall, const Vec3& centre, double radius) const;

    void findTouches
    (
        int wall,
        const Vec3& centre,
        double radius,
        std::vector<WallTouch>& out
    ) const;

private:
    struct Entry
    {
        Kind kind;
        int index;      // into the vector of its kind
        int material;
        std::string name;
    };

    std::vector<Entry> entries_;
    std::vector<PlaneWall> planes_;
    std::vector<CylinderWall> cylinders_;
    std::vector<ConeWall> cones_;
    std::vector<TriangleMeshWall> meshes_;
};

} // namespace dem
