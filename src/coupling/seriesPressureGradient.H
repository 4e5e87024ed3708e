/*---------------------------------------------------------------------------*\
  burdenFoam: seriesPressureGradient

Description
    Cell pressure gradient of the gas's velocity corrector and of the
    particles' pressure-gradient force (the same field, so the exchange is
    exact): Gauss's theorem with the pressure of each face taken where the
    two half cells beside it pass the face's flux in series.

    Half cell s (centre x_s, conductance D_s, drive b_s: the forces of its
    momentum balance other than the pressure, as a pressure gradient)
    passes the flux q = D_s (p_s + b_s.(x_f - x_s) - p_f)/delta_s per area
    towards the face, so where both pass the same q (equal halves)

        p_f = sum_s D_s (p_s + b_s.(x_f - x_s)) / sum_s D_s.

    A patch of given pressure (fixedValue) keeps it; on any other
    non-coupled patch (an inlet of given velocity, a wall) the one half
    cell passes the patch's flux phi_b (outwards, delta_P the normal
    distance of the centre from the face):

        p_f = p_P + b_P.(x_f - x_P) - phi_b delta_P/(|S| D_P).

    burdenFoam passes the pressure equation's own D = eps eps_p/A and
    b = H/eps_p + (eps/eps_p) g (pEqn.H), for which the face pressure is
    the one the solved flux implies on both sides. Then a box cell's
    momentum corrector U = H/A + (eps g - eps_p grad(p))/A gives

        eps U . n = (q_in + q_out)/2    in each direction n,

    the mean of its faces' fluxes: the cell velocity is the flux's, also
    where eps and the drag jump (a bed's faces) and next to an inlet. (A
    linear face pressure, the plain Gauss gradient, gives a bed's first
    cell 3/4 of the bed's gradient, and an inlet cell whose pressure is
    extrapolated to the patch (zeroGradient, fixedFluxPressure) misses the
    drop over its lower half.) In a uniform region p_f is the linear face
    value plus the difference of the two cells' drives, the Rhie-Chow term
    the flux carries.

SourceFiles
    seriesPressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef seriesPressureGradient_H
#define seriesPressureGradient_H

#include "volFields.H"

namespace Foam
{

tmp<volVectorField> seriesPressureGradient
(
    const volScalarField& p,
    const surfaceScalarField& phi,
    const volScalarField& conductance,
    const volVectorField& drive
);

} // End namespace Foam

#endif
