#include "colloidCloud.H"
#include "wallPolyPatch.H"
#include "coupledPolyPatch.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "wedgePolyPatch.H"
#include "mathematicalConstants.H"
#include "particleSuSp.H"

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<colloidParticle>, 0);
}


// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{
    //- Schiller-Naumann drag per unit mass, Eqs. 4.11-4.12 (physics.md,
    //  Drag), on a particle of diameter d at velocity U in fluid at Uc, as a
    //  tensor in the frame of the nearest wall (normal n, corrections
    //  lambda; physics.md, Wall hydrodynamics): normal Dc lambdaPerp
    //  (U_f,n - u_n), tangential Dc (f* U_f,t - lambdaPar u_t)
    particleSuSp dragSuSp
    (
        const colloidCloud& cloud,
        const scalar d,
        const vector& U,
        const vector& Uc,
        const vector& n,
        const wallHydrodynamicsModel::corrections& lambda
    )
    {
        const scalar nu = cloud.nu();
        const scalar Re = mag(Uc - U)*d/nu;
        const scalar ReFunc = Re > 0.01 ? 1 + 0.15*pow(Re, 0.687) : 1;
        const scalar Dc = (24*nu/d)*ReFunc*0.75*cloud.rho()/(d*cloud.rhop());

        particleSuSp drag;
        drag.Su = Dc*Uc;
        drag.Sp = Dc*lambda.par;
        drag.SpNormal = Dc*lambda.perp;
        if (lambda.perp != 1 || lambda.par != 1 || lambda.shear != 1)
        {
            const vector Ucn = (Uc & n)*n;
            drag.Su = Dc*(lambda.perp*Ucn + lambda.shear*(Uc - Ucn));
        }
        return drag;
    }

    //- Weight less buoyancy per unit mass, (1 - rho/rhop) g (physics.md,
    //  Gravity and buoyancy): an explicit part alone
    vector buoyantWeight(const colloidCloud& cloud, const vector& g)
    {
        return (1 - cloud.rho()/cloud.rhop())*g;
    }
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::colloidParticle::collideWithWall
(
    const vector& nw,
    const colloidCloud& cloud
)
{
    // physics.md, Wall collisions: nw is the outward wall normal; only an
    // approaching particle rebounds (Eq. 4.46), then the tangential part is
    // damped (Eq. 4.48)
    const scalar Un = U_ & nw;
    const vector Ut = U_ - Un*nw;

    if (Un > 0)
    {
        U_ -= (1 + cloud.e())*Un*nw;
    }
    U_ -= cloud.mu()*Ut;
}


Foam::colloidParticle::wallState Foam::colloidParticle::probeWall
(
    colloidCloud& cloud
)
{
    const wallState wall = searchWall(cloud);
    wallNormal_ = wall.n;
    wallForce_ = wall.F;
    wallSlope_ = wall.dFdh;
    wallPatch_ = wall.patch;
    return wall;
}


Foam::colloidParticle::wallState Foam::colloidParticle::lastWall
(
    const colloidCloud& cloud
) const
{
    wallState wall;
    if (wallPatch_ >= 0)
    {
        wall.patch = wallPatch_;
        wall.n = wallNormal_;
        wall.F = wallForce_;
        wall.dFdh = wallSlope_;
        wall.lambda = cloud.hydrodynamics().at(h_, radius());
    }
    return wall;
}


Foam::colloidParticle::wallState Foam::colloidParticle::searchWall
(
    colloidCloud& cloud
)
{
    wallState wall;
    if (!cloud.needsWallDistance())
    {
        return wall;
    }

    const wallDistance::nearestWall w =
        cloud.walls().nearest(*this, cloud.wallReach(radius()));
    h_ = w.distance - radius();
    if (!w.found)
    {
        // Beyond the reach of every wall term: no force, no slope, no
        // correction (most particles: nothing more to evaluate)
        Fc_ = Zero;
        return wall;
    }
    wall.F = cloud.colloidalForce(h_, radius());
    Fc_ = wall.F*w.direction;
    wall.n = w.direction;
    wall.patch = w.patch;
    if (cloud.subStepping())
    {
        wall.dFdh = cloud.colloidal().slope(h_, radius());
    }
    wall.lambda = cloud.hydrodynamics().at(h_, radius());
    return wall;
}


