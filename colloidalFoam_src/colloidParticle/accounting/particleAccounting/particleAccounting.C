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
    splitBefore_(0),
    culledBefore_(0),
    injected_(0),
    exitedLocal_(0),
    collisionsLocal_(0),
    splitLocal_(0),
    culledLocal_(0),
    inDomain_(0),
    adsorbed_(0),
    exited_(0),
    collisions_(0),
    split_(0),
    culled_(0)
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
        splitBefore_ = dict.getOrDefault<label>("split", 0);
        culledBefore_ = dict.getOrDefault<label>("culled", 0);
        exited_ = exitedBefore_;
        collisions_ = collisionsBefore_;
        split_ = splitBefore_;
        culled_ = culledBefore_;

        const label accounted =
            initial_ + injectedBefore_ + splitBefore_
          - exitedBefore_ - culledBefore_;
        if (accounted != inDomain_)
        {
            FatalIOErrorInFunction(dict)
                << "the cloud " << cloudName_ << " of time "
                << mesh_.time().timeName() << " has " << inDomain_
                << " particles but " << dict.objectPath() << " accounts for"
                << " initial " << initial_ << " + injected "
                << injectedBefore_ << " + split " << splitBefore_
                << " - exited " << exitedBefore_ << " - culled "
                << culledBefore_ << " = " << accounted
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
        scalar(collisionsLocal_),
        scalar(splitLocal_),
        scalar(culledLocal_)
    });
}


void Foam::particleAccounting::setSums(const scalar* sums)
{
    inDomain_ = label(sums[0] + 0.5);
    adsorbed_ = label(sums[1] + 0.5);
    exited_ = exitedBefore_ + label(sums[2] + 0.5);
    collisions_ = collisionsBefore_ + label(sums[3] + 0.5);
    split_ = splitBefore_ + label(sums[4] + 0.5);
    culled_ = culledBefore_ + label(sums[5] + 0.5);
}


void Foam::particleAccounting::check(const word& when) const
{
    if (initial() + injected() + split() != inDomain() + exited() + culled())
    {
        FatalErrorInFunction
            << "particle accounting of cloud " << cloudName_ << " fails at "
            << when << " (time " << mesh_.time().timeName() << "): initial "
            << initial() << " + injected " << injected() << " + split "
            << split() << " = " << initial() + injected() + split()
            << ", but in domain " << inDomain() << " (adsorbed "
            << adsorbed() << ") + exited " << exited() << " + culled "
            << culled() << " = " << inDomain() + exited() + culled()
            << "; particles were lost"
            << exit(FatalError);
    }
}


void Foam::particleAccounting::write() const
{
    Info<< "Particle accounting: initial " << initial() << " + injected "
        << injected() << " = in domain " << inDomain() << " (adsorbed "
        << adsorbed() << ") + exited " << exited();
    if (split() || culled())
    {
        Info<< "; split " << split() << ", culled " << culled();
    }
    Info<< nl;

    IOdictionary dict(io(mesh_.time().timeName(), IOobject::NO_READ));

    dict.add("initial", initial());
    dict.add("injected", injected());
    dict.add("exited", exited());
    dict.add("inDomain", inDomain());
    dict.add("adsorbed", adsorbed());
    dict.add("collisions", collisions());
    dict.add("split", split());
    dict.add("culled", culled());

    dict.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        mesh_.time().writeCompression(),
        true
    );
}
