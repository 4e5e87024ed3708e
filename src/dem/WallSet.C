#include "WallSet.H"

#include <limits>

namespace dem
{

int WallSet::addPlane
(
    const PlaneWall& w, int material, const std::string& name
)
{
    planes_.push_back(w);
    planes_.back().normal.normalize();
    entries_.push_back({Kind::plane, int(planes_.size()) - 1, material, name});
    return size() - 1;
}

int WallSet::addCylinder
(
    const CylinderWall& w, int material, const std::string& name
)
{
    cylinders_.push_back(w);
    cylinders_.back().axis.normalize();
    entries_.push_back
    (
        {Kind::cylinder, int(cylinders_.size()) - 1, material, name}
    );
    return size() - 1;
}

int WallSet::addCone(const ConeWall& w, int material, const std::string& name)
{
    cones_.push_back(w);
    cones_.back().axis.normalize();
    entries_.push_back({Kind::cone, int(cones_.size()) - 1, material, name});
    return size() - 1;
}

int WallSet::addMesh
(
    TriangleMeshWall mesh,
    double maxParticleRadius,
    int material,
    const std::string& name
)
{
    mesh.prepare(meshRadiusAllowance*maxParticleRadius);
    meshes_.push_back(std::move(mesh));
    entries_.push_back({Kind::mesh, int(meshes_.size()) - 1, material, name});
    return size() - 1;
}

double WallSet::largestTouchRadius(int wall) const
{
    const Entry& e = entries_[wall];
    return e.kind == Kind::mesh
      ? meshes_[e.index].preparedRadius()
      : std::numeric_limits<double>::infinity();
}

void WallSet::setCylinderRadius(int wall, double radius)
{
    cylinders_[entries_[wall].index].radius = radius;
}

double WallSet::gap(int wall, const Vec3& centre, double radius) const
{
    const Entry& e = entries_[wall];
    switch (e.kind)
    {
        case Kind::plane: return planes_[e.index].gap(centre, radius);
        case Kind::cylinder: return cylinders_[e.index].gap(centre, radius);
        case Kind::cone: return cones_[e.index].gap(centre, radius);
        case Kind::mesh:
        {
            // Distance to the bounding box: a lower bound of the gap.
            const TriangleMeshWall& m = meshes_[e.index];
            const Vec3 outside =
                (m.boundingBoxMin() - centre).cwiseMax(centre - m.boundingBoxMax())
               .cwiseMax(0.0);
            return outside.norm() - radius;
        }
    }
    return 0;
}

bool WallSet::overlaps(int wall, const Vec3& centre, double radius) const
{
    // gap() is exact for analytic walls and a lower bound (the bounding
    // box) for meshes: where it says "maybe", ask for the touches.
    if (gap(wall, centre, radius) >= 0)
    {
        return false;
    }
    if (entries_[wall].kind != Kind::mesh)
    {
        return true;
    }
    std::vector<WallTouch> touches;
    findTouches(wall, centre, radius, touches);
    return !touches.empty();
}

void WallSet::findTouches
(
    int wall,
    const Vec3& centre,
    double radius,
    std::vector<WallTouch>& out
) const
{
    const Entry& e = entries_[wall];
    switch (e.kind)
    {
        case Kind::plane:
            planes_[e.index].findTouches(centre, radius, out);
            break;
        case Kind::cylinder:
            cylinders_[e.index].findTouches(centre, radius, out);
            break;
        case Kind::cone:
            cones_[e.index].findTouches(centre, radius, out);
            break;
        case Kind::mesh:
            meshes_[e.index].findTouches(centre, radius, out);
            break;
    }
}

} // namespace dem