Foam::vector Foam::colloidParticle::fluidVelocity
(
    const colloidCloud& cloud,
    const interpolationCellPoint<vector>& UInterp,
    const label sourceCell
) const
{
    const vector Uc = UInterp.interpolate(coordinates(), currentTetIndices());
    if (!cloud.correctsSelfInduced())
    {
        return Uc;
    }
    const selfInducedVelocity& self = cloud.selfInduced();
    // The interpolation weighs the cell value by the barycentric
    // coordinate of the cell centre, coordinates()[0]
    vector Us = self.velocity(selfModes_, sourceCell, coordinates()[0]);

    // Where the wall hindrance lambda_perp, lambda_par multiplies the drag
    // (it holds the whole wall effect) the resolved image of the particle's
    // own source in the nearest wall is part of its disturbance too, so it
    // is removed with it (not counted twice); without wall hydrodynamics
    // the resolved image stays, the leading-order (Faxen) wall effect.
    // The wall of the last probe, at this position up to a sub-step.
    if (wallPatch_ >= 0 && cloud.hydrodynamics().active())
    {
        Us += self.wallImage(selfModes_, h_ + radius(), wallNormal_);
    }
    return Uc - Us;
}


Foam::scalar Foam::colloidParticle::stokesDc(const colloidCloud& cloud) const
{
    return (24*cloud.nu()/d_)*0.75*cloud.rho()/(d_*cloud.rhop());
}


Foam::colloidParticle::updateResult Foam::colloidParticle::updateVelocity
(
    colloidCloud& cloud,
    const label sourceCell,
    const vector& Uc,
    const vector& g,
    const scalar dt,
    const scalar trackTime
)
{
    const scalar m = mass(cloud.rhop());

    // Colloidal force of the nearest wall at the current position (physics.md,
    // Colloidal forces at a wall)
    updateResult result;
    result.wall = probeWall(cloud);
    const wallState& wall = result.wall;
    const vector& nWall = wall.n;

    // physics.md, Velocity update (Eq. 4.7): each force adds its explicit
    // part and implicit coefficients to the sum, then one solve.  A
    // Brownian kick being spent is held apart (Ub_, brownianKick).
    const particleSuSp drag = dragSuSp(cloud, d_, U_, Uc, nWall, wall.lambda);
    particleSuSp forces = drag;
    forces.Su += buoyantWeight(cloud, g);

    // The wall's and the other particles' colloidal forces (physics.md,
    // Colloidal forces at a wall; Sphere-sphere forces): explicit.  Where
    // the wall force falls with h (dF/dh < 0, a restoring force) it is
    // linearised about this position over the next displacement,
    // F(h + tau u_n) ~ F + dF/dh tau u_n, tau the next sub-step: its
    // implicit part joins drag's along the normal.  Stable for any dt; the
    // resting point F = weight is unchanged.  tau: what is left of the step
    // (else a whole step), cut by the sub-step bounds at the velocity this
    // gives (twice: each cut raises the velocity, the bound then only
    // shortens the step, so the damping errs on the safe side).  A Brownian
    // kick gets the same Sp for its own sub-step.
    forces.Su += (Fc_ + Fp_)/m;
    if (wall.dFdh < 0 && dt > 0)
    {
        const vector Ustar = U_ + dt*forces.Su;
        const scalar uStarN = mag(Ustar & nWall);
        const scalar left = (1 - stepFraction())*trackTime;
        scalar tau = left > 1e-12*trackTime ? left : trackTime;
        for (int iter = 0; iter < 2 && cloud.subStepping(); ++iter)
        {
            const scalar Sp = -wall.dFdh*tau/m;
            const scalar un = uStarN/(1 + dt*(drag.SpNormal + Sp));
            tau = min
            (
                tau,
                subStepFraction(cloud, wall, un, drag.SpNormal, trackTime)
               *trackTime
            );
        }
        // physics.md's Sp is this times dt
        forces.SpNormal += -wall.dFdh*tau/m;
    }

    U_ = implicitVelocity(U_, forces, nWall, dt);

    // physics.md, Two-way coupling: the fluid gains the momentum the drag took
    // from the particle, m Dc (u_new - U_f) dt with the implicit velocity of
    // Eq. 4.7 (4.15); near a wall m dt (Dt u + (Dn - Dt) u_n n - Dc (lambdaPerp
    // U_f,n + f* U_f,t))
    if (cloud.coupling().twoWay())
    {
        const wallHydrodynamicsModel::corrections& lambda = wall.lambda;
        vector dP;
        if (lambda.perp == 1 && lambda.par == 1 && lambda.shear == 1)
        {
            dP = m*drag.Sp*dt*(U_ - Uc);
        }
        else
        {
            const vector dragU =
                drag.Sp*U_ + (drag.SpNormal - drag.Sp)*(U_ & nWall)*nWall;
            dP = m*dt*(dragU - drag.Su);
        }
        cloud.coupling().add(sourceCell, dP);
        selfImpulse_ += dP;
    }

    if (cloud.subStepping())
    {
        result.maxFraction = subStepFraction
        (
            cloud, wall, mag(U_ & nWall), drag.SpNormal, trackTime
        );
    }

    return result;
}


