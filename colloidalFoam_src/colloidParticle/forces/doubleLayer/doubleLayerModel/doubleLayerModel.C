#include "doubleLayerModel.H"

namespace Foam
{
    defineTypeNameAndDebug(doubleLayerModel, 0);
    defineRunTimeSelectionTable(doubleLayerModel, dictionary);
}



// CODATA 2018 constants (physics.md, Conventions and constants; exact where
// defined)
namespace
{
    constexpr Foam::scalar kBoltzmann = 1.380649e-23;      // [J/K]
    constexpr Foam::scalar eCharge = 1.602176634e-19;      // [C]
    constexpr Foam::scalar NAvogadro = 6.02214076e23;      // [1/mol]
    constexpr Foam::scalar epsilon0 = 8.8541878128e-12;    // [F/m]
}


Foam::doubleLayerModel::electrolyte::electrolyte(const dictionary& dict)
{
    const scalar c = dict.get<scalar>("concentration");
    const scalar z = dict.getOrDefault<scalar>("valence", 1);
    const scalar T = surfaceForceModel::temperature(dict);
    const scalar epsR = dict.getOrDefault<scalar>("epsilonR", 78.5);

    if (c <= 0 || z <= 0 || T <= 0 || epsR <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "concentration, valence, T and epsilonR must be > 0; got "
            << c << ", " << z << ", " << T << ", " << epsR
            << exit(FatalIOError);
    }

    kT = kBoltzmann*T;
    n = 1000*c*NAvogadro;
    kappa = Foam::sqrt(2*sqr(eCharge)*n*sqr(z)/(epsR*epsilon0*kT));
    yParticle = z*eCharge*dict.get<scalar>("zetaParticle")/kT;
    yWall = z*eCharge*dict.get<scalar>("zetaWall")/kT;
}
