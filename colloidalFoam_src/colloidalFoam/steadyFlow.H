/*---------------------------------------------------------------------------*\
Class
    steadyFlow

Description
    When `solveFluid auto` may freeze a flow that has become steady, and
    when a frozen flow must be solved again (docs/particleProperties.md,
    `steadyFlow`).

    Steady: for `steps` consecutive solved time steps
      - the initial residuals of U (its largest over the components that
        carry the flow, max|U_i| > 1e-3 max|U|) and of p (largest over the
        step's pressure correctors) are below `residual`, and
      - the flow changed over the step by less than `change` of its
        largest speed: max|U^n - U^(n-1)| <= change max|U^n|.
    The residuals alone do not say the flow is steady (a transient solved to
    its tolerance has small residuals at every step); the change alone does
    not say the equations are satisfied (a stalled solver changes nothing).

    Two-way coupling: the particles' momentum source f (m/s^2, Eq. 4.2)
    changes a steady flow by about |f|/|grad p| of its speed where it acts
    over the flow's length scale (both balance the viscous term), so the
    flow stays frozen while the volume mean of |f| over the domain is at
    most `coupling` max|grad p| (p kinematic); beyond that it is solved
    again.  (The largest cell value is no measure: a single particle's
    Brownian kick gives its cell a large f that changes the flow only
    around that particle.)  The largest ratio seen is reported at every write.

    While the flow is solved the time step may be shorter than the run's
    (`deltaT`): PISO with central differencing loses diagonal dominance at
    large steps where the cell Peclet number exceeds 2, and a steady flow
    needs no time accuracy, only stability; once frozen the run's deltaT
    (controlDict) applies.

    Keys (optional sub-dictionary `steadyFlow` of particleProperties):
    residual 1e-4, change 1e-7, steps 5, coupling 1e-3, deltaT 0 (the
    run's).

\*---------------------------------------------------------------------------*/

#ifndef steadyFlow_H
#define steadyFlow_H

#include "fvCFD.H"

namespace Foam
{

class steadyFlow
{
    // Private Data

        scalar residual_;
        scalar change_;
        label steps_;
        scalar coupling_;

        //- Time step while the flow is solved (0: the run's)
        scalar deltaT_;

        //- Consecutive steady steps so far
        label quiet_;

        //- The flow after the previous solve
        vectorField Uprevious_;

        //- The last step's figures (for the log)
        scalar UResidual_;
        scalar pResidual_;
        scalar relativeChange_;

        //- Largest |f|/max|grad p| since the last write
        scalar largestSourceRatio_;

        //- max|grad p| of the frozen flow (-1: not yet found)
        scalar drive_;


    // Private Member Functions

        static void refuse
        (
            const dictionary& dict,
            const word& key,
            const scalar value,
            const char* need
        )
        {
            FatalIOErrorInFunction(dict)
                << "steadyFlow " << key << " " << value << " in "
                << dict.name() << ": need " << need << exit(FatalIOError);
        }

        //- The largest initial residual of field name this time step, per
        //  component (0 when it was not solved)
        template<class Type>
        static Type initialResidual(const fvMesh& mesh, const word& name)
        {
            const dictionary& perf = mesh.solverPerformanceDict();
            Type largest(Zero);
            if (perf.found(name))
            {
                const List<SolverPerformance<Type>> sp
                (
                    perf.lookupEntry(name, keyType::LITERAL).stream()
                );
                for (const SolverPerformance<Type>& s : sp)
                {
                    largest = max(largest, s.initialResidual());
                }
            }
            return largest;
        }

        //- U's largest initial residual over the components that carry the
        //  flow (max|U_i| > 1e-3 max|U|): the normalised residual of a
        //  component that is zero up to round-off is O(1) whatever the flow
        static scalar flowResidual(const fvMesh& mesh, const volVectorField& U)
        {
            const vector res = initialResidual<vector>(mesh, U.name());
            const scalar Umax = gMax(mag(U.primitiveField())());
            scalar largest = 0;
            for (direction i = 0; i < vector::nComponents; ++i)
            {
                const scalar Ui = gMax(mag(U.primitiveField().component(i))());
                if (Ui > 1e-3*Umax)
                {
                    largest = max(largest, res[i]);
                }
            }
            return largest;
        }


public:

