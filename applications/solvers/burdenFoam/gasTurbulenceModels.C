/*---------------------------------------------------------------------------*\
  burdenFoam: the gas's run-time selectable turbulence models

Description
    OpenFOAM's turbulence models in their phase form, in which every stress
    carries the void fraction eps of the gas (createFields.H):
        div(eps nuEff (grad U + dev2(grad U^T)))
    instantiated here for the incompressible gas with a Newtonian
    transport model (OpenFOAM builds them as libraries only for the
    single-phase form). Selected in constant/turbulenceProperties:
    simulationType laminar (Stokes: nuEff = nu, the default of the
    tutorials and tests), RAS (kEpsilon, realizableKE, kOmegaSST) or LES
    (Smagorinsky, WALE).

\*---------------------------------------------------------------------------*/

#include "PhaseIncompressibleTurbulenceModel.H"
#include "singlePhaseTransportModel.H"
#include "addToRunTimeSelectionTable.H"
#include "makeTurbulenceModel.H"

#include "laminarModel.H"
#include "RASModel.H"
#include "LESModel.H"

makeTurbulenceModelTypes
(
    volScalarField,
    geometricOneField,
    incompressibleTurbulenceModel,
    PhaseIncompressibleTurbulenceModel,
    singlePhaseTransportModel
);

makeBaseTurbulenceModel
(
    volScalarField,
    geometricOneField,
    incompressibleTurbulenceModel,
    PhaseIncompressibleTurbulenceModel,
    singlePhaseTransportModel
);

#define makeGasModel(SType, Type)                                              \
    makeTemplatedTurbulenceModel                                               \
    (                                                                          \
        singlePhaseTransportModelPhaseIncompressibleTurbulenceModel,           \
        SType,                                                                 \
        Type                                                                   \
    )

#include "Stokes.H"
makeGasModel(laminar, Stokes);

#include "kEpsilon.H"
makeGasModel(RAS, kEpsilon);

#include "realizableKE.H"
makeGasModel(RAS, realizableKE);

#include "kOmegaSST.H"
makeGasModel(RAS, kOmegaSST);

#include "Smagorinsky.H"
makeGasModel(LES, Smagorinsky);

#include "WALE.H"
makeGasModel(LES, WALE);
