/*---------------------------------------------------------------------------*\
  burdenFoam: burdenFoam

Description
    Coupled unresolved CFD-DEM solver (doc/theory.md §1, §3): the volume-averaged
    Navier-Stokes equations (VANS) of an incompressible gas (laminar by
    default, OpenFOAM's turbulence models selectable) with a void fraction
    field, and the in-tree DEM (constant/demProperties,
    src/demFoam/demCase.H) advanced in sub-steps within each CFD step.
    With `gas false;` in constant/couplingProperties it runs the DEM only
    (no gas solve, no voidage mapping), like burdenDemFoam.

    Equations (eps void fraction, U interstitial gas velocity, p kinematic
    pressure = pressure/rho including the hydrostatic part, nu kinematic
    viscosity, g the DEM's gravity, phi = eps_f U_f . S the superficial face
    flux):

        d(eps)/dt + div(eps U) = 0

        d(eps U)/dt + div(eps U U) - div(eps nuEff (grad U + dev2(grad U^T)))
            = -eps_p grad(p) + eps g + (1/rho) S_drag

    with nuEff = nu (laminar) or nu + nut of the model selected in
    constant/turbulenceProperties (gasTurbulenceModels.C: RAS kEpsilon,
    realizableKE, kOmegaSST; LES Smagorinsky, WALE), whose transport
    equations carry eps as the phase fraction. The drag laws take the
    laminar nu.

    Momentum model B (default; the paper's eq. 4: -grad p on the fluid minus
    the particle-fluid interaction force F_pf, the particles feel the drag
    and the pressure-gradient force):
        fluid:      -grad(p) - F_pf/rho, F_pf per cell
                    = sum_i w_ic (f_d,i - V_i rho grad(p)) / V_c,
                    i.e. eps_p = eps_m = 1 - sum_i w_ic V_i/V_c (the mapped,
                    unsmoothed voidage) and S_drag = -sum_i w_ic f_d,i/V_c;
        particle i: f_d,i - V_i rho grad(p)  (plus gravity and contacts).
    Momentum model A (momentumModel A;): fluid -eps grad(p) - F_d/rho, i.e.
    eps_p = eps (the smoothed, clamped voidage of continuity), same
    S_drag; particles as in B. Without smoothing and clamping both are
    the same discrete equations.

    Drag (dragModel.H): f_d,i = K_i (u_f,i - v_i), entering the gas
    semi-implicitly, S_drag = sum_i w_ic K_i (v_i - U_c)/V_c with U_c
    implicit (fvm::Sp), so a dense bed is stable at a CFD step independent
    of the DEM step. The particles' forces are computed from the final U
    and p of a CFD step and act, constant, over all the DEM sub-steps of
    the next one: the momentum the gas gets in a step is minus what the
    particles get over the next, to round-off in every cell, clamped or
    not (model A with smoothing excepted; logged as the imbalance, of the
    total and of the worst cell, particleFluidCoupling.H). Over a run the
    two phases' momentum so differs from a balance only by the exchange in
    flight, deltaT times the last step's rate. The forces on a particle are
    explicit over a CFD step, so the step should stay below the shortest
    particle relaxation time m_i/K_i (warned, with the numbers, when not).

    Per CFD step t -> t + dt:
        1. DEM to t + dt (n sub-steps: the DEM step of demProperties,
           shortened to divide dt; the log gives n)
        2. particles mapped: eps, drag coefficient, particle velocity
        3. PIMPLE: momentum with the implicit drag, PISO pressure
           corrections: div(phi) = -d(eps)/dt with the superficial flux
               phi = D_f (b_f . S - snGrad(p)|S|),
               D = eps eps_p/A,  b = H/eps_p + (eps/eps_p) g,
           D_f the series (harmonic) mean of the two cells' D: at a bed's
           face, where eps jumps, the gas passes a free and a packed half
           cell in series. The cell velocity is U = H/A + (eps g - eps_p
           grad(p))/A with the Gauss gradient of the face pressures at
           which the two half cells, with the same D and b, pass the
           solved flux (seriesPressureGradient.H): a box cell's eps U is
           then the mean of its faces' fluxes, also at a bed's faces and
           next to an inlet, so the particles there get the drag of the
           gas that really passes them (with a linear face pressure a
           bed's first cell gets 3/4 of the bed's gradient: Ergun's
           pressure drop 10% low on an 8-cell bed)
        4. forces on the particles (ParticleStore::externalForce) from U
           and the same pressure gradient: the particles of a bed feel its
           pressure drop

    couplingProperties: gas, holdParticles (true: the DEM is not advanced,
    the particles stay where they start: fixed beds), dragModel,
    momentumModel, gasVelocity cell|cellPoint, voidage { scheme
    centre|divided|diffusion; its entries; minimum; } (voidageScheme.H).
    transportProperties: transportModel Newtonian, rho, nu.
    turbulenceProperties: simulationType laminar | RAS | LES.

    Written fields: U, p, phi, voidage, dragCoefficient (sum w K/V_c,
    kg/(m^3 s)), particleVelocity (volume-weighted mean per cell), U_0 and
    gradP (for restarts, below), and demState, particles.vtp in the time
    folders.

    Stability (the run stops or warns, it never diverges silently):
      - the particles' gas force is explicit over a CFD step, so a
        particle's slip relaxes as (1 - deltaT K/m) per step: deltaT above
        the shortest relaxation time m/K is warned (overshoot, with the
        numbers), above 2 m/K it diverges and is refused (at the start a
        FatalIOError on controlDict's deltaT, later a stop as below);
      - voidage below the clamp and particles larger than their cells are
        warned and counted (particleFluidCoupling.H);
      - non-finite values (NaN, inf) in U, p, phi, the particle forces or
        the DEM's particles stop the run with exit code 1, naming the
        field and the time. The last good state is written first: the
        current time with the DEM (advanced under the forces of the last
        good gas solution) and that gas solution, a consistent restart.
        If the DEM itself is non-finite nothing is written and the last
        written time is named. OpenFOAM's floating-point trap is switched
        off in coupled runs so that these checks, not a signal, end the
        run.

    Restart (startFrom latestTime): besides U, p, phi and the DEM's
    demState, a written time holds U_0 (the gas velocity before the step's
    solve, with which that step mapped the drag coefficients the particle
    forces use) and gradP (the pressure gradient of the particle forces and
    of the next momentum predictor), so a restart rebuilds the particle
    forces and continues as the straight run would, bit for bit over the
    200 steps of tests/cases/coupledRestart, given the doubles back:
    writeFormat binary or writePrecision 17 (else noted at the start).

    Runs decomposed (-parallel) too: the DEM's particles are owned by the
    processor of their cell (src/dem/Decomposition.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sigFpe.H"
#include "pimpleControl.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"

#include "caseGuards.H"
#include "entryChecks.H"
#include "sigFpe.H"
#include "demCase.H"
#include "particleFluidCoupling.H"
#include "seriesPressureGradient.H"

#include <chrono>
#include <cmath>

using namespace Foam;

namespace
{

// Number of values (cells and boundary faces) with a non-finite component
template<class Type, template<class> class PatchField, class GeoMesh>
label nNonFinite(const GeometricField<Type, PatchField, GeoMesh>& field)
{
    label n = 0;
    auto count = [&n](const UList<Type>& values)
    {
        for (const Type& value : values)
        {
            for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
            {
                if (!std::isfinite(component(value, d)))
                {
                    ++n;
                    break;
                }
            }
        }
    };
    count(field.primitiveField());
    forAll(field.boundaryField(), patchi)
    {
        count(field.boundaryField()[patchi]);
    }
    return returnReduce(n, sumOp<label>());
}


// Particles with a non-finite position or velocity
label nNonFiniteParticles(const dem::System& system)
{
    const dem::ParticleStore& p = system.particles();
    label n = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!p.position[i].allFinite() || !p.velocity[i].allFinite())
        {
            ++n;
        }
    }
    return returnReduce(n, sumOp<label>());
}

} // namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Coupled CFD-DEM (VANS gas + in-tree DEM) of a burdenFoam case"
    );
    #include "setRootCase.H"
    caseGuards::beforeTime(args);
    #include "createTime.H"

    // (parsed with the floating-point trap off: an entry that evaluates
    // to inf or nan reaches the checks, which name it)
    const IOdictionary couplingProperties = [&runTime]()
    {
        sigFpe::ignore untrapped;
        return IOdictionary
        (
            IOobject
            (
                "couplingProperties",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        );
    }();
    checkKeywords
    (
        couplingProperties,
        {
            "gas", "holdParticles", "maxCourant", "dragModel",
            "momentumModel", "gasVelocity", "voidage"
        }
    );
    const bool gas = couplingProperties.get<bool>("gas");

    if (!gas)
    {
        Info<< "Gas off: DEM only (no gas solve, no voidage mapping)" << nl
            << endl;
        const autoPtr<polyMesh> mesh = readMeshIfPresent(runTime);
        demCase dem(runTime, mesh.get());
        dem.runAlone(runTime);
        Info<< "End" << nl << endl;
        return 0;
    }

    // Non-finite values are caught by the checks of each step (header),
    // which write the last good state; the trap would abort without it.
    sigFpe::unset();

    #include "createMesh.H"

    demCase dem(runTime, &mesh, true);
    const label nSubSteps =
        label(std::round(runTime.deltaTValue()/dem.timeStep()));
    Info<< "DEM: time step " << dem.timeStep() << " s, " << nSubSteps
        << " sub-steps per CFD step " << runTime.deltaTValue() << " s"
        << nl << endl;
    if (runTime.value() == runTime.startTime().value())
    {
        dem.report(Info);
    }

    #include "createFields.H"

    // Exact restarts need the written doubles back (header)
    if
    (
        runTime.writeFormat() == IOstream::ASCII
     && IOstream::defaultPrecision() < 17
    )
    {
        Info<< "Restart: fields written in ascii with writePrecision "
            << IOstream::defaultPrecision() << ": a run restarted from a"
            << " written time continues close to, not exactly as, this run"
            << " (writeFormat binary or writePrecision 17 for exact"
            << " restarts)" << nl << endl;
    }

    // Explicit particle forces: refuse a CFD step that makes them diverge
    const scalar maxStableDeltaT = 2*coupling.minRelaxationTime();
    if (!holdParticles && runTime.deltaTValue() > maxStableDeltaT)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "entry 'deltaT' = " << runTime.deltaTValue() << " s is too"
            << " large for the coupling: the particles' gas forces are"
            << " explicit over a CFD step and diverge for deltaT above twice"
            << " the shortest particle relaxation time m/K = "
            << coupling.minRelaxationTime() << " s; allowed: deltaT < "
            << maxStableDeltaT << " s (below " << coupling.minRelaxationTime()
            << " s for no overshoot)" << exit(FatalIOError);
    }

    // The last good gas solution and its time (see the header: written
    // with the DEM when a step fails)
    volVectorField lastGoodU
    (
        IOobject("lastGoodU", runTime.timeName(), mesh), U
    );
    volScalarField lastGoodP
    (
        IOobject("lastGoodP", runTime.timeName(), mesh), p
    );
    surfaceScalarField lastGoodPhi
    (
        IOobject("lastGoodPhi", runTime.timeName(), mesh), phi
    );
    volVectorField lastGoodGradP
    (
        IOobject("lastGoodGradP", runTime.timeName(), mesh), gradP
    );
    word lastGoodTime = runTime.timeName();
    word lastWrittenTime = runTime.timeName();
    auto stopWithLastGoodState = [&](const std::string& reason)
    {
        U == lastGoodU;
        p == lastGoodP;
        phi == lastGoodPhi;
        gradP == lastGoodGradP;
        runTime.writeNow();
        dem.write();
        FatalErrorInFunction
            << reason.c_str() << nl << "    Written: time " << runTime.timeName()
            << ", the DEM at this time (advanced under the forces of the"
            << " last good gas solution) and that gas solution of time "
            << lastGoodTime << ": a restart point." << exit(FatalError);
    };

    Info<< nl << "Starting time loop" << nl << endl;
    label nOvershootSteps = 0;

    // Wall time of the parts of a coupled step (printed at the end)
    using clock = std::chrono::steady_clock;
    double demSeconds = 0, mappingSeconds = 0, gasSeconds = 0;
    auto since = [](clock::time_point start)
    {
        return std::chrono::duration<double>(clock::now() - start).count();
    };
    // The time as a whole number of steps from zero: a sum of deltaT from
    // the start and a start read from a folder name differ in the last
    // digits, and a time-dependent boundary value (a table) with them, so
    // a run and one restarted from any of its written times would part by
    // round-off. (Left alone if deltaT does not divide the time.)
    auto onStepGrid = [&runTime]()
    {
        const scalar dt = runTime.deltaTValue();
        const scalar steps = std::round(runTime.value()/dt);
        if (mag(runTime.value() - steps*dt) < 1e-6*dt)
        {
            runTime.setTime(steps*dt, runTime.timeIndex());
        }
    };
    onStepGrid();
    label nSteps = 0;
    while (runTime.run())
    {
        ++runTime;
        onStepGrid();
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // 1. DEM to the new time under the forces of the last gas state
        ++nSteps;
        clock::time_point start = clock::now();
        if (holdParticles)
        {
            dem.simulation().system().setTime
            (
                runTime.value(), dem.simulation().system().stepCount()
            );
        }
        else
        {
            dem.evolveTo(runTime.value());
            const label nBad = nNonFiniteParticles(dem.simulation().system());
            if (nBad > 0)
            {
                FatalErrorInFunction
                    << nBad << " particles have a non-finite position or"
                    << " velocity at time " << runTime.timeName()
                    << ": the DEM diverged. Nothing written; the last"
                    << " written time is " << lastWrittenTime
                    << exit(FatalError);
            }
        }

        demSeconds += since(start);

        // 2. Particles to the mesh
        start = clock::now();
        coupling.map(dem.simulation().system(), U);
        mappingSeconds += since(start);
        if (!holdParticles)
        {
            const scalar tau = coupling.minRelaxationTime();
            const scalar deltaT = runTime.deltaTValue();
            if (deltaT > 2*tau)
            {
                stopWithLastGoodState
                (
                    "the CFD step deltaT = " + Foam::name(deltaT)
                  + " s exceeds twice the shortest particle relaxation time"
                    " m/K = " + Foam::name(tau) + " s at time "
                  + runTime.timeName() + ": the particles' gas forces,"
                    " explicit over a step, diverge. Use deltaT < "
                  + Foam::name(2*tau) + " s (below m/K for no overshoot)"
                );
            }
            if (deltaT > tau && nOvershootSteps++ == 0)
            {
                WarningInFunction
                    << "the CFD step " << deltaT << " s exceeds the shortest"
                    << " particle relaxation time m/K " << tau << " s at"
                    << " time " << runTime.timeName() << ": the gas forces,"
                    << " held over a step, overshoot (they diverge above "
                    << 2*tau << " s); use a smaller deltaT. (Warned once;"
                    << " the steps are counted at the end.)" << endl;
            }
        }

        // 3. Gas
        start = clock::now();
        while (pimple.loop())
        {
            #include "UEqn.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
            if (pimple.turbCorr())
            {
                phiGas = phi/fvc::interpolate(voidage);
                laminarTransport.correct();
                turbulence->correct();
            }
        }
        gasSeconds += since(start);

        // 4. Forces on the particles for the next step
        start = clock::now();
        coupling.setParticleForces(dem.simulation().system(), U, gradP);
        mappingSeconds += since(start);
        coupling.report(Info);

        // Non-finite gas or forces: stop with the last good state
        {
            const label nU = nNonFinite(U), nP = nNonFinite(p);
            const label nPhi = nNonFinite(phi);
            const vector& force = coupling.momentumToParticles();
            const bool forceFinite = std::isfinite(force.x())
                && std::isfinite(force.y()) && std::isfinite(force.z());
            if (nU + nP + nPhi > 0 || !forceFinite)
            {
                stopWithLastGoodState
                (
                    "non-finite values at time " + runTime.timeName()
                  + ": U in " + Foam::name(nU) + ", p in "
                  + Foam::name(nP) + ", phi in " + Foam::name(nPhi)
                  + " cells or faces, particle forces "
                  + (forceFinite ? "finite" : "non-finite")
                  + ": the gas solution diverged (a bad boundary value,"
                    " or a CFD step too large?)"
                );
            }
            lastGoodU == U;
            lastGoodP == p;
            lastGoodPhi == phi;
            lastGoodGradP == gradP;
            lastGoodTime = runTime.timeName();
        }

        runTime.write();
        if (runTime.writeTime())
        {
            // (reported first: writing drops the contact list and ghosts,
            // as a restart would)
            dem.report(Info);
            dem.write();
            lastWrittenTime = runTime.timeName();
        }
        runTime.printExecutionTime(Info);
    }

    coupling.summary(Info);
    Info<< "Timing of " << nSteps << " coupled steps: DEM " << demSeconds
        << " s, voidage/drag mapping and particle forces " << mappingSeconds
        << " s, gas solve " << gasSeconds << " s" << endl;
    if (nOvershootSteps > 0)
    {
        Info<< "Coupling summary: deltaT exceeded the shortest particle"
            << " relaxation time in " << nOvershootSteps << " steps" << endl;
    }
    Info<< "End" << nl << endl;
    return 0;
}
