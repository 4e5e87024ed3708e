// Momentum without the pressure and gravity terms (pEqn.H adds them),
// with the drag implicit in U; the stresses of the selected turbulence
// model (laminar: -div(eps nu (grad U + dev2(grad U^T)))).
fvVectorMatrix UEqn
(
    fvm::ddt(voidage, U)
  + fvm::div(phi, U)
  + turbulence->divDevRhoReff(U)
 ==
    coupling.dragSource(U)
);
UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == voidage*g - pressureVoidage*gradP);
}
