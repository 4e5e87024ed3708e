/*---------------------------------------------------------------------------*\
  burdenFoam: dragModel

Description
    Gas-particle drag on one sphere of an unresolved CFD-DEM (doc/theory.md §3),
    run-time selectable (couplingProperties: dragModel <name>;).

    Convention, for every model: the drag on particle i is

        f_d,i = K_i (u_f - v_i)

    with u_f the interstitial gas velocity at the particle, v_i its
    velocity and K_i [kg/s] the coefficient returned by coefficient(). It
    is the drag only: the pressure-gradient (buoyancy) force -V_i grad(p)
    acts on the particle besides it (see particleFluidCoupling.H). The
    interphase momentum-exchange coefficient per unit volume of a uniform
    suspension of solid fraction 1 - eps is beta = K (1 - eps)/V.

SourceFiles
    dragModel.C

\*---------------------------------------------------------------------------*/

#ifndef dragModel_H
#define dragModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class dragModel
{
protected:

        //- Gas density [kg/m^3] and dynamic viscosity [Pa s]
        const scalar rho_;
        const scalar mu_;

        //- Particle Reynolds number eps rho |u_f - v| d/mu (superficial slip)
        scalar reynolds(scalar voidage, scalar slip, scalar d) const
        {
            return voidage*rho_*slip*d/mu_;
        }

public:

    //- Runtime type information
    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        dragModel,
        dictionary,
        (const dictionary& dict, scalar rho, scalar mu),
        (dict, rho, mu)
    );

    dragModel(const dictionary& dict, scalar rho, scalar mu);

    //- The model named by entry 'dragModel' of dict
    static autoPtr<dragModel> New
    (
        const dictionary& dict,
        scalar rho,
        scalar mu
    );

    virtual ~dragModel() = default;

    //- K [kg/s] of a sphere of diameter d [m] at local voidage eps and
    //  slip speed |u_f - v| [m/s] (finite at zero slip)
    virtual scalar coefficient
    (
        scalar voidage,
        scalar slip,
        scalar diameter
    ) const = 0;
};

} // End namespace Foam

#endif