void Foam::colloidParticle::brownianKick
(
    colloidCloud& cloud,
    const wallState& wall,
    const scalar tau,
    const scalar trackTime
)
{
    Ub_ = Zero;
    UbAfter_ = Zero;

    // Round-off remnants of a step (below 1e-12 of it: tracking leaves
    // ~1e-16) draw nothing, so the draws do not depend on the mesh or the
    // decomposition
    if (!(tau > 1e-12*trackTime))
    {
        return;
    }

    const scalar m = mass(cloud.rhop());
    const scalar Dc = stokesDc(cloud);
    const wallHydrodynamicsModel::corrections& lambda = wall.lambda;
    const vector& n = wall.n;

    splitMixRandom rnd
    (
        cloud.particleRandom(origProc(), origId(), branch_, subStep_)
    );
    ++subStep_;
    vector Fb = cloud.brownian().force
    (
        rnd, m*Dc, tau, n, lambda.perp, lambda.par
    );

    // The drift of position-dependent diffusion,
    // zeta lambdaPerp dD_perp/dz = -k_B T lambdaPerp'/(a lambdaPerp), the
    // Ito correction of an overdamped step (Ermak & McCammon 1978).
    // Weighted by c/(1 + c), c = tau Dc lambdaPerp, the share of a kick
    // spent within its own sub-step: 1 overdamped, 0 inertial (where the
    // resolved velocity relaxes along the path and needs no drift).
    const scalar cn = tau*Dc*lambda.perp;
    const scalar ct = tau*Dc*lambda.par;

    // A restoring force is implicit (updateVelocity): it damps the kick by
    // 1 + r as it damps the drift, r = k tau/zeta_perp (k = -dF/dh; the
    // stiffness over the drag across the sub-step).  The implicit map
    // x' = (x + kick)/(1 + r) of a harmonic well then spreads by
    // 2 D tau/((1 + r)^2 - 1) = (k_B T/k)/(1 + r/2) in steady state: too
    // narrow, so that fewer particles climb out of a secondary minimum
    // towards its barrier.  The normal kick is larger by sqrt(1 + r/2): the
    // spread is k_B T/k at any r (physics.md, Brownian motion).
    const scalar stiff = wall.dFdh < 0 ? -wall.dFdh*tau*tau/m : 0;
    if (stiff > 0)
    {
        Fb += (Foam::sqrt(1 + 0.5*stiff/(1 + cn)) - 1)*(Fb & n)*n;
    }

    if (lambda.dPerp != 0 && cloud.hydrodynamics().drift())
    {
        Fb -=
            (cn/(1 + cn))*cloud.brownian().kT()*lambda.dPerp
           /(radius()*lambda.perp)*n;
    }

    // The velocity this force gives over tau with implicit drag (and the
    // implicit part of a restoring colloidal force, as in updateVelocity):
    // the kick (physics.md, Brownian motion: <dx^2> = 2 D tau per direction
    // whatever tau Dc); after the sub-step the drag has relaxed it once more
    const scalar dn = 1 + cn + stiff;
    const scalar dt = 1 + ct;
    const vector Fbn = (Fb & n)*n;
    Ub_ = (tau/m)*(Fbn/dn + (Fb - Fbn)/dt);
    const vector Ubn = (Ub_ & n)*n;
    UbAfter_ = Ubn/dn + (Ub_ - Ubn)/dt;
}


