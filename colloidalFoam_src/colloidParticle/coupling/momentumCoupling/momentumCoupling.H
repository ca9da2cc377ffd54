/*---------------------------------------------------------------------------*\
Class
    Foam::momentumCoupling

Description
    Two-way momentum coupling (physics.md, Two-way coupling).  Over the particle
    sub-steps of a time step each particle adds to its cell the momentum the
    drag gave the fluid, m Dc (u_new - U_f) dt (Eq. 4.15 with the implicit
    velocity of Eq. 4.7); source() turns the sum into the explicit acceleration
    f = sum / (rho V_cell Delta t) of the momentum equation (Eq. 4.2).
    Off (`coupling { twoWay false; }`, the default) means one-way coupling.

SourceFiles
    momentumCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef momentumCoupling_H
#define momentumCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "DynamicList.H"

namespace Foam
{

class momentumCoupling
{
    // Private Data

        const fvMesh& mesh_;

        //- Return the drag momentum to the fluid
        const bool twoWay_;

        //- Fluid density [kg/m^3]
        const scalar rho_;

        //- Momentum given to the fluid in each cell this step [kg m/s]
        vectorField momentum_;

        //- The cells given momentum since the last reset (each once, as
        //  it left zero): reset() zeroes those only, not the whole mesh
        DynamicList<label> touched_;


public:

    // Constructors

        //- Construct from the `coupling` dictionary (may be empty: off)
        momentumCoupling
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const scalar rho
        );


    // Member Functions

        bool twoWay() const { return twoWay_; }

        //- Momentum given to the fluid in each cell this step [kg m/s]
        const vectorField& momentum() const { return momentum_; }

        //- Start a time step
        void reset();

        //- The fluid in celli gains momentum dP [kg m/s]
        void add(const label celli, const vector& dP)
        {
            vector& m = momentum_[celli];
            if (m == vector::zero)
            {
                touched_.append(celli);
            }
            m += dP;
        }

        //- Explicit momentum source f = sum dP / (rho V Delta t) [m/s^2]
        tmp<volVectorField::Internal> source() const;
};

} // End namespace Foam

#endif
