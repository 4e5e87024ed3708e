// Gas properties: transportProperties holds rho (for the particles' forces
// and the pressure in Pa) and the Newtonian nu; OpenFOAM's transport model
// reads it (transportModel Newtonian, the only one the drag laws allow).
Info<< "Reading field U" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
// Written with each time as U_0 (and read back with U): the particles'
// drag coefficients of a step are mapped with the gas velocity before its
// solve, and a restart maps them again with it (exact restart)
U.oldTime().writeOpt() = IOobject::AUTO_WRITE;
// (the transport model needs a flux; the coupled one, phi, follows below)
surfaceScalarField phiGas
(
    IOobject
    (
        "phiGas",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::flux(U)
);
singlePhaseTransportModel laminarTransport(U, phiGas);
const dictionary& transportProperties = laminarTransport;
if (transportProperties.get<word>("transportModel") != "Newtonian")
{
    FatalIOErrorInFunction(transportProperties)
        << "entry 'transportModel' = "
        << transportProperties.get<word>("transportModel")
        << ": the drag laws take a constant viscosity; only Newtonian is"
        << " allowed" << exit(FatalIOError);
}
const dimensionedScalar rho("rho", dimDensity, transportProperties);
const dimensionedScalar nu("nu", dimViscosity, transportProperties);
if (!(rho.value() > 0 && nu.value() > 0))
{
    FatalIOErrorInFunction(transportProperties)
        << "entries 'rho' = " << rho.value() << " and 'nu' = " << nu.value()
        << " must be > 0" << exit(FatalIOError);
}

const bool holdParticles =
    couplingProperties.getOrDefault<bool>("holdParticles", false);

// Divergence guard (pEqn.H): the largest Courant number of the predicted
// superficial flux, 0.5 deltaT sum_f |phi|/V, before the run is stopped.
// Not an accuracy limit (the implicit gas solve runs at Courant numbers of
// hundreds): it stops a solution that runs away to overflow.
const scalar maxCourant =
    couplingProperties.getOrDefault<scalar>("maxCourant", 1e5);
if (!(maxCourant > 0 && std::isfinite(maxCourant)))
{
    FatalIOErrorInFunction(couplingProperties)
        << "entry 'maxCourant' = " << maxCourant
        << " must be > 0 and finite" << exit(FatalIOError);
}
if (holdParticles)
{
    Info<< "Coupling: particles held fixed (holdParticles true)" << endl;
}

const dimensionedVector g
(
    "g",
    dimAcceleration,
    vector
    (
        dem.simulation().system().gravity().x(),
        dem.simulation().system().gravity().y(),
        dem.simulation().system().gravity().z()
    )
);

Info<< "Reading field p" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);


particleFluidCoupling coupling
(
    mesh, couplingProperties, rho.value(), nu.value(),
    dem.simulation().system()
);
// The mapping of the written time's step, with the gas velocity before
// that step's solve (U_0 on a restart; U at the start of a run)
coupling.map(dem.simulation().system(), U.oldTime());
coupling.voidage().oldTime();
const volScalarField& voidage = coupling.voidage();
const volScalarField& pressureVoidage = coupling.pressureVoidage();

// Superficial volume flux eps_f U_f . S
surfaceScalarField phi
(
    IOobject
    (
        "phi",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    fvc::interpolate(voidage)*fvc::flux(U)
);
phiGas = phi/fvc::interpolate(voidage);

// Gas stresses: OpenFOAM's turbulence models in the phase form, eps the
// phase fraction, phi its flux, phiGas = phi/eps_f the flux of U
// (gasTurbulenceModels.C; constant/turbulenceProperties)
autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
    turbulence
    (
        PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
        (
            voidage, U, phi, phiGas, laminarTransport
        )
    );
turbulence->validate();

pimpleControl pimple(mesh);

label pRefCell = 0;
scalar pRefValue = 0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// Kinematic pressure gradient of the particles' pressure-gradient force
// and of its reaction on the gas (the same field: exact exchange); from
// the pressure solution on (seriesPressureGradient.H), the plain gradient
// of the initial pressure before. Written with each time and read back on
// a restart: it follows from the last pressure corrector's conductance,
// which a restart cannot rebuild.
volVectorField gradP
(
    IOobject
    (
        "gradP",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    fvc::grad(p)
);

coupling.setParticleForces(dem.simulation().system(), U, gradP);
coupling.report(Info);
