#include "diffusion.H"
#include "addToRunTimeSelectionTable.H"
#include "entryChecks.H"
#include "divided.H"
#include "laplacianScheme.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "IStringStream.H"

namespace Foam
{
namespace voidageSchemes
{

defineTypeNameAndDebug(diffusion, 0);
addToRunTimeSelectionTable(voidageScheme, diffusion, dictionary);

const Enum<diffusion::depositKind> diffusion::depositNames
({
    {depositKind::layered, "layered"},
    {depositKind::divided, "divided"},
    {depositKind::centre, "centre"},
});

namespace
{

const int nSlabs = 7;

// Volume fraction of the unit sphere below the plane at height s (the cap
// volume pi (s + 1)^2 (2 - s)/3 over 4 pi/3)
scalar fractionBelow(scalar s)
{
    return sqr(s + 1)*(2 - s)/4;
}

// The height below which the fraction f of the unit sphere lies
scalar heightBelow(scalar f)
{
    scalar low = -1, high = 1;
    for (int i = 0; i < 60; ++i)
    {
        const scalar mid = 0.5*(low + high);
        (fractionBelow(mid) < f ? low : high) = mid;
    }
    return 0.5*(low + high);
}

// Centroid heights of nSlabs slabs of equal volume of the unit sphere:
// int s (1 - s^2) ds / int (1 - s^2) ds over each slab
std::vector<scalar> slabCentroids()
{
    std::vector<scalar> centroids;
    for (int k = 0; k < nSlabs; ++k)
    {
        const scalar a = heightBelow(scalar(k)/nSlabs);
        const scalar b = heightBelow(scalar(k + 1)/nSlabs);
        auto moment = [](scalar s) { return sqr(s)/2 - sqr(sqr(s))/4; };
        auto volume = [](scalar s) { return s - pow3(s)/3; };
        centroids.push_back
        (
            (moment(b) - moment(a))/(volume(b) - volume(a))
        );
    }
    return centroids;
}

} // namespace


diffusion::diffusion
(
    const fvMesh& mesh,
    const meshSearch& search,
    const dictionary& dict,
    const dem::System& dem
)
:
    voidageScheme(mesh, search, 0),
    deposit_(depositKind::layered),
    down_(gravityDirection(dem)),
    slabCentroids_(slabCentroids()),
    length_(0),
    verticalLength_(0),
    steps_(2),
    diffusivity_
    (
        IOobject
        (
            "voidageDiffusivity",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar(dimArea, Zero)
    ),
    nBarrierFaces_(0)
{
    checkKeywords
    (
        dict,
        {"scheme", "deposit", "length", "verticalLength", "steps", "minimum"}
    );
    deposit_ =
        selectedEnum(depositNames, "deposit", dict, depositKind::layered);
    const scalar meshSize = mag(mesh.bounds().span());
    const char* range = "(0, the mesh's diagonal]";
    length_ = scalarInRange(dict, "length", 0, meshSize, range, true);
    verticalLength_ = dict.found("verticalLength")
      ? scalarInRange(dict, "verticalLength", 0, meshSize, range, true)
      : length_;
    steps_ = dict.getOrDefault<label>("steps", 2);
    if (steps_ < 1 || steps_ > 20)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'steps' = " << steps_ << " is outside [1, 20]"
            << " (implicit steps of the diffusion)" << exit(FatalIOError);
    }
    setDiffusivity(dem);
}


void diffusion::setDiffusivity(const dem::System& dem)
{
    const scalar across = sqr(length_)/(2*steps_);
    const scalar along = sqr(verticalLength_)/(2*steps_);

    std::vector<const dem::PlaneWall*> planes;
    const dem::WallSet& walls = dem.walls();
    for (int w = 0; w < walls.size(); ++w)
    {
        if (walls.kind(w) == dem::WallSet::Kind::plane)
        {
            planes.push_back(&walls.plane(w));
        }
    }
    auto side = [](const dem::PlaneWall& plane, const vector& x)
    {
        return (dem::Vec3(x.x(), x.y(), x.z()) - plane.point)
            .dot(plane.normal);
    };
    // A face is closed when its owner's centre and the point beyond it (the
    // neighbour's centre, or the face centre on a boundary) are on opposite
    // sides of a plane wall, or the face lies in the plane.
    auto crossesWall = [&](const vector& a, const vector& b)
    {
        for (const dem::PlaneWall* plane : planes)
        {
            const scalar da = side(*plane, a), db = side(*plane, b);
            if (da*db < 0 || (db == 0 && da != 0))
            {
                return true;
            }
        }
        return false;
    };
    auto faceValue = [&](const vector& area, bool closed)
    {
        if (closed)
        {
            ++nBarrierFaces_;
            return scalar(0);
        }
        const scalar c2 = sqr((area/mag(area)) & down_);
        return across*(1 - c2) + along*c2;
    };

    const vectorField& C = mesh_.C().primitiveField();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    scalarField& internal = diffusivity_.primitiveFieldRef();
    forAll(internal, facei)
    {
        internal[facei] = faceValue
        (
            mesh_.Sf()[facei],
            crossesWall(C[owner[facei]], C[neighbour[facei]])
        );
    }
    forAll(diffusivity_.boundaryField(), patchi)
    {
        const fvPatch& patch = mesh_.boundary()[patchi];
        fvsPatchScalarField& values =
            diffusivity_.boundaryFieldRef()[patchi];
        const labelUList& faceCells = patch.faceCells();
        forAll(values, k)
        {
            values[k] = patch.coupled()
              ? faceValue
                (
                    patch.Sf()[k],
                    crossesWall(C[faceCells[k]], patch.Cf()[k])
                )
              : 0;
        }
    }
    reduce(nBarrierFaces_, sumOp<label>());
}


template<class Type>
void diffusion::diffuse(Field<Type>& values) const
{
    // A cell field of the values: zero gradient at the mesh's boundaries,
    // coupled across cyclic and processor faces (named by its type: the
    // mesh keeps each name's solver performance of one type)
    GeometricField<Type, fvPatchField, volMesh> field
    (
        IOobject
        (
            word("voidageAverage") + pTraits<Type>::typeName,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensioned<Type>(dimless, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
    field.primitiveFieldRef() = values;
    field.correctBoundaryConditions();

    tmp<fv::laplacianScheme<Type, scalar>> laplacian
    (
        fv::laplacianScheme<Type, scalar>::New
        (
            mesh_, IStringStream("Gauss linear uncorrected")()
        )
    );
    dictionary controls;
    controls.add("solver", "PCG");
    controls.add("preconditioner", "DIC");
    controls.add("tolerance", 1e-10);
    controls.add("relTol", 0);

    // The solves are the filter's, not the gas's: not in the log
    const int debug = SolverPerformance<Type>::debug;
    SolverPerformance<Type>::debug = 0;
    const scalarField& volume = mesh_.V();
    for (label step = 0; step < steps_; ++step)
    {
        fvMatrix<Type> eqn(-laplacian.ref().fvmLaplacian(diffusivity_, field));
        eqn.diag() += volume;
        eqn.source() += volume*field.primitiveField();
        eqn.solve(controls);
    }
    SolverPerformance<Type>::debug = debug;
    values = field.primitiveField();
}


void diffusion::addWeights
(
    const dem::PeriodicBoundary& periodic,
    const dem::Vec3& position,
    scalar radius,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    particleWeights& out
) const
{
    switch (deposit_)
    {
        case depositKind::layered:
            addLayeredWeights
            (
                periodic, position, radius, centreCell, centreRotation, out
            );
            break;
        case depositKind::divided:
            addDividedWeights
            (
                search_, periodic, position, radius, centreCell,
                centreRotation, out
            );
            break;
        case depositKind::centre:
            out.add(centreCell, 1, centreRotation);
            break;
    }
}


void diffusion::addLayeredWeights
(
    const dem::PeriodicBoundary& periodic,
    const dem::Vec3& position,
    scalar radius,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    particleWeights& out
) const
{
    const label first = out.size();
    const dem::Vec3 down(down_.x(), down_.y(), down_.z());
    for (const scalar s : slabCentroids_)
    {
        out.addPart
        (
            search_, periodic, position + radius*s*down, 1.0/nSlabs,
            centreCell, centreRotation, first
        );
    }
}


void diffusion::average(scalarField& alpha) const
{
    const scalar before = gSum(alpha*mesh_.V());
    diffuse(alpha);
    // Exact to round-off: the solve kept the volume to its tolerance
    const scalar after = gSum(alpha*mesh_.V());
    if (after > 0)
    {
        alpha *= before/after;
    }
}


void diffusion::averageVector(vectorField& values) const
{
    diffuse(values);
}


void diffusion::describe(Ostream& os) const
{
    os  << "diffusion (" << depositNames[deposit_]
        << " deposit) over length " << length_ << " m across gravity, "
        << verticalLength_ << " m along it (" << steps_ << " implicit steps; "
        << nBarrierFaces_ << " faces closed by DEM plane walls)";
}

} // End namespace voidageSchemes
} // End namespace Foam
