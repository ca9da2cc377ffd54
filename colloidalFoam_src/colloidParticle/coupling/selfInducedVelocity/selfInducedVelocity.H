/*---------------------------------------------------------------------------*\
Class
    Foam::selfInducedVelocity

Description
    The disturbance a two-way coupled particle's own drag makes in the
    fluid velocity it interpolates, subtracted so that the drag law sees the
    undisturbed velocity (`coupling { twoWay true; selfInducedVelocity
    discreteGreen; }`, the default with two-way coupling; `none` keeps the
    disturbed velocity).  docs/particleProperties.md.

    Why a discrete estimate: the particle's impulse J goes into one cell as
    a top-hat source and comes back through cell-point interpolation, so
    what it sees depends on where in the cell it is (at the cell centre
    about 3.5 times what it sees at a corner) and on the scheme itself.
    A regularised Stokeslet with a Gaussian width (Esmaily & Horwitz 2018,
    the (1 - 0.75 d/dx) drag of their scheme) cannot tell the two apart.
    This estimate is instead the discrete Green's function of the
    solver's own operators on a lattice of cells of side dx (Fourier angle
    theta, theta_i in [-pi, pi]):

        Lambda(theta) = sum_i 4 sin^2(theta_i/2)/dx^2          (7-point
                        Laplacian of the momentum diffusion)
        P(theta)      = a 2/3 + (1 - a)(1 - sum_i sin^2 theta_i/(3 dx^2
                        Lambda))                                (pressure
                        projection of the cell velocity, permutation-
                        averaged: 2/3 exact, 1 - ... collocated; a = 0.7
                        calibrated on settling in 10^3-40^3 cubes)
        implicit Euler: a mode decays by 1/(1 + nu Lambda dt) per step

    An impulse J (momentum the fluid gained) in the cell, tau before, gives
    the cell value and the corner value (the 8 cells around a vertex)

        u_own(tau)    = J/(rho V) (2 pi)^-3 Int P e^{-nu Lambda tau} d^3theta
        u_corner(tau) = J/(rho V) (2 pi)^-3 Int P c(theta) e^{-nu Lambda tau}
                        d^3theta,
        c = cos((theta_x + theta_y + theta_z)/2) prod_i cos(theta_i/2),

    and the particle, with cell-centre weight w_c of its interpolation,
    sees u_s = w_c u_own + (1 - w_c) u_corner.  Grouping the spectrum by its
    decay rate nu Lambda into nModes bins on a logarithmic ladder makes the
    history a sum of exponentials: per particle one vector amplitude per
    bin, M_j <- (M_j + J_step)/(1 + nu Lambda_j dt) at the start of each time
    step (the fluid has then seen the last step's impulse), and

        u_s = sum_j (w_c W_own,j + (1 - w_c) W_corner,j) M_j/(rho V),

    W_j the spectral weight of bin j for the cell's length dx.  The spectrum
    below Lambda dx^2 = 1/4 is the continuum one, (2/3)(2 pi)^-3 4 pi k^2 dk
    with k^2 = Lambda, in closed form.  Long times are exact (the continuum
    t^-1/2 approach to the steady Stokeslet); the steady own-cell value is
    the lattice Green's function, u_s = 1.6 (d/dx) u_rel at a cell centre.

    On other cells dx is the cube of the same second moment of volume,
    dx^2 = 12 sigma^2, sigma^2 = trace(Int (x - x_c)(x - x_c)^T dV)/(3 V),
    and V the cell's volume: a graded or unstructured cell is treated as the
    cube of its spread.  The ladder spans every cell of the mesh (all
    processors), so a particle keeps its amplitudes from cell to cell and
    across processors.

    Conservative: the drag uses U_f - u_s and returns exactly the momentum
    it takes from the particle.  Walls: the wall hindrance lambda_perp,
    lambda_par multiplies the undisturbed velocity, so with wall
    hydrodynamics on the image of the particle's own source in the nearest
    wall (wallImage: the point-force image, -(9/4) normal and -(9/8)
    tangential times the history seen at the image's distance 2l) is
    removed with it; without, the resolved image stays as the leading-order
    (Faxen) wall effect.

SourceFiles
    selfInducedVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef selfInducedVelocity_H
#define selfInducedVelocity_H

#include "fvMesh.H"
#include "FixedList.H"
#include "volMesh.H"

namespace Foam
{

class selfInducedVelocity
{
public:

    //- Decay-rate bins of a particle's impulse history
    static constexpr label nModes = 14;

    typedef FixedList<vector, nModes> modes;


private:

    // Private Data

        const fvMesh& mesh_;

        //- On (two-way coupling with a correction)
        bool active_;

        const scalar nu_;
        const scalar rho_;

        //- Cell length of the lattice estimate, dx = sqrt(12 sigma^2) [m]
        scalarField dx_;

        //- Mode decay rates nu Lambda_j [1/s], top of the spectrum first,
        //  and the ladder's log step
        FixedList<scalar, nModes> rates_;
        scalar logStep_;

        //- Cumulative spectral weight (own cell, corner) below
        //  exp(table_[0] + k*tableStep_) in Lambda dx^2
        scalar tableStart_;
        scalar tableStep_;
        scalarList ownCumulative_;
        scalarList cornerCumulative_;


    // Private Member Functions

        //- The cells' length scale dx from their second moments of volume
        void computeCellLengths();

        //- The spectrum's cumulative tables (Brillouin zone sampled)
        void computeSpectrum();

        //- Cumulative weight below x = Lambda dx^2 from a table
        scalar cumulative(const scalarList& table, const scalar x) const;


public:

    //- The method names
    static const wordList methodNames;

    // Constructors

        //- From the `coupling` dictionary: selfInducedVelocity none |
        //  discreteGreen (default with twoWay)
        selfInducedVelocity
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const bool twoWay,
            const scalar nu,
            const scalar rho
        );


    // Member Functions

        bool active() const { return active_; }

        //- Advance a particle's amplitudes over a time step dt by the
        //  impulse J [kg m/s] it gave the fluid in the last one
        void advance(modes& M, const vector& J, const scalar dt) const;

        //- The self-induced velocity [m/s] in cell celli of a particle with
        //  amplitudes M and cell-centre interpolation weight wc
        vector velocity
        (
            const modes& M,
            const label celli,
            const scalar wc
        ) const;

        //- The velocity [m/s] the image of a particle's own source in a
        //  plane no-slip wall at distance l from its centre (unit normal n
        //  into the fluid) adds to it: the point-force image (Lorentz,
        //  Faxen) -(9/4) Phi_n n - (9/8) Phi_t, Phi the continuum part of
        //  the history seen at the image's distance 2 l,
        //  Phi(r) = sum_j W_j sinc(sqrt(Lambda_j) r) M_j/rho
        vector wallImage
        (
            const modes& M,
            const scalar l,
            const vector& n
        ) const;

        //- Cell length dx of the estimate [m]
        scalar cellLength(const label celli) const { return dx_[celli]; }
};

} // End namespace Foam

#endif