Foam::scalar Foam::colloidParticle::subStepFraction
(
    const colloidCloud& cloud,
    const wallState& wall,
    const scalar un,
    const scalar Dn,
    const scalar trackTime
) const
{
    const colloidalForces& forces = cloud.colloidal();
    if (!(h_ < forces.cutoffDiameters()*d_) || trackTime <= 0)
    {
        return 1;
    }

    scalar tau = trackTime;

    // Displacement bound: a fraction of the gap and of the force's length
    // scale -- the models' decay length, or with subStepScale force the
    // larger of it and the force's own |F/(dF/dh)| (h/2 for unretarded Van
    // der Waals: the force changes by at most subStepLength of itself per
    // sub-step where it decays slower than the double layer) --, never
    // below 0.1 nm (or minSeparation): no Zeno steps at contact
    const scalar forceScale =
        cloud.forceScaleBound() && mag(wall.dFdh) > VSMALL
      ? mag(wall.F/wall.dFdh)
      : scalar(0);
    const scalar length = max
    (
        cloud.subStepLength()*min
        (
            max(h_, scalar(0)),
            max(forces.decayLength(), forceScale)
        ),
        max(forces.minSeparation(), colloidalForces::defaultMinSeparation)
    );
    scalar tauDrift = GREAT;
    if (un*tau > length)
    {
        tauDrift = length/un;
        tau = tauDrift;
    }

    // Stability of the explicit force where it grows with h: the map of
    // Eq. 4.7 with a force slope k > 0 is stable for dt^2 k/m < 4 + 2 dt Dn;
    // a quarter of that: dt k/(m Dn) <= 0.5 overdamped, dt omega <= 1
    // inertial
    const scalar m = mass(cloud.rhop());
    if (wall.dFdh > 0)
    {
        const scalar beta = 0.25;
        const scalar p = wall.dFdh/m;
        const scalar tauK =
            (beta*Dn + Foam::sqrt(sqr(beta*Dn) + 4*beta*p))/p;
        tau = min(tau, tauK);
    }

    // Brownian kicks sigma = sqrt(2 D_perp dt) resolve the force: at most
    // subStepLength times the gap (a kick cannot jump a barrier: from a
    // secondary minimum it would take ~10 sigma), and on the thermal scale
    // the colloidal energy changes by at most eps = subStepEnergy k_B T,
    // |F| sigma + |dF/dh| sigma^2/2 <= eps (|dF/dh| dt/zeta <=
    // 2 subStepEnergy resolves a well).  Beyond the cutoff: no bound.
    if (cloud.brownian().active())
    {
        const scalar kT = cloud.brownian().kT();
        const scalar eps = cloud.subStepEnergy()*kT;
        const scalar absF = mag(wall.F);
        const scalar den =
            absF + Foam::sqrt(sqr(absF) + 2*mag(wall.dFdh)*eps);
        scalar sigma = cloud.subStepLength()*max
        (
            h_,
            max(forces.minSeparation(), colloidalForces::defaultMinSeparation)
        );
        if (den > VSMALL)
        {
            sigma = min(sigma, 2*eps/den);
        }
        const scalar Dperp = kT/(m*Dn);
        tau = min(tau, sqr(sigma)/(2*Dperp));
    }

    const scalar floor = trackTime/cloud.maxSubSteps();
    if (cloud.brownian().active() && tauDrift < floor)
    {
        // A short kick (the last piece of a step, a sub-step cut by a
        // contact) leaves the particle moving at up to its thermal speed
        // sqrt(k_B T/m), which the drag relaxes within the relaxation
        // time 1/Dn.  Followed for the floor dt/maxSubSteps instead, the
        // position update (with the velocity at the sub-step's start) would
        // carry it over nanometres, across a barrier in one sub-step.  The
        // drift bound therefore holds down to one relaxation time.
        return min(floor, max(tauDrift, 1/Dn))/trackTime;
    }
    return max(tau, floor)/trackTime;
}


bool Foam::colloidParticle::bridgeCaptures
(
    const colloidCloud& cloud,
    const wallState& wall,
    const scalar h0,
    const scalar dt
) const
{
    const scalar hA = cloud.adsorptionGap(radius());
    if (wall.patch < 0 || hA < 0 || !(dt > 0))
    {
        return false;
    }
    const scalar x0 = h0 - hA;
    const scalar x1 = h_ - hA;
    if (!(x0 > 0) || !(x1 > 0))
    {
        return false;
    }
    // D_perp = k_B T/(zeta lambdaPerp) at the start of the sub-step
    const scalar Dperp =
        cloud.brownian().kT()
       /(mass(cloud.rhop())*stokesDc(cloud)*wall.lambda.perp);
    const scalar exponent = x0*x1/(Dperp*dt);
    if (exponent > 40)
    {
        // exp(-40) = 4e-18: no draw (most sub-steps)
        return false;
    }
    // Its own stream: the kicks' draws are unchanged by the test
    splitMixRandom rnd
    (
        cloud.particleRandom(origProc(), origId(), branch_, -1 - subStep_)
    );
    return rnd.sample01() < std::exp(-exponent);
}


