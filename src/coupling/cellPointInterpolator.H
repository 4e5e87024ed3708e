/*---------------------------------------------------------------------------*\
  burdenFoam: cellPointInterpolator

Description
    OpenFOAM's cellPoint interpolation (interpolationCellPoint, the one
    DPMFoam's tutorials use for the gas velocity at the parcels) at a point
    of a known cell, with the mesh's tetrahedra set up once.

    Each cell is cut into the tetrahedra of its centre and the triangles of
    its faces, fanned from each face's base point (polyMesh::tetBasePtIs,
    OpenFOAM's decomposition). In the tetrahedron that holds x, with
    barycentric coordinates (b_c, b_1, b_2, b_3) of the cell centre and
    the triangle's points,

        u(x) = b_c U_c + b_1 U_p1 + b_2 U_p2 + b_3 U_p3

    with U_p the point values of volPointInterpolation (inverse-distance
    means of the cells around a point, the patch values on boundaries).

    OpenFOAM's cellPointWeight searches the cell's tetrahedra for every
    point, building their lists and inverting their edge matrices each
    time; here the inverse matrices are kept (the mesh is static), which
    makes the interpolation several times cheaper and gives the same
    weights: the same tetrahedra in the same order, the same tolerance
    (SMALL) and arithmetic (tests/cases/cellPointInterpolation). A point in
    no tetrahedron of its cell (just outside it) takes the tetrahedron it
    is least outside of (the largest smallest coordinate), where OpenFOAM
    takes the nearest one: both extrapolate slightly.

SourceFiles
    cellPointInterpolator.C

\*---------------------------------------------------------------------------*/

#ifndef cellPointInterpolator_H
#define cellPointInterpolator_H

#include "polyMesh.H"
#include "tensor.H"
#include "triFace.H"

namespace Foam
{

class cellPointInterpolator
{
    // Per cell its tetrahedra [tetStart_[c], tetStart_[c + 1]): the
    // triangle's points, the inverse of the edge matrix (edges from the
    // triangle's last point), that point, and whether the tetrahedron is
    // not degenerate (|det|/V above SMALL)
    labelList tetStart_;
    List<triFace> triangle_;
    List<tensor> toBarycentric_;
    pointField origin_;
    boolList usable_;

public:

    explicit cellPointInterpolator(const polyMesh& mesh);

    //- cellPoint value at x in cell celli from the cell values and the
    //  point values (volPointInterpolation) of a field
    vector interpolate
    (
        const vectorField& cellValues,
        const vectorField& pointValues,
        label celli,
        const point& x
    ) const;
};

} // End namespace Foam

#endif
