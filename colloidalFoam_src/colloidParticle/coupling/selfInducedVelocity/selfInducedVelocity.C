#include "selfInducedVelocity.H"
#include "mathematicalConstants.H"
#include <algorithm>
#include <cmath>

namespace
{
    //- Calibrated share of the exact projection (2/3) in the collocated one
    constexpr Foam::scalar projectionShare = 0.7;

    //- Below this Lambda dx^2 the spectrum is the continuum one
    constexpr Foam::scalar continuumBelow = 0.25;

    //- Top of the lattice spectrum, Lambda dx^2 <= 12
    constexpr Foam::scalar spectrumTop = 12;

    //- Bottom of the ladder: the continuum weight below Lambda dx^2 = x is
    //  a fraction ~0.3 sqrt(x) of the steady value (0.1 % at 1e-5)
    constexpr Foam::scalar ladderBottom = 1e-5;

    //- Brillouin-zone sample points per direction
    constexpr Foam::label zoneSamples = 64;

    //- Continuum cumulative weight below x: (2/3)(2 pi)^-3 (4 pi/3) x^{3/2}
    Foam::scalar continuumCumulative(const Foam::scalar x)
    {
        using Foam::constant::mathematical::pi;
        const Foam::scalar y = Foam::min(x, continuumBelow);
        return (2.0/3.0)*(4*pi/3)*y*Foam::sqrt(y)/Foam::pow3(2*pi);
    }
}


const Foam::wordList Foam::selfInducedVelocity::methodNames
({
    "none", "discreteGreen"
});


Foam::selfInducedVelocity::selfInducedVelocity
(
    const fvMesh& mesh,
    const dictionary& dict,
    const bool twoWay,
    const scalar nu,
    const scalar rho
)
:
    mesh_(mesh),
    active_(false),
    nu_(nu),
    rho_(rho),
    dx_(),
    rates_(Zero),
    logStep_(1),
    tableStart_(std::log(ladderBottom*1e-3)),
    tableStep_(0.02),
    ownCumulative_(),
    cornerCumulative_()
{
    const word method
    (
        dict.getOrDefault<word>
        (
            "selfInducedVelocity",
            twoWay ? "discreteGreen" : "none"
        )
    );
    if (!methodNames.found(method))
    {
        FatalIOErrorInFunction(dict)
            << "selfInducedVelocity " << method << " in " << dict.name()
            << ": valid are " << methodNames << exit(FatalIOError);
    }
    active_ = twoWay && method == "discreteGreen";
    if (!active_)
    {
        return;
    }

    computeCellLengths();
    computeSpectrum();

    // The ladder of decay rates nu Lambda_j: from the top of the smallest
    // cell's spectrum down to the bottom of the largest cell's, the same on
    // every processor
    scalar dxMin = gMin(dx_);
    scalar dxMax = gMax(dx_);
    const scalar top = spectrumTop/sqr(dxMin);
    const scalar bottom = ladderBottom/sqr(dxMax);
    logStep_ = std::log(top/bottom)/(nModes - 1);
    forAll(rates_, j)
    {
        rates_[j] = nu_*top*std::exp(-logStep_*j);
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::selfInducedVelocity::computeCellLengths()
{
    // Second moment of volume about the centroid, summed over the tets
    // (cell centre, face centre, two consecutive face points):
    // trace Int x x^T dV = V/20 (sum_i |v_i|^2 + |sum_i v_i|^2), v_i the
    // vertices relative to the centroid
    const pointField& points = mesh_.points();
    const faceList& faces = mesh_.faces();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& C = mesh_.cellCentres();
    const cellList& cells = mesh_.cells();

    dx_.setSize(mesh_.nCells());
    forAll(cells, celli)
    {
        const point& c = C[celli];
        scalar volume = 0;
        scalar moment = 0;
        for (const label facei : cells[celli])
        {
            const face& f = faces[facei];
            const vector fc = Cf[facei] - c;
            forAll(f, k)
            {
                const vector a = points[f[k]] - c;
                const vector b = points[f.nextLabel(k)] - c;
                const scalar v = mag((fc ^ a) & b)/6;
                const vector s = fc + a + b;
                moment += v/20*(magSqr(fc) + magSqr(a) + magSqr(b) + magSqr(s));
                volume += v;
            }
        }
        const scalar sigma2 = moment/(3*volume);
        dx_[celli] = Foam::sqrt(12*sigma2);
    }
}


void Foam::selfInducedVelocity::computeSpectrum()
{
    using constant::mathematical::pi;

    // Histogram of the lattice spectrum in ln(Lambda dx^2)
    const label nBins =
        label((std::log(spectrumTop) - tableStart_)/tableStep_) + 2;
    scalarList own(nBins, Zero);
    scalarList corner(nBins, Zero);

    const label n = zoneSamples;
    const scalar w = 1.0/pow3(scalar(n));
    scalarList th(n), s2(n), c2(n), sn2(n);
    for (label i = 0; i < n; ++i)
    {
        th[i] = (i + 0.5)/n*2*pi - pi;
        s2[i] = 4*sqr(std::sin(th[i]/2));
        c2[i] = std::cos(th[i]/2);
        sn2[i] = sqr(std::sin(th[i]));
    }
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            for (label k = 0; k < n; ++k)
            {
                const scalar lambda = s2[i] + s2[j] + s2[k];
                if (lambda < continuumBelow)
                {
                    continue;
                }
                const scalar P =
                    projectionShare*(2.0/3.0)
                  + (1 - projectionShare)
                   *(1 - (sn2[i] + sn2[j] + sn2[k])/(3*lambda));
                const scalar c =
                    std::cos((th[i] + th[j] + th[k])/2)*c2[i]*c2[j]*c2[k];
                const label bin = min
                (
                    nBins - 1,
                    label((std::log(lambda) - tableStart_)/tableStep_) + 1
                );
                own[bin] += P*w;
                corner[bin] += P*c*w;
            }
        }
    }

    // Cumulative at the bin edges exp(tableStart_ + k tableStep_), plus the
    // continuum part
    ownCumulative_.setSize(nBins);
    cornerCumulative_.setSize(nBins);
    scalar o = 0, cr = 0;
    for (label b = 0; b < nBins; ++b)
    {
        o += own[b];
        cr += corner[b];
        const scalar x = std::exp(tableStart_ + b*tableStep_);
        ownCumulative_[b] = o + continuumCumulative(x);
        cornerCumulative_[b] = cr + continuumCumulative(x);
    }
}


