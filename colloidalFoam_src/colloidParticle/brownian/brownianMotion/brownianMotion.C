#include "brownianMotion.H"

constexpr Foam::scalar Foam::brownianMotion::kBoltzmann;


Foam::brownianMotion::brownianMotion
(
    const dictionary& dict,
    const scalar Tdefault
)
:
    active_(dict.getOrDefault<bool>("active", false)),
    kT_(kBoltzmann*dict.getOrDefault<scalar>("T", Tdefault)),
    bridge_(dict.getOrDefault<bool>("bridge", false))
{
    if (!(kT_ > 0) || !std::isfinite(kT_))
    {
        FatalIOErrorInFunction(dict)
            << "need a temperature T > 0 [K]; got " << kT_/kBoltzmann
            << exit(FatalIOError);
    }
}


Foam::vector Foam::brownianMotion::force
(
    splitMixRandom& rnd,
    const scalar zeta,
    const scalar dt,
    const vector& n,
    const scalar lambdaPerp,
    const scalar lambdaPar
) const
{
    if (!(dt > 0))
    {
        return Zero;
    }

    vector xi;
    xi.x() = rnd.GaussNormal();
    xi.y() = rnd.GaussNormal();
    xi.z() = rnd.GaussNormal();

    const scalar amplitude = Foam::sqrt(2*kT_*zeta/dt);
    if (lambdaPerp == 1 && lambdaPar == 1)
    {
        return amplitude*xi;
    }

    // Fluctuation-dissipation per direction: variance 2 k_B T zeta lambda/dt
    const vector xiN = (xi & n)*n;
    return
        amplitude
       *(Foam::sqrt(lambdaPerp)*xiN + Foam::sqrt(lambdaPar)*(xi - xiN));
}
