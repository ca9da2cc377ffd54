/*---------------------------------------------------------------------------*\
Description
    The CPU time of a cloud's move, summed over the ranks, and the line both
    colloidalFoam and stockParticleFoam print it in ("Cloud move CPU: s",
    what `pycolloid bench` divides by the particle-steps).  Header only:
    stockParticleFoam includes it without linking the library.

\*---------------------------------------------------------------------------*/

#ifndef moveCpu_H
#define moveCpu_H

#include "PstreamReduceOps.H"
#include "messageStream.H"
#include <ctime>

namespace Foam
{

//- CPU seconds of move() on this rank, summed over the ranks
template<class Move>
scalar summedCpuSeconds(Move&& move)
{
    const std::clock_t start = std::clock();
    move();
    return returnReduce
    (
        scalar(std::clock() - start)/CLOCKS_PER_SEC,
        sumOp<scalar>()
    );
}

//- The log line of the cloud's move CPU seconds
inline void printMoveCpu(const scalar seconds)
{
    Info<< "Cloud move CPU: " << seconds << " s" << nl;
}

} // End namespace Foam

#endif
