#include "depositionTable.H"
#include "wallPolyPatch.H"
#include "Time.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include "SubField.H"

Foam::depositionTable::depositionTable
(
    const polyMesh& mesh,
    const word& cloudName
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    column_(mesh.boundaryMesh().size(), -1),
    localAdsorbed_(0)
{
    DynamicList<label> walls;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(pp))
        {
            column_[pp.index()] = walls.size();
            walls.append(pp.index());
        }
    }
    wallPatches_.transfer(walls);

    areas_.setSize(wallPatches_.size());
    forAll(wallPatches_, i)
    {
        areas_[i] = sum(mag(mesh.boundaryMesh()[wallPatches_[i]].faceAreas()));
    }
    Pstream::listCombineGather(areas_, plusEqOp<scalar>());
    Pstream::listCombineScatter(areas_);

    localCounts_.setSize(wallPatches_.size(), 0);
    localAreas_.setSize(wallPatches_.size(), 0);
    localAdsorbed_ = 0;
    counts_.setSize(wallPatches_.size(), 0);
    coverage_.setSize(wallPatches_.size(), 0);
}


void Foam::depositionTable::recount(const Cloud<colloidParticle>& cloud)
{
    localCounts_ = 0;
    localAreas_ = 0;
    localAdsorbed_ = 0;
    for (const colloidParticle& p : cloud)
    {
        if (p.adsorbed())
        {
            add(p.adsorbedPatch(), p.radius(), p.weight());
        }
    }
}


void Foam::depositionTable::add
(
    const label patchi,
    const scalar a,
    const scalar w
)
{
    ++localAdsorbed_;
    const label col =
        patchi >= 0 && patchi < column_.size() ? column_[patchi] : -1;
    if (col >= 0)
    {
        localCounts_[col] += w;
        localAreas_[col] += w*constant::mathematical::pi*sqr(a);
    }
}


void Foam::depositionTable::update()
{
    scalarField sums(nSums());
    localSums(sums.data());
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    setSums(sums.cdata());
}


void Foam::depositionTable::localSums(scalar* sums) const
{
    // Per wall patch: number and projected area pi a^2 of adsorbed particles
    const label n = counts_.size();
    for (label i = 0; i < n; ++i)
    {
        sums[i] = localCounts_[i];
        sums[n + i] = localAreas_[i];
    }
}


void Foam::depositionTable::setSums(const scalar* sums)
{
    const label n = counts_.size();
    forAll(counts_, i)
    {
        // Weighted (sums of 1 are exact: whole counts without splitting)
        counts_[i] = sums[i];
        coverage_[i] = areas_[i] > 0 ? sums[n + i]/areas_[i] : 0;
    }
}


void Foam::depositionTable::write(const particleAccounting& accounting)
{
    if (!Pstream::master())
    {
        return;
    }

    const Time& time = mesh_.time();

    if (!file_.valid())
    {
        const fileName dir
        (
            time.globalPath()/"postProcessing"/cloudName_
           /time.timeName(time.startTime().value())
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"deposition.dat"));
        file_().precision(IOstream::defaultPrecision());

        OFstream& os = file_();
        os  << "# time";
        for (const label patchi : wallPatches_)
        {
            const word& name = mesh_.boundaryMesh()[patchi].name();
            os  << ' ' << name << "_count " << name << "_coverage";
        }
        os  << " initial injected inDomain exited adsorbed" << endl;
    }

    OFstream& os = file_();
    os  << time.value();
    forAll(wallPatches_, i)
    {
        os  << ' ' << counts_[i] << ' ' << coverage_[i];
    }
    os  << ' ' << accounting.initial()
        << ' ' << accounting.injected()
        << ' ' << accounting.inDomain()
        << ' ' << accounting.exited()
        << ' ' << accounting.adsorbed() << endl;
}