bool Foam::colloidParticle::split(colloidCloud& cloud)
{
    const importanceSplitting& splitting = cloud.splitting();
    const label now = splitting.level(h_);
    if (now < level_ - 1 || (now == 0 && level_ > 0))
    {
        // Fallen by m levels, two or more or out of the first: survives with
        // probability factor^-m, at weight w factor^m.  A fall of one level
        // within them waits: a particle moving to and fro across a level
        // would otherwise be split and culled at every crossing, which adds
        // to the spread of the weights and nothing to the mean
        const scalar gain = splitting.gain(level_ - now);
        splitMixRandom rnd(cloud.rouletteRandom(*this, subStep_));
        if (rnd.sample01()*gain >= 1)
        {
            cloud.countCulled();
            return false;
        }
        weight_ *= gain;
        level_ = now;
    }
    else if (now > level_)
    {
        // Risen by m levels: factor^m copies of weight w/factor^m, this one
        // among them, each drawing its own kicks from here on
        const label n = label(splitting.gain(now - level_) + 0.5);
        weight_ /= n;
        level_ = now;
        for (label copy = 1; copy < n; ++copy)
        {
            colloidParticle* c = new colloidParticle(*this);
            c->branch_ = cloud.copyBranch(*this, subStep_, copy);
            cloud.addCopy(c);
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::colloidParticle::move
(
    colloidCloud& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    td.switchProcessor = false;
    td.keepParticle = true;

    // Cloud::move calls every particle again after each parallel transfer:
    // one that has ended its step is noted once, when it ends it
    if (stepFraction() >= 1)
    {
        return true;
    }

    if (adsorbed_)
    {
        stepFraction() = 1;
        cloud.noteMoved(*this);
        return true;
    }

    if (stepFraction() == 0)
    {
        subStep_ = 0;

        // The fluid has seen the impulse of the last step (selfInducedVelocity),
        // unless it was not solved: a frozen flow carries none of it
        if (cloud.selfInduced().active())
        {
            if (cloud.correctsSelfInduced())
            {
                cloud.selfInduced().advance(selfModes_, selfImpulse_, trackTime);
            }
            else
            {
                selfModes_ = Zero;
            }
            selfImpulse_ = Zero;
        }
        if (kickEnd_ != 0)
        {
            endKick();
        }
    }

    const bool brownian = cloud.brownian().active();

    // The wall as the first sub-step sees it, and the longest
    // sub-step from the state here (1: the whole step)
    wallState wall;
    scalar maxFraction = 1;
    if (cloud.subStepping() || brownian)
    {
        wall = wallPatch_ == notProbed ? probeWall(cloud) : lastWall(cloud);
        if (cloud.subStepping())
        {
            maxFraction = subStepFraction
            (
                cloud,
                wall,
                mag((U_ - Ub_) & wall.n),
                stokesDc(cloud)*wall.lambda.perp,
                trackTime
            );
        }
    }

    label facesCrossed = 0;
    while (td.keepParticle && !td.switchProcessor && stepFraction() < 1)
    {
        scalar f = min(1 - stepFraction(), maxFraction);

        // physics.md, Brownian motion: the Brownian kick of a sub-step, drawn
        // at its start for its length and spent over all of it, across face
        // crossings and processor transfers, so that its displacement is sqrt(2
        // D tau) xi however the step is cut
        if (brownian)
        {
            const scalar left = kickEnd_ - stepFraction();
            if (kickEnd_ != 0 && left > 1e-12)
            {
                f = min(left, 1 - stepFraction());
            }
            else
            {
                if (kickEnd_ != 0)
                {
                    endKick();
                }
                kickEnd_ =
                    f < 1 - stepFraction() ? stepFraction() + f : scalar(1);
                brownianKick(cloud, wall, f*trackTime, trackTime);
                U_ += Ub_;
            }
        }

        const vector displacement = f*trackTime*U_;

        // physics.md, Wall collisions: end this sub-step where the surface
        // touches a wall
        scalar lambda = 1;
        vector nw = Zero;
        const bool touches =
            cloud.walls().contact(*this, radius(), displacement, lambda, nw);

        // The cell the particle travels through (the source of the drag
        // momentum of this fraction), also when it ends the fraction on an
        // internal or a processor face (serial = parallel)
        const label travelled = cell();
        const scalar sfrac = stepFraction();
        const scalar remaining = trackToFace(lambda*displacement, lambda*f);
        facesCrossed += onInternalFace();
        hitFace(lambda*displacement, cloud, td);

        if (!td.keepParticle)
        {
            break;
        }

        // The velocity update of the fraction travelled, also when the
        // particle stopped on a processor face (it continues on the
        // neighbour, as across an internal face: serial = parallel).  The
        // kick being spent is not relaxed until its sub-step ends.
        const scalar dt = (stepFraction() - sfrac)*trackTime;
        const vector Uc = fluidVelocity(cloud, td.UInterp(), travelled);

        const scalar hStart = h_;
        const wallState wallStart = wall;

        U_ -= Ub_;
        const updateResult update =
            updateVelocity(cloud, travelled, Uc, td.g(), dt, trackTime);
        U_ += Ub_;
        wall = update.wall;

        const bool bridged =
            brownian
         && cloud.brownian().bridge()
         && bridgeCaptures(cloud, wallStart, hStart, dt);
        maxFraction = update.maxFraction;

        const bool contact = touches && remaining <= 0;
        if
        (
            kickEnd_ != 0
         && (contact || stepFraction() >= kickEnd_ - 1e-12)
        )
        {
            endKick();
        }

        if (bridged || cloud.adsorbs(h_, radius()))
        {
            // physics.md, Adsorption and surface coverage: immobilised in the
            // primary minimum, kept in the cloud
            adsorbed_ = 1;
            adsorbedPatch_ = wall.patch;
            U_ = Zero;
            Ub_ = Zero;
            UbAfter_ = Zero;
            kickEnd_ = 0;
            stepFraction() = 1;
            cloud.countAdsorbed(adsorbedPatch_, radius(), weight_);
            break;
        }

        if (contact)
        {
            collideWithWall(nw, cloud);
        }

        if (cloud.splitting().active() && kickEnd_ == 0 && !split(cloud))
        {
            td.keepParticle = false;
        }
    }

    // Crossing two internal faces in a step takes more than a cell length
    if (facesCrossed > 1 && td.keepParticle)
    {
        cloud.noteCourant(mag(U_)*trackTime/cbrt(cloud.mesh().V()[cell()]));
    }

    if (td.keepParticle && !td.switchProcessor)
    {
        cloud.noteMoved(*this);
    }
    return td.keepParticle;
}


bool Foam::colloidParticle::hitPatch(colloidCloud& cloud, trackingData& td)
{
    const polyPatch& pp = mesh().boundaryMesh()[patch()];

    const bool open =
        !isA<wallPolyPatch>(pp)
     && !isA<coupledPolyPatch>(pp)
     && !isA<symmetryPolyPatch>(pp)
     && !isA<symmetryPlanePolyPatch>(pp)
     && !isA<wedgePolyPatch>(pp);

    if (open)
    {
        // Inlets and outlets: the particle leaves the domain
        cloud.countExited();
        td.keepParticle = false;
        return true;
    }
    return false;
}


void Foam::colloidParticle::hitProcessorPatch(colloidCloud&, trackingData& td)
{
    td.switchProcessor = true;
}


void Foam::colloidParticle::hitWallPatch(colloidCloud& cloud, trackingData&)
{
    collideWithWall(normal(), cloud);
}


void Foam::colloidParticle::transformProperties(const tensor& T)
{
    wallPatch_ = notProbed;
    particle::transformProperties(T);
    U_ = transform(T, U_);
    Fc_ = transform(T, Fc_);
    for (vector& M : selfModes_)
    {
        M = transform(T, M);
    }
    selfImpulse_ = transform(T, selfImpulse_);
}


void Foam::colloidParticle::transformProperties(const vector& separation)
{
    wallPatch_ = notProbed;
    particle::transformProperties(separation);
}
