#include "colloidParticle.H"
#include "IOstreams.H"
#include "IOField.H"
#include "colloidCloud.H"

#include <cmath>

const std::size_t Foam::colloidParticle::sizeofFields
(
    sizeof(colloidParticle) - sizeof(particle)
);


Foam::colloidParticle::colloidParticle
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    d_(0),
    adsorbed_(0),
    adsorbedPatch_(-1),
    U_(Zero),
    h_(GREAT),
    Fc_(Zero),
    Fp_(Zero),
    Ub_(Zero),
    UbAfter_(Zero),
    kickEnd_(0),
    subStep_(0),
    wallNormal_(Zero),
    wallForce_(0),
    wallSlope_(0),
    wallPatch_(notProbed),
    selfModes_(Zero),
    selfImpulse_(Zero),
    weight_(1),
    level_(0),
    branch_(0)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> d_ >> U_ >> h_ >> Fc_ >> Fp_ >> Ub_ >> UbAfter_ >> kickEnd_
                >> adsorbed_ >> adsorbedPatch_ >> subStep_
                >> selfModes_ >> selfImpulse_ >> weight_ >> level_ >> branch_;
        }
        else
        {
            is.read(reinterpret_cast<char*>(&d_), sizeofFields);
        }
        // Probed again where it arrives: its position is now computed in
        // the coordinates of another cell (as in a serial run)
        wallPatch_ = notProbed;
    }

    is.check(FUNCTION_NAME);
}


void Foam::colloidParticle::readFields(Cloud<colloidParticle>& c)
{
    const bool valid = c.size();

    particle::readFields(c);

    IOField<scalar> d(c.fieldIOobject("d", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, d);

    IOField<vector> U(c.fieldIOobject("U", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, U);

    // Written by colloidalFoam, so present when a run is resumed
    const IOobject::readOption optional = IOobject::READ_IF_PRESENT;
    IOField<scalar> h(c.fieldIOobject("h", optional), valid);
    IOField<vector> Fc(c.fieldIOobject("Fc", optional), valid);
    IOField<label> adsorbed(c.fieldIOobject("adsorbed", optional), valid);
    IOField<label> adsorbedPatch
    (
        c.fieldIOobject("adsorbedPatch", optional),
        valid
    );
    // Importance splitting's state, written while it is on
    IOField<scalar> weight(c.fieldIOobject("weight", optional), valid);
    IOField<label> level(c.fieldIOobject("level", optional), valid);
    IOField<label> branch(c.fieldIOobject("branch", optional), valid);

    // A hand-edited field is checked as the scene is: a diameter must be a
    // finite number > 0 (the drag, the radius in h and every force divide by it)
    forAll(d, j)
    {
        if (!(d[j] > 0) || !std::isfinite(d[j]))
        {
            FatalErrorInFunction
                << "particle " << j << " of " << d.size() << " has diameter "
                << d[j] << " in " << d.objectPath()
                << ": need a finite diameter > 0 [m]"
                << exit(FatalError);
        }
    }

    label i = 0;
    for (colloidParticle& p : c)
    {
        p.d_ = d[i];
        p.U_ = U[i];
        if (h.size() == c.size()) p.h_ = h[i];
        if (Fc.size() == c.size()) p.Fc_ = Fc[i];
        if (adsorbed.size() == c.size()) p.adsorbed_ = adsorbed[i];
        if (adsorbedPatch.size() == c.size())
        {
            p.adsorbedPatch_ = adsorbedPatch[i];
        }
        if (weight.size() == c.size()) p.weight_ = weight[i];
        if (level.size() == c.size()) p.level_ = level[i];
        if (branch.size() == c.size()) p.branch_ = branch[i];
        ++i;
    }
}


void Foam::colloidParticle::writeFields(const Cloud<colloidParticle>& c)
{
    particle::writeFields(c);

    const label np = c.size();

    IOField<scalar> d(c.fieldIOobject("d", IOobject::NO_READ), np);
    IOField<vector> U(c.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<scalar> h(c.fieldIOobject("h", IOobject::NO_READ), np);
    IOField<vector> Fc(c.fieldIOobject("Fc", IOobject::NO_READ), np);
    IOField<vector> Fp(c.fieldIOobject("Fp", IOobject::NO_READ), np);
    IOField<label> adsorbed
    (
        c.fieldIOobject("adsorbed", IOobject::NO_READ),
        np
    );
    IOField<label> adsorbedPatch
    (
        c.fieldIOobject("adsorbedPatch", IOobject::NO_READ),
        np
    );

    IOField<scalar> weight(c.fieldIOobject("weight", IOobject::NO_READ), np);
    IOField<label> level(c.fieldIOobject("level", IOobject::NO_READ), np);
    IOField<label> branch(c.fieldIOobject("branch", IOobject::NO_READ), np);

    // The wall search reports no wall beyond a particle's reach:
    // the separation written is the exact one all the same
    const colloidCloud* cloud = dynamic_cast<const colloidCloud*>(&c);
    const bool exactH = cloud && cloud->needsWallDistance();

    // The particle-particle force of the last step, when on (physics.md,
    // Sphere-sphere forces)
    const bool writeFp = cloud && cloud->colloidal().particleParticle();

    label i = 0;
    for (const colloidParticle& p : c)
    {
        d[i] = p.d_;
        U[i] = p.U_;
        h[i] = p.h_;
        if (exactH && p.h_ > 0.5*GREAT)
        {
            h[i] = cloud->walls().nearest(p.position(), p.cell()).distance
              - p.radius();
        }
        Fc[i] = p.Fc_;
        Fp[i] = p.Fp_;
        adsorbed[i] = p.adsorbed_;
        adsorbedPatch[i] = p.adsorbedPatch_;
        weight[i] = p.weight_;
        level[i] = p.level_;
        branch[i] = p.branch_;
        ++i;
    }

    const bool valid = np > 0;
    d.write(valid);
    U.write(valid);
    h.write(valid);
    Fc.write(valid);
    if (writeFp)
    {
        Fp.write(valid);
    }
    adsorbed.write(valid);
    adsorbedPatch.write(valid);
    if (cloud && cloud->splitting().active())
    {
        weight.write(valid);
        level.write(valid);
        branch.write(valid);
    }
}


Foam::Ostream& Foam::operator<<(Ostream& os, const colloidParticle& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.d_
            << token::SPACE << p.U_
            << token::SPACE << p.h_
            << token::SPACE << p.Fc_
            << token::SPACE << p.Fp_
            << token::SPACE << p.Ub_
            << token::SPACE << p.UbAfter_
            << token::SPACE << p.kickEnd_
            << token::SPACE << p.adsorbed_
            << token::SPACE << p.adsorbedPatch_
            << token::SPACE << p.subStep_
            << token::SPACE << p.selfModes_
            << token::SPACE << p.selfImpulse_
            << token::SPACE << p.weight_
            << token::SPACE << p.level_
            << token::SPACE << p.branch_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.d_),
            colloidParticle::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}
