/*---------------------------------------------------------------------------*\
  burdenFoam: Test-cellPointInterpolation

Description
    Checks cellPointInterpolator (src/coupling) against OpenFOAM's own
    interpolationCellPoint on the case's mesh: a smooth, non-linear vector
    field (its patch values from the face centres), random points in the
    mesh's bounding box, each in the cell meshSearch finds for it. The two
    interpolations must agree to 1e-12 of the field's largest magnitude.
    Prints the points compared and the largest difference; exits 1 when it
    is above the tolerance.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "interpolationCellPoint.H"
#include "volPointInterpolation.H"
#include "meshSearch.H"
#include "Random.H"

#include "cellPointInterpolator.H"

namespace
{

Foam::vector smoothField(const Foam::point& x, const Foam::boundBox& box)
{
    using namespace Foam;
    const vector s = cmptDivide(x - box.min(), box.span());
    return vector
    (
        Foam::sin(3*s.x()) + s.y()*s.z(),
        Foam::cos(2*s.y())*s.x() + sqr(s.z()),
        Foam::exp(s.x() - s.z()) + s.x()*s.y()*s.z()
    );
}

}

int main(int argc, char *argv[])
{
    argList::addOption("points", "N", "points to compare (default 20000)");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label nPoints = args.getOrDefault<label>("points", 20000);
    const boundBox& box = mesh.bounds();

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        calculatedFvPatchVectorField::typeName
    );
    forAll(U, celli)
    {
        U[celli] = smoothField(mesh.C()[celli], box);
    }
    forAll(U.boundaryField(), patchi)
    {
        fvPatchVectorField& patchU = U.boundaryFieldRef()[patchi];
        if (!patchU.coupled())
        {
            forAll(patchU, facei)
            {
                patchU[facei] =
                    smoothField(mesh.Cf().boundaryField()[patchi][facei], box);
            }
        }
    }
    U.correctBoundaryConditions();

    const interpolationCellPoint<vector> reference(U);
    const cellPointInterpolator ours(mesh);
    const tmp<pointVectorField> pointU =
        volPointInterpolation::New(mesh).interpolate(U);

    meshSearch search(mesh);
    Random random(7);
    label compared = 0;
    scalar largestDifference = 0;
    scalar largestValue = 0;
    for (label k = 0; k < nPoints; ++k)
    {
        const point x =
            box.min() + cmptMultiply(random.sample01<vector>(), box.span());
        const label celli = search.findCell(x);
        if (celli < 0)
        {
            continue;
        }
        ++compared;
        const vector expected = reference.interpolate(x, celli);
        const vector got = ours.interpolate
        (
            U.primitiveField(), pointU().primitiveField(), celli, x
        );
        largestDifference = max(largestDifference, mag(got - expected));
        largestValue = max(largestValue, mag(expected));
    }

    const scalar tolerance = 1e-12;
    const scalar relative = largestDifference/max(largestValue, VSMALL);
    Info<< "cellPointInterpolation: " << compared << " points in "
        << mesh.nCells() << " cells, largest difference " << relative
        << " of the largest value " << largestValue << " (tolerance "
        << tolerance << ")" << endl;

    if (compared == 0 || !(relative <= tolerance))
    {
        Info<< "cellPointInterpolation: FAILED" << endl;
        return 1;
    }
    Info<< "cellPointInterpolation: passed" << endl;
    return 0;
}