    explicit steadyFlow(const dictionary& props)
    :
        residual_(1e-4),
        change_(1e-7),
        steps_(5),
        coupling_(1e-3),
        deltaT_(0),
        quiet_(0),
        Uprevious_(),
        UResidual_(GREAT),
        pResidual_(GREAT),
        relativeChange_(GREAT),
        largestSourceRatio_(0),
        drive_(-1)
    {
        const dictionary dict = props.subOrEmptyDict("steadyFlow");
        residual_ = dict.getOrDefault<scalar>("residual", residual_);
        change_ = dict.getOrDefault<scalar>("change", change_);
        steps_ = dict.getOrDefault<label>("steps", steps_);
        coupling_ = dict.getOrDefault<scalar>("coupling", coupling_);
        deltaT_ = dict.getOrDefault<scalar>("deltaT", deltaT_);
        if (!(residual_ > 0)) refuse(dict, "residual", residual_, "> 0");
        if (!(change_ > 0)) refuse(dict, "change", change_, "> 0");
        if (steps_ < 1) refuse(dict, "steps", steps_, "an integer >= 1");
        if (!(coupling_ > 0)) refuse(dict, "coupling", coupling_, "> 0");
        if (deltaT_ < 0) refuse(dict, "deltaT", deltaT_, ">= 0 (0: the run's)");
    }


    //- The criterion, for the log
    void describe(Ostream& os) const
    {
        os  << "initial residuals of U and p < " << residual_
            << " and max|dU| < " << change_ << " max|U| per step, for "
            << steps_ << " consecutive steps";
    }


    //- After a solve: true once the flow has been steady for steps steps
    bool steady(const fvMesh& mesh, const volVectorField& U)
    {
        UResidual_ = flowResidual(mesh, U);
        pResidual_ = initialResidual<scalar>(mesh, "p");

        const vectorField& Un = U.primitiveField();
        scalar dUmax = GREAT;
        if (Uprevious_.size() == Un.size())
        {
            dUmax = gMax(mag(Un - Uprevious_)());
        }
        const scalar Umax = gMax(mag(Un)());
        relativeChange_ = Umax > 0 ? dUmax/Umax : GREAT;
        Uprevious_ = Un;
        drive_ = -1;

        const bool quietStep =
            UResidual_ < residual_
         && pResidual_ < residual_
         && relativeChange_ < change_;
        quiet_ = quietStep ? quiet_ + 1 : 0;
        Info<< "Steady test: initial residuals U " << UResidual_ << ", p "
            << pResidual_ << ", max|dU|/max|U| " << relativeChange_
            << " (steady steps " << quiet_ << " of " << steps_ << ")"
            << endl;
        return quiet_ >= steps_;
    }


    //- Why the flow is steady (after steady() returned true)
    void report(Ostream& os, const Time& runTime) const
    {
        os  << "Fluid steady at t = " << runTime.timeName() << " (step "
            << runTime.timeIndex() << "): initial residuals U "
            << UResidual_ << ", p " << pResidual_ << ", max|dU|/max|U| "
            << relativeChange_ << " per step for " << steps_
            << " steps: frozen (solveFluid auto)" << nl << endl;
    }


    //- Two-way coupling: the particles' source, mean|f|/max|grad p| (p
    //  kinematic); true when it is large enough to change the flow
    bool sourceChangesFlow
    (
        const volVectorField::Internal& f,
        const volScalarField& p
    )
    {
        if (drive_ < 0)
        {
            drive_ = gMax(mag(fvc::grad(p))().primitiveField());
        }
        const scalar drive = drive_;
        // The volume mean of |f|: one particle's kick gives its cell a
        // large f that changes the flow only within about that cell
        const scalarField& V = f.mesh().V();
        const scalar fMean =
            gSum(mag(f.field())*V)/gSum(V);
        const scalar ratio =
            drive > 0 ? fMean/drive : (fMean > 0 ? GREAT : 0);
        largestSourceRatio_ = max(largestSourceRatio_, ratio);
        return ratio > coupling_;
    }


    //- At a write: the largest source ratio since the last one
    void reportSource(Ostream& os, const Time& runTime)
    {
        os  << "Two-way source: mean|f|/max|grad p| <= "
            << largestSourceRatio_ << " up to t = " << runTime.timeName()
            << " (the flow is solved again above " << coupling_ << ")"
            << nl << endl;
        largestSourceRatio_ = 0;
    }


    scalar coupling() const { return coupling_; }

    //- Whether the flow was frozen at the start time (uniform/steadyFlow
    //  of the start time, written by writeState); false when absent
    static bool readFrozen(const Time& runTime)
    {
        IOobject io
        (
            "steadyFlow",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        );
        if (!io.typeHeaderOk<IOdictionary>(true))
        {
            return false;
        }
        const IOdictionary dict(io);
        return dict.getOrDefault<bool>("frozen", false);
    }

    //- At a write: whether the flow is frozen, for a resumed run
    static void writeState(const Time& runTime, const bool frozen)
    {
        IOdictionary dict
        (
            IOobject
            (
                "steadyFlow",
                runTime.timeName(),
                "uniform",
                runTime,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        dict.add("frozen", frozen);
        dict.regIOobject::write();
    }

    //- The time step while the flow is solved: deltaT if given and
    //  shorter than the run's, else the run's
    scalar solvingDeltaT(const scalar runDeltaT) const
    {
        return deltaT_ > 0 ? min(deltaT_, runDeltaT) : runDeltaT;
    }
};

} // End namespace Foam

#endif
