inline Foam::colloidParticle::trackingData::trackingData
(
    const colloidCloud& cloud,
    const interpolationCellPoint<vector>& UInterp,
    const vector& g
)
:
    particle::trackingData(cloud),
    UInterp_(UInterp),
    g_(g)
{}


inline const Foam::interpolationCellPoint<Foam::vector>&
Foam::colloidParticle::trackingData::UInterp() const
{
    return UInterp_;
}


inline const Foam::vector& Foam::colloidParticle::trackingData::g() const
{
    return g_;
}


inline Foam::colloidParticle::colloidParticle
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const scalar d,
    const vector& U
)
:
    particle(mesh, position, celli),
    d_(d),
    adsorbed_(0),
    adsorbedPatch_(-1),
    U_(U),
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
{}


inline Foam::scalar Foam::colloidParticle::weight() const
{
    return weight_;
}


inline Foam::label Foam::colloidParticle::branch() const
{
    return branch_;
}


inline Foam::scalar Foam::colloidParticle::d() const
{
    return d_;
}


inline Foam::scalar Foam::colloidParticle::radius() const
{
    return 0.5*d_;
}


inline const Foam::vector& Foam::colloidParticle::U() const
{
    return U_;
}


inline Foam::vector& Foam::colloidParticle::U()
{
    return U_;
}


inline Foam::scalar Foam::colloidParticle::h() const
{
    return h_;
}


inline const Foam::vector& Foam::colloidParticle::Fc() const
{
    return Fc_;
}


inline const Foam::vector& Foam::colloidParticle::Fp() const
{
    return Fp_;
}


inline Foam::vector& Foam::colloidParticle::Fp()
{
    return Fp_;
}


inline bool Foam::colloidParticle::adsorbed() const
{
    return adsorbed_ != 0;
}


inline Foam::label Foam::colloidParticle::adsorbedPatch() const
{
    return adsorbedPatch_;
}


inline Foam::label& Foam::colloidParticle::adsorbedPatch()
{
    return adsorbedPatch_;
}


inline Foam::scalar Foam::colloidParticle::mass(const scalar rhop) const
{
    return rhop*constant::mathematical::pi*pow3(d_)/6;
}


inline void Foam::colloidParticle::endKick()
{
    U_ += UbAfter_ - Ub_;
    Ub_ = Zero;
    UbAfter_ = Zero;
    kickEnd_ = 0;
}