Foam::scalar Foam::selfInducedVelocity::cumulative
(
    const scalarList& table,
    const scalar x
) const
{
    if (!(x > 0))
    {
        return 0;
    }
    const scalar s = (std::log(x) - tableStart_)/tableStep_;
    if (s <= 0)
    {
        return continuumCumulative(x);
    }
    const label k = label(s);
    if (k >= table.size() - 1)
    {
        return table.last();
    }
    const scalar f = s - k;
    return (1 - f)*table[k] + f*table[k + 1];
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::selfInducedVelocity::advance
(
    modes& M,
    const vector& J,
    const scalar dt
) const
{
    forAll(M, j)
    {
        M[j] = (M[j] + J)/(1 + rates_[j]*dt);
    }
}


Foam::vector Foam::selfInducedVelocity::velocity
(
    const modes& M,
    const label celli,
    const scalar wc
) const
{
    // Bin j spans rates_[j] e^{-+h/2}, in Lambda dx^2 of this cell
    const scalar scale = sqr(dx_[celli])/nu_;
    const scalar half = std::exp(0.5*logStep_);
    vector u = Zero;
    forAll(M, j)
    {
        const scalar hi = rates_[j]*scale*half;
        const scalar lo = rates_[j]*scale/half;
        const scalar W =
            wc*(cumulative(ownCumulative_, hi) - cumulative(ownCumulative_, lo))
          + (1 - wc)
           *(
                cumulative(cornerCumulative_, hi)
              - cumulative(cornerCumulative_, lo)
            );
        u += W*M[j];
    }
    return u/(rho_*mesh_.V()[celli]);
}


Foam::vector Foam::selfInducedVelocity::wallImage
(
    const modes& M,
    const scalar l,
    const vector& n
) const
{
    // The continuum spectrum (2/3)(2 pi)^-3 4 pi k^2 dk, k^2 = Lambda, seen
    // at distance r: the isotropic weight of bin j is its integral with
    // sinc(k r), (2/3)(2 pi)^-3 4 pi [g(k r)]_lo^hi / r^3,
    // g(x) = sin x - x cos x (-> x^3/3 at r = 0: the bin's own weight)
    using constant::mathematical::pi;
    const scalar c = (2.0/3.0)*4*pi/pow3(2*pi);
    const scalar half = std::exp(0.25*logStep_);
    const scalar r = 2*l;
    auto g = [](const scalar x)
    {
        return x < 1e-3 ? pow3(x)/3 : std::sin(x) - x*std::cos(x);
    };
    vector phi = Zero;
    forAll(M, j)
    {
        const scalar k = Foam::sqrt(rates_[j]/nu_);
        phi += c*(g(k*half*r) - g(k/half*r))/pow3(r)*M[j];
    }
    phi /= rho_;
    const vector phiN = (phi & n)*n;
    return -(9.0/4.0)*phiN - (9.0/8.0)*(phi - phiN);
}
