#include "particleAccounting.H"
#include "IOdictionary.H"
#include "Time.H"
#include "cloud.H"

namespace
{
    const Foam::word accountingName("particleAccounting");
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::IOobject Foam::particleAccounting::io
(
    const word& timeName,
    IOobject::readOption r
) const
{
    return IOobject
    (
        accountingName,
        timeName,
        "uniform"/cloud::prefix/cloudName_,
        mesh_,
        r,
        IOobject::NO_WRITE,
        false
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleAccounting::particleAccounting
(
    const polyMesh& mesh,
    const word& cloudName
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    initial_(0),
    injectedBefore_(0),
    exitedBefore_(0),
    collisionsBefore_(0),
    injected_(0),
    exitedLocal_(0),
    collisionsLocal_(0),
    inDomain_(0),
    adsorbed_(0),
    exited_(0),
    collisions_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleAccounting::start
(
    const label nParticles,
    const label nAdsorbed
)
{
    update(nParticles, nAdsorbed);
    initial_ = inDomain_;

    IOobject dictIO(io(mesh_.time().timeName(), IOobject::MUST_READ));

    if (dictIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary dict(dictIO);
        initial_ = dict.get<label>("initial");
        injectedBefore_ = dict.get<label>("injected");
        exitedBefore_ = dict.get<label>("exited");
        collisionsBefore_ = dict.getOrDefault<label>("collisions", 0);
        exited_ = exitedBefore_;
        collisions_ = collisionsBefore_;

        if (initial_ + injectedBefore_ - exitedBefore_ != inDomain_)
        {
            FatalIOErrorInFunction(dict)
                << "the cloud " << cloudName_ << " of time "
                << mesh_.time().timeName() << " has " << inDomain_
                << " particles but " << dict.objectPath() << " accounts for"
                << " initial " << initial_ << " + injected "
                << injectedBefore_ << " - exited " << exitedBefore_ << " = "
                << initial_ + injectedBefore_ - exitedBefore_
                << "; remove the file to start the accounting afresh"
                << exit(FatalIOError);
        }
    }
}


void Foam::particleAccounting::update
(
    const label nParticles,
    const label nAdsorbed
)
{
    scalarList sums(localSums(nParticles, nAdsorbed));
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    setSums(sums.cdata());
}


Foam::FixedList<Foam::scalar, Foam::particleAccounting::nSums>
Foam::particleAccounting::localSums
(
    const label nParticles,
    const label nAdsorbed
) const
{
    // Counts as scalars (exact below 2^53) to travel with other sums
    return FixedList<scalar, nSums>
    ({
        scalar(nParticles),
        scalar(nAdsorbed),
        scalar(exitedLocal_),
        scalar(collisionsLocal_)
    });
}


void Foam::particleAccounting::setSums(const scalar* sums)
{
    inDomain_ = label(sums[0] + 0.5);
    adsorbed_ = label(sums[1] + 0.5);
    exited_ = exitedBefore_ + label(sums[2] + 0.5);
    collisions_ = collisionsBefore_ + label(sums[3] + 0.5);
}


void Foam::particleAccounting::check(const word& when) const
{
    if (initial() + injected() != inDomain() + exited())
    {
        FatalErrorInFunction
            << "particle accounting of cloud " << cloudName_ << " fails at "
            << when << " (time " << mesh_.time().timeName() << "): initial "
            << initial() << " + injected " << injected() << " = "
            << initial() + injected() << ", but in domain " << inDomain()
            << " (adsorbed " << adsorbed() << ") + exited " << exited()
            << " = " << inDomain() + exited() << "; particles were lost"
            << exit(FatalError);
    }
}


void Foam::particleAccounting::write() const
{
    Info<< "Particle accounting: initial " << initial() << " + injected "
        << injected() << " = in domain " << inDomain() << " (adsorbed "
        << adsorbed() << ") + exited " << exited() << nl;

    IOdictionary dict(io(mesh_.time().timeName(), IOobject::NO_READ));

    dict.add("initial", initial());
    dict.add("injected", injected());
    dict.add("exited", exited());
    dict.add("inDomain", inDomain());
    dict.add("adsorbed", adsorbed());
    dict.add("collisions", collisions());

    dict.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        mesh_.time().writeCompression(),
        true
    );
}
