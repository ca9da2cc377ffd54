#include "momentumCoupling.H"

Foam::momentumCoupling::momentumCoupling
(
    const fvMesh& mesh,
    const dictionary& dict,
    const scalar rho
)
:
    mesh_(mesh),
    twoWay_(dict.getOrDefault<bool>("twoWay", false)),
    rho_(rho),
    momentum_(twoWay_ ? mesh.nCells() : 0, Zero)
{
    if (twoWay_ && rho_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "two-way coupling needs a fluid density rho > 0 in"
            << " constant/transportProperties; got " << rho_
            << exit(FatalIOError);
    }
}


void Foam::momentumCoupling::reset()
{
    // O(cells touched), not O(cells): a few particles on a large mesh
    // would otherwise pay (and flush the cache) for every cell each step
    for (const label celli : touched_)
    {
        momentum_[celli] = Zero;
    }
    touched_.clear();
}


Foam::tmp<Foam::volVectorField::Internal>
Foam::momentumCoupling::source() const
{
    tmp<volVectorField::Internal> tf
    (
        new volVectorField::Internal
        (
            IOobject
            (
                "colloidMomentumSource",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedVector(dimAcceleration, Zero)
        )
    );

    if (twoWay_)
    {
        tf.ref().field() =
            momentum_/(rho_*mesh_.V().field()*mesh_.time().deltaTValue());
    }
    return tf;
}
