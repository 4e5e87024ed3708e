{
    // Cell momentum: A U = H + eps g - eps_p grad(p); superficial flux.
    // Across a face the gas passes two half cells in series (a bed's face:
    // a free half cell and a packed one), so the face conductance D_f is
    // the series (harmonic) mean of the cells' D = eps eps_p/A, and the
    // cells' driving forces b = H/eps_p + (eps/eps_p) g, as pressure
    // gradients, are averaged:
    //     phi = D_f (b_f . S - snGrad(p)|S|)
    // (in a uniform region the usual eps (HbyA_f . S - eps_p snGrad(p)|S|/A)).
    const volScalarField rAU(1.0/UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    // The cells' conductance D and driving force b (the forces other than
    // the pressure, as a pressure gradient)
    const volScalarField conductance
    (
        "conductance", voidage*pressureVoidage*rAU
    );
    const volVectorField drive
    (
        "drive", HbyA/(pressureVoidage*rAU) + voidage/pressureVoidage*g
    );
    const surfaceScalarField pressureDiffusivity
    (
        "pressureDiffusivity", 1.0/fvc::interpolate(1.0/conductance)
    );
    surfaceScalarField phiHbyA("phiHbyA", pressureDiffusivity*fvc::flux(drive));

    // Fixed-flux pressure patches (walls, velocity inlets with gravity):
    // the superficial flux eps_b U_b . S exactly
    constrainPressure(p, voidage, U, phiHbyA, pressureDiffusivity);

    // Divergence guard before the pressure solve (OpenFOAM's linear
    // solvers cannot take non-finite or overflowing values): the
    // predicted flux must be finite and its Courant number below
    // maxCourant
    {
        const label nBad = nNonFinite(phiHbyA);
        const scalar courant = nBad > 0 ? GREAT : 0.5*runTime.deltaTValue()
           *gMax(fvc::surfaceSum(mag(phiHbyA))().primitiveField()/mesh.V().field());
        if (nBad > 0 || courant > maxCourant)
        {
            stopWithLastGoodState
            (
                "the gas solution diverges at time " + runTime.timeName()
              + ": the predicted flux phiHbyA is non-finite in "
              + Foam::name(nBad) + " faces, its Courant number "
              + Foam::name(courant) + " (limit 'maxCourant' "
              + Foam::name(maxCourant) + ", couplingProperties); a bad"
                " boundary value, or a CFD step too large?"
            );
        }
    }

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(pressureDiffusivity, p)
         ==
            fvc::div(phiHbyA) + fvc::ddt(voidage)
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux();
        }
    }

    // Continuity error of the mixture, d(eps)/dt + div(phi)
    {
        const volScalarField residual(fvc::ddt(voidage) + fvc::div(phi));
        Info<< "continuity error: sum |.| dt = "
            << runTime.deltaTValue()*gSum(mag(residual.primitiveField())*mesh.V())
              /gSum(mesh.V())
            << endl;
    }

    p.relax();
    // The pressure gradient of the corrector and of the particles' force
    // (seriesPressureGradient.H): face pressures where the two half cells,
    // with the conductance D and the drives of the flux above, pass the
    // solved flux, so the cell velocity below is the flux's (a box cell's
    // eps U is the mean of its faces' fluxes), at a bed's faces and next
    // to the inlet too
    gradP = seriesPressureGradient(p, phi, conductance, drive);
    U = HbyA + rAU*(voidage*g - pressureVoidage*gradP);
    U.correctBoundaryConditions();
}
