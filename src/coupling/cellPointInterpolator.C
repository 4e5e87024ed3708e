#include "cellPointInterpolator.H"

namespace Foam
{

cellPointInterpolator::cellPointInterpolator(const polyMesh& mesh)
:
    tetStart_(mesh.nCells() + 1, 0)
{
    const faceList& faces = mesh.faces();
    const cellList& cells = mesh.cells();
    const labelList& owner = mesh.faceOwner();
    const labelList& basePoint = mesh.tetBasePtIs();
    const pointField& points = mesh.points();
    const pointField& centres = mesh.cellCentres();
    const scalarField& volumes = mesh.cellVolumes();

    forAll(cells, celli)
    {
        label n = 0;
        for (const label facei : cells[celli])
        {
            n += faces[facei].size() - 2;
        }
        tetStart_[celli + 1] = tetStart_[celli] + n;
    }
    const label nTets = tetStart_[mesh.nCells()];
    triangle_.setSize(nTets);
    toBarycentric_.setSize(nTets);
    origin_.setSize(nTets);
    usable_.setSize(nTets);

    label tet = 0;
    forAll(cells, celli)
    {
        for (const label facei : cells[celli])
        {
            const face& f = faces[facei];
            // As tetIndices::faceTriIs: a face without a valid base point
            // (OpenFOAM warns) fans from its first point.
            const label base = max(basePoint[facei], 0);
            for (label k = 1; k < f.size() - 1; ++k, ++tet)
            {
                label a = (base + k) % f.size();
                label b = f.fcIndex(a);
                if (owner[facei] != celli)
                {
                    Swap(a, b);
                }
                const triFace tri(f[base], f[a], f[b]);
                // Edges of (centre, p1, p2) from p3, as tetrahedron::
                // pointToBarycentric
                const point& origin = points[tri[2]];
                const vector e0 = centres[celli] - origin;
                const vector e1 = points[tri[0]] - origin;
                const vector e2 = points[tri[1]] - origin;
                const tensor edges
                (
                    e0.x(), e1.x(), e2.x(),
                    e0.y(), e1.y(), e2.y(),
                    e0.z(), e1.z(), e2.z()
                );
                const scalar determinant = det(edges);
                const bool invertible = mag(determinant) >= SMALL;
                triangle_[tet] = tri;
                origin_[tet] = origin;
                usable_[tet] =
                    invertible && mag(determinant/volumes[celli]) > SMALL;
                toBarycentric_[tet] =
                    invertible ? inv(edges, determinant) : tensor::zero;
            }
        }
    }
}


vector cellPointInterpolator::interpolate
(
    const vectorField& cellValues,
    const vectorField& pointValues,
    label celli,
    const point& x
) const
{
    label chosen = -1;
    vector coordinates(Zero);
    scalar bestInside = -GREAT;
    for (label tet = tetStart_[celli]; tet < tetStart_[celli + 1]; ++tet)
    {
        if (!usable_[tet])
        {
            continue;
        }
        const vector b = toBarycentric_[tet] & (x - origin_[tet]);
        if
        (
            b.x() + SMALL > 0 && b.y() + SMALL > 0 && b.z() + SMALL > 0
         && b.x() + b.y() + b.z() < 1 + SMALL
        )
        {
            chosen = tet;
            coordinates = b;
            break;
        }
        const scalar inside =
            min(min(b.x(), b.y()), min(b.z(), 1 - cmptSum(b)));
        if (inside > bestInside)
        {
            bestInside = inside;
            chosen = tet;
            coordinates = b;
        }
    }
    if (chosen < 0)
    {
        return cellValues[celli];
    }
    const triFace& tri = triangle_[chosen];
    return
        cellValues[celli]*coordinates.x()
      + pointValues[tri[0]]*coordinates.y()
      + pointValues[tri[1]]*coordinates.z()
      + pointValues[tri[2]]*(1 - cmptSum(coordinates));
}

} // End namespace Foam
