/*---------------------------------------------------------------------------*\
Class
    Foam::splitMixRandom

Description
    The generator of a particle's draws in one sub-step (physics.md, Random
    numbers): a splitmix64 stream (Steele, Lea & Flood 2014) from a 64-bit
    seed, uniform numbers of 53 bits and standard normal numbers by the
    ziggurat of Marsaglia & Tsang (2000), in Doornik's (2005) form, with 256
    layers.  Each 64-bit draw gives the layer (its low 8 bits) and the
    abscissa (its high 53 bits) from disjoint bits, and the tail beyond
    R = 3.654 is Marsaglia's (1964) exact method, so the numbers are normal
    to the precision of a double.

    It replaces an OpenFOAM Random per sub-step, whose normals (the polar
    method over two 48-bit draws per uniform) cost 65 ns for a kick's three
    against 14 ns here: 17 % of a near-wall run's time.  Its constructor
    only stores the seed.

SourceFiles
    splitMixRandom.C

\*---------------------------------------------------------------------------*/

#ifndef splitMixRandom_H
#define splitMixRandom_H

#include "scalar.H"

#include <cstdint>

namespace Foam
{

class splitMixRandom
{
    //- splitmix64's state: a Weyl sequence, one golden-ratio step per draw
    std::uint64_t state_;

public:

    //- 2^-53, the spacing of sample01's values
    static constexpr scalar ulp53 = 1.0/9007199254740992.0;

    //- splitmix64's finaliser: decorrelates states that differ by little
    static std::uint64_t mix(std::uint64_t z)
    {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    explicit splitMixRandom(const std::uint64_t seed)
    :
        state_(seed)
    {}

    //- The next 64 random bits
    std::uint64_t bits()
    {
        const std::uint64_t z = mix(state_);
        state_ += 0x9e3779b97f4a7c15ULL;
        return z;
    }

    //- Uniform on [0, 1), 53 bits
    scalar sample01()
    {
        return scalar(bits() >> 11)*ulp53;
    }

    //- Standard normal
    scalar GaussNormal();
};

}

#endif
