#include "seriesPressureGradient.H"
#include "surfaceFields.H"
#include "fvcSurfaceIntegrate.H"

namespace Foam
{

tmp<volVectorField> seriesPressureGradient
(
    const volScalarField& p,
    const surfaceScalarField& phi,
    const volScalarField& conductance,
    const volVectorField& drive
)
{
    const fvMesh& mesh = p.mesh();
    const volVectorField& centres = mesh.C();
    const surfaceVectorField& faceCentres = mesh.Cf();
    surfaceScalarField pFace
    (
        IOobject("pFace", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(p.dimensions(), Zero)
    );

    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    forAll(neighbour, facei)
    {
        const label P = owner[facei], N = neighbour[facei];
        const vector& xf = faceCentres[facei];
        const scalar dP = conductance[P], dN = conductance[N];
        pFace[facei] =
        (
            dP*(p[P] + (drive[P] & (xf - centres[P])))
          + dN*(p[N] + (drive[N] & (xf - centres[N])))
        )/(dP + dN);
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        const fvPatchScalarField& pb = p.boundaryField()[patchi];
        scalarField& pf = pFace.boundaryFieldRef()[patchi];
        if (pb.coupled())
        {
            // This side's frame: the neighbour centre is x_P + delta
            const vectorField xf(patch.Cf());
            const vectorField xP(patch.Cn());
            const vectorField xN(xP + patch.delta());
            const scalarField pP(pb.patchInternalField());
            const scalarField pN(pb.patchNeighbourField());
            const fvPatchScalarField& db = conductance.boundaryField()[patchi];
            const scalarField dP(db.patchInternalField());
            const scalarField dN(db.patchNeighbourField());
            const fvPatchVectorField& bb = drive.boundaryField()[patchi];
            const vectorField bP(bb.patchInternalField());
            const vectorField bN(bb.patchNeighbourField());
            pf =
            (
                dP*(pP + (bP & (xf - xP))) + dN*(pN + (bN & (xf - xN)))
            )/(dP + dN);
        }
        else if (pb.fixesValue())
        {
            pf = pb;
        }
        else
        {
            // The boundary's half cell passes the patch's flux:
            // p_f = p_P + b_P.(x_f - x_P) - phi_b delta_P/(|S| D_P)
            const labelUList& cells = patch.faceCells();
            const vectorField xf(patch.Cf());
            const scalarField& phib = phi.boundaryField()[patchi];
            const scalarField& magSf = patch.magSf();
            const scalarField& deltaCoeffs = patch.deltaCoeffs();
            forAll(pf, facei)
            {
                const label P = cells[facei];
                pf[facei] =
                    p[P] + (drive[P] & (xf[facei] - centres[P]))
                  - phib[facei]/(magSf[facei]*deltaCoeffs[facei]*conductance[P]);
            }
        }
    }

    tmp<volVectorField> tgrad
    (
        new volVectorField
        (
            IOobject("seriesGrad(p)", mesh.time().timeName(), mesh),
            mesh,
            dimensionedVector(p.dimensions()/dimLength, Zero),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    tgrad.ref().primitiveFieldRef() =
        fvc::surfaceIntegrate(mesh.Sf()*pFace)().primitiveField();
    tgrad.ref().correctBoundaryConditions();
    return tgrad;
}

} // End namespace Foam
