/*---------------------------------------------------------------------------*\
Class
    Foam::particleSuSp

Description
    A force on a colloidal particle split for the implicit velocity update of
    physics.md, Particle equation of motion (Eq. 4.7), as OpenFOAM's
    forceSuSp: an explicit part Su and implicit coefficients Sp, per unit
    mass.  Near a wall the implicit coefficient differs along the wall
    normal n (drag's lambdaPerp, the linearised colloidal force), so there
    are two: Sp in the wall's tangent directions, SpNormal along n.

        u' = (u + dt Su)/(1 + dt Sp)          tangentially
        u' = (u + dt Su)/(1 + dt SpNormal)    along n

    Each force adds the parts it has to the sum, then one solve
    (implicitVelocity).

\*---------------------------------------------------------------------------*/

#ifndef particleSuSp_H
#define particleSuSp_H

#include "vector.H"

namespace Foam
{

struct particleSuSp
{
    //- Explicit part [m/s^2]
    vector Su = Zero;

    //- Implicit coefficient along the wall's tangent directions (every
    //  direction away from walls) [1/s]
    scalar Sp = 0;

    //- Implicit coefficient along the wall normal [1/s]
    scalar SpNormal = 0;
};


//- The velocity after dt of a particle at velocity U under the summed
//  forces f (Eq. 4.7), n the unit wall normal
inline vector implicitVelocity
(
    const vector& U,
    const particleSuSp& f,
    const vector& n,
    const scalar dt
)
{
    const vector Ustar = U + dt*f.Su;
    vector Unew = Ustar/(1 + dt*f.Sp);
    if (f.SpNormal != f.Sp && dt > 0)
    {
        Unew += ((Ustar & n)*(1/(1 + dt*f.SpNormal) - 1/(1 + dt*f.Sp)))*n;
    }
    return Unew;
}

} // End namespace Foam

#endif
