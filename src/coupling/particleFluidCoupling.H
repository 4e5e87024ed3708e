/*---------------------------------------------------------------------------*\
  burdenFoam: particleFluidCoupling

Description
    The OpenFOAM side of the unresolved CFD-DEM coupling (doc/theory.md §3): maps the
    DEM particles to the gas mesh (void fraction, drag coefficient, particle
    velocity) and gives the particles the gas forces.

    Particle location: each particle's cell is searched (meshSearch) from
    the cell it was in at the last mapping, so a particle is normally found
    in its old cell or a neighbour. Between neighbour-list builds the DEM
    lets a particle stand up to its reach outside a periodic domain; its
    position is first mapped into the domain (PeriodicBoundary::
    wrappedPoint), and its vectors are turned with it, so particles and
    their satellites are found across cyclic patches. The DEM's periodic
    boundary must be the mesh's cyclic patches (same axis, sectors or box).
    A particle whose centre is outside the mesh is not mapped (counted).

    Void fraction eps (couplingProperties voidage { scheme <name>; ...;
    minimum; }): the run-time selected voidageScheme (voidageScheme.H:
    centre, divided, diffusion) deposits each particle's volume in cells
    with weights w_ic >= 0 summing to 1 over the cells of particle i, so the
    mapped solid volume of each cell is sum_i w_ic V_i and sum_c (1 - eps_c)
    V_c equals the volume of the particles in the mesh; then averages the
    solid fraction alpha = 1 - eps (volume kept to round-off). Finally eps
    >= minimum (lower clamp); the clamped cells and the solid volume so
    removed are logged, with a warning the first time a mapping clamps (and
    a summary of all mappings at the end, summary()).

    Cell size: a particle larger than its cell (diameter above the cube
    root of the cell volume) makes that cell's void fraction no local
    mean; the first mapping with such particles warns, naming the largest
    diameter and the smallest such cell, and the log counts them (with the
    diffusion scheme, made for such cells, it only counts them).

    Forces (momentum model B, the default, paper eq. 4; A optional; the
    equations are in applications/solvers/burdenFoam/burdenFoam.C): on
    particle i

        f_i = K_i (u_f,i - v_i) - V_i grad(p)_i

    K_i from the drag model (dragModel.H, at the particle's eps_i and slip
    |u_f,i - v_i|), u_f,i = sum_c w_ic U_c, eps_i = sum_c w_ic eps_c (the
    averaged void fraction) and grad(p)_i = sum_c w_ic grad(p)_c (grad(p)
    given by the solver: seriesPressureGradient.H; for a scheme with
    averagedExchange(), diffusion, the averaged G(U) and G(grad p), the
    gas's drag fields averaged and eps_m = eps, voidageScheme.H): the gas
    seen by a particle is the weight-average of the cells its volume went
    to. The gas gets, per cell,
    the reaction of the drag, implicit in its own velocity U_c:

        S_c = (sum_i w_ic K_i v_i)/V_c - (sum_i w_ic K_i)/V_c U_c
            = dragForceExplicit - dragCoefficient U        [N/m^3]

    couplingProperties gasVelocity cellPoint (default cell): the gas
    velocity a particle sees is OpenFOAM's cellPoint interpolation of U at
    its centre (cellPointInterpolator.H, as DPMFoam's tutorials use), taken
    as u_f,i = sum_c w_ic U_c + o_i with the offset o_i = (interpolated -
    cell-weighted U) of the mapping, held over the CFD step. The gas's
    reaction carries the same offset (v_i - o_i in place of v_i above), so
    the exchange still balances to round-off.

    and the reaction to the pressure-gradient force, (sum_i w_ic V_i/V_c)
    grad(p)_c = (1 - eps_m) grad(p): the fluid's pressure term is
    -eps_m grad(p) with eps_m the unsmoothed mapped voidage (model B),
    clamped at the minimum like eps. In a cell so clamped the gas sees the
    solid volume (1 - minimum) V_c, less than the mapped one; its particles
    feel the pressure-gradient force of that volume, shared by volume
    (their V_i grad(p) times (1 - minimum) V_c/sum_i w_ic V_i), so the
    exchange stays exact there too. Because u_f,i and grad(p)_i use the
    same weights as the sums, the momentum the particles get equals minus
    the momentum the gas gives, to round-off, in every cell (across a
    rotational cyclic face share by share, each in its cell's frame, v_i
    turned into it). The log gives each step the total imbalance, |sum of
    the two rates| over the larger, and the worst cell's, |particles' +
    gas's rate| over the largest cell rate; the count of cells whose
    unsmoothed voidage is clamped ("unsmoothed") beside that of eps. The
    particle forces are computed after the gas solve from its final U and
    p, and act, constant, over all the DEM sub-steps of the next CFD step
    (in every half kick, VelocityVerlet.H): the particles get the momentum the gas
    got, one CFD step later.

    Model A: the fluid's pressure term is -eps grad(p) with eps the
    voidage of continuity (smoothed, clamped); the particles' forces are
    the same. A and B agree without smoothing; with it only B balances the
    pressure-gradient force exactly.

SourceFiles
    particleFluidCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef particleFluidCoupling_H
#define particleFluidCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "fvMatricesFwd.H"
#include "meshSearch.H"
#include "cellLocation.H"
#include "dragModel.H"
#include "cellPointInterpolator.H"
#include "voidageScheme.H"
#include "Enum.H"

#include "System.H"

#include <vector>

namespace Foam
{

class particleFluidCoupling
{
public:

    enum class momentumModel { A, B };
    static const Enum<momentumModel> momentumModelNames;

    enum class gasVelocityScheme { cell, cellPoint };
    static const Enum<gasVelocityScheme> gasVelocityNames;

private:

    const fvMesh& mesh_;

    //- Gas density [kg/m^3]
    const scalar rho_;

    scalar minVoidage_;
    momentumModel model_;
    gasVelocityScheme gasVelocity_;
    autoPtr<dragModel> drag_;

    meshSearch search_;
    autoPtr<voidageScheme> scheme_;

    //- Cell of each particle (by id) at the last mapping: the search seed
    particleCellTracker cells_;

    // Of the last mapping, per local particle in the DEM's order then:
    // its weights w_ic as entries [pairStart_[i], pairStart_[i+1]) of
    // pairs_ (cell, weight, the rotation turning the particle's vectors
    // into the cell's frame for periodic images).
    std::vector<label> pairStart_;
    particleWeights pairs_;
    std::vector<scalar> particleK_;

    // Per local particle the interpolated minus the cell-weighted gas
    // velocity at the mapping (particle's frame; zero for gasVelocity cell)
    // and, for cellPoint only, its centre's wrapped position
    std::vector<dem::Vec3> velocityOffset_;
    std::vector<dem::Vec3> centrePoint_;
    autoPtr<cellPointInterpolator> cellPoint_;

    // Fields
    volScalarField voidage_;            // eps: continuity and drag
    volScalarField pressureVoidage_;    // factor of grad(p) in the fluid
    volScalarField dragCoefficient_;    // sum w K/V_c  [kg/(m^3 s)]
    volVectorField dragForceExplicit_;  // sum w K v/V_c  [N/m^3]
    volVectorField particleVelocity_;   // volume-weighted mean [m/s]

    // Diagnostics of the last mapping and force update
    label nMapped_;
    label nOutside_;
    scalar particleVolume_;
    scalar solidVolumeError_;
    label nClamped_;
    scalar clampedVolume_;
    scalar minUnclampedVoidage_;
    label nLarger_;
    scalar largestDiameter_;
    scalar smallestCell_;

    // Over all mappings (summary()): mappings, those that clamped, the most
    // cells clamped and the lowest voidage before the clamp
    label nMappings_;
    label nClampedMappings_;
    label maxClamped_;
    scalar lowestVoidage_;
    bool warnedLarger_;
    scalar minRelaxationTime_;
    vector momentumToParticles_;
    vector momentumToGas_;
    //- max over cells of |particles' + gas's rate| / the largest cell rate
    scalar worstCellImbalance_;
    //- Cells whose unsmoothed mapped voidage is below the clamp
    label nPressureClamped_;

    //- Per cell, the part of its particles' pressure-gradient force the
    //  gas's pressure term balances: 1, or in a cell whose mapped voidage
    //  is clamped (1 - minimum) V_c over its mapped solid volume
    scalarField pressureForceFraction_;

    //- Unit vector along gravity (z without gravity): the averaged
    //  exchange's balance is reported along it too
    vector down_;

    //- With an averaged exchange, G(U) and the U it was averaged from
    vectorField averagedU_;
    vectorField averagedOf_;

    void locate(const dem::System& dem);
    void readSettings(const dictionary& dict);

    //- The gas velocity the particles see, per cell: U, or G(U) when the
    //  exchange is averaged (voidageScheme.H)
    const vectorField& gasVelocitySeen(const volVectorField& U);

public:

    particleFluidCoupling
    (
        const fvMesh& mesh,
        const dictionary& couplingDict,
        scalar rho,
        scalar nu,
        const dem::System& dem
    );

    //- Maps the particles: eps, pressureVoidage, dragCoefficient,
    //  dragForceExplicit, particleVelocity, with the gas velocity U seen
    //  by each particle for its drag coefficient.
    void map(const dem::System& dem, const volVectorField& U);

    //- Kinematic momentum source of the drag: dragForceExplicit/rho
    //  - dragCoefficient/rho U, implicit in U (fvm::Sp).
    tmp<fvVectorMatrix> dragSource(volVectorField& U) const;

    //- Sets the particles' external forces from the final U and the
    //  kinematic pressure gradient gradP (the one the fluid's pressure term
    //  used), and sums the momentum rates given to both phases.
    void setParticleForces
    (
        dem::System& dem,
        const volVectorField& U,
        const volVectorField& gradP
    );

    const volScalarField& voidage() const { return voidage_; }
    const volScalarField& pressureVoidage() const { return pressureVoidage_; }
    const volScalarField& dragCoefficient() const { return dragCoefficient_; }
    const volVectorField& particleVelocity() const
    {
        return particleVelocity_;
    }
    momentumModel model() const { return model_; }

    //- |sum (1 - eps) V - particle volume| / particle volume, before the
    //  clamp (0 without particles)
    scalar solidVolumeError() const { return solidVolumeError_; }
    scalar particleVolume() const { return particleVolume_; }
    label nClamped() const { return nClamped_; }
    //- Shortest m_i/K_i: a CFD step above it makes the particles' drag,
    //  held over the step, overshoot
    scalar minRelaxationTime() const { return minRelaxationTime_; }
    const vector& momentumToParticles() const { return momentumToParticles_; }
    const vector& momentumToGas() const { return momentumToGas_; }

    //- Particles larger than their cells at the last mapping
    label nLargerThanCells() const { return nLarger_; }

    //- One log line of the mapping and the momentum exchange
    void report(Ostream& os) const;

    //- Clamping over all mappings so far (for the end of a run)
    void summary(Ostream& os) const;
};

} // End namespace Foam

#endif
