#include "hardSphere.H"
#include "colloidCloud.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace collisionModels
{
    defineTypeNameAndDebug(hardSphere, 0);
    addToRunTimeSelectionTable(collisionModel, hardSphere, dictionary);
}
}


namespace
{
    bool readPairSearch(const Foam::dictionary& dict)
    {
        const Foam::word search(dict.getOrDefault<Foam::word>("pairSearch", "cells"));
        if (search != "cells" && search != "bruteForce")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown pairSearch " << search << " in " << dict.name()
                << "; valid: cells bruteForce" << Foam::exit(Foam::FatalIOError);
        }
        return search == "bruteForce";
    }
}


Foam::collisionModels::hardSphere::hardSphere
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    collisionModel(dict, mesh),
    bruteForce_(readPairSearch(dict)),
    neighbours_(mesh)
{}


void Foam::collisionModels::hardSphere::collidePair
(
    const scalar d1,
    const scalar d2,
    vector& U1,
    vector& U2,
    Random& rnd
)
{
    // Masses relative to a common factor rhop*pi/6 (one density per cloud)
    const scalar m1 = pow3(d1);
    const scalar m2 = pow3(d2);
    const scalar M = m1 + m2;

    // Centre-of-mass velocity, unchanged by the collision (4.68-4.70)
    const vector Ucm = (m1*U1 + m2*U2)/M;

    // Relative speed kept, direction isotropic (4.63-4.64)
    const scalar g = mag(U1 - U2);
    const scalar cosTheta = 2*rnd.sample01<scalar>() - 1;
    const scalar phi = constant::mathematical::twoPi*rnd.sample01<scalar>();
    const scalar sinTheta = sqrt(max(1 - sqr(cosTheta), scalar(0)));
    const vector gNew
    (
        g*sinTheta*cos(phi),
        g*sinTheta*sin(phi),
        g*cosTheta
    );

    // Post-collision velocities (4.71-4.73)
    U1 = Ucm + (m2/M)*gNew;
    U2 = Ucm - (m1/M)*gNew;
}


Foam::label Foam::collisionModels::hardSphere::collide
(
    colloidCloud& cloud
) const
{
    pairNeighbours& nb = neighbours_;
    nb.gather(cloud, true, 0, bruteForce_);

    // In order of global ids, on the velocities of both particles of a
    // pair (a local particle's own, another processor's copy); a cross
    // pair is collided by both processors alike and counted by that of its
    // first (lower id) particle
    label nCollisions = 0;
    for (const labelPair& ij : nb.pairs())
    {
        const label i = ij.first();
        const label j = ij.second();

        // physics.md, Particle collisions: approaching when (u1 - u2).(x1 - x2)
        // < 0
        if (((nb.U(i) - nb.U(j)) & (nb.x(i) - nb.x(j))) < 0)
        {
            Random rnd(cloud.pairRandom(nb.id(i), nb.id(j)));
            collidePair(nb.d(i), nb.d(j), nb.U(i), nb.U(j), rnd);
            if (nb.isLocal(i))
            {
                ++nCollisions;
            }
        }
    }

    return nCollisions;
}
