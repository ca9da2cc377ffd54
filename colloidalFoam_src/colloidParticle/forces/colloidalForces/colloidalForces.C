#include "colloidalForces.H"
#include "selectModel.H"

constexpr Foam::scalar Foam::colloidalForces::defaultMinSeparation;


Foam::colloidalForces::colloidalForces(const dictionary& dict)
:
    vanDerWaals_(selectModel<vanDerWaalsModel>(dict, "vanDerWaals", "vanDerWaals")),
    doubleLayer_(selectModel<doubleLayerModel>(dict, "doubleLayer", "doubleLayer")),
    hydrophobic_(selectModel<hydrophobicModel>(dict, "hydrophobic", "hydrophobic")),
    cutoffDiameters_(dict.getOrDefault<scalar>("cutoff", 10)),
    forceLimit_(dict.getOrDefault<scalar>("forceLimit", GREAT)),
    minSeparation_
    (
        dict.getOrDefault<scalar>
        (
            "minSeparation",
            dict.found("forceLimit") ? 0 : defaultMinSeparation
        )
    ),
    particleParticle_(dict.getOrDefault<bool>("particleParticle", false)),
    decayLength_(GREAT)
{
    const surfaceForceModel* families[] =
    {
        vanDerWaals_.get(), doubleLayer_.get(), hydrophobic_.get()
    };
    for (const surfaceForceModel* model : families)
    {
        if (model->active())
        {
            models_.append(model);
            decayLength_ = min(decayLength_, model->decayLength());
        }
    }

    if
    (
        !(cutoffDiameters_ > 0) || !(forceLimit_ > 0)
     || !(minSeparation_ >= 0) || !std::isfinite(minSeparation_)
    )
    {
        FatalIOErrorInFunction(dict)
            << "need cutoff > 0 [particle diameters], forceLimit > 0 [N] and"
            << " minSeparation >= 0 [m]; got cutoff " << cutoffDiameters_
            << ", forceLimit " << forceLimit_
            << ", minSeparation " << minSeparation_ << exit(FatalIOError);
    }

    if (particleParticle_ && !vanDerWaals_->hasSphereSphere())
    {
        FatalIOErrorInFunction(dict)
            << "particleParticle true needs the sphere-sphere form of the"
            << " Van der Waals force (physics.md, Sphere-sphere forces), but vanDerWaals "
            << vanDerWaals_->type() << " (Eq. 4.26) is a sphere-half-space"
            << " result with none.  With particleParticle true use"
            << " vanDerWaals none, Gregory or SchenkelKitchener (or set"
            << " particleParticle false)" << exit(FatalIOError);
    }
}


Foam::scalar Foam::colloidalForces::force(const scalar h, const scalar a) const
{
    if (h <= 0 || h >= cutoffDiameters_*2*a)
    {
        return 0;
    }
    const scalar hf = max(h, minSeparation_);
    scalar F = 0;
    forAll(models_, i)
    {
        F += models_[i].force(hf, a);
    }
    return sign(F)*min(mag(F), forceLimit_);
}


Foam::scalar Foam::colloidalForces::forceSphereSphere
(
    const scalar h,
    const scalar a1,
    const scalar a2
) const
{
    if (h <= 0 || h >= cutoffDiameters_*(a1 + a2))
    {
        return 0;
    }
    const scalar hf = max(h, minSeparation_);
    scalar F = 0;
    forAll(models_, i)
    {
        F += models_[i].forceSphereSphere(hf, a1, a2);
    }
    return sign(F)*min(mag(F), forceLimit_);
}


Foam::scalar Foam::colloidalForces::slope(const scalar h, const scalar a) const
{
    if (h <= 0 || h >= cutoffDiameters_*2*a)
    {
        return 0;
    }
    const scalar delta = 1e-4*h;
    return (force(h + delta, a) - force(h - delta, a))/(2*delta);
}
