// Whether to solve the fluid each time step.
//
// `solveFluid` in constant/particleProperties: true, false, or auto (the
// default).  auto skips the solve when the fluid is at rest and nothing can
// set it moving: one-way coupling, U zero everywhere, p uniform, and only
// boundary conditions that keep a fluid at rest at rest (a time-varying
// condition such as uniformFixedValue counts as "may move").  A moving
// fluid whose boundary conditions do not change in time is solved until it
// is steady (steadyFlow.H), then frozen; with two-way coupling it is solved
// again whenever the particles' momentum source is large enough to change
// it.  freezeWhenSteady says whether that applies.

bool solveFluid = true;
bool freezeWhenSteady = false;
steadyFlow steady(cloud.particleProperties());
{
    const dictionary& props = cloud.particleProperties();
    const word choice(props.getOrDefault<word>("solveFluid", "auto"));

    if (choice == "true" || choice == "on" || choice == "yes")
    {
        solveFluid = true;
    }
    else if (choice == "false" || choice == "off" || choice == "no")
    {
        solveFluid = false;
    }
    else if (choice == "auto")
    {
        static const wordHashSet keepsRest
        ({
            "fixedValue", "noSlip", "slip", "zeroGradient", "cyclic",
            "processor", "processorCyclic", "empty", "symmetry",
            "symmetryPlane", "wedge", "calculated"
        });

        bool atRest = !cloud.coupling().twoWay();

        for (const vector& u : U.primitiveField())
        {
            atRest = atRest && (u == vector::zero);
        }
        forAll(U.boundaryField(), patchi)
        {
            const fvPatchVectorField& Up = U.boundaryField()[patchi];
            atRest = atRest && keepsRest.found(Up.type());
            for (const vector& u : Up)
            {
                atRest = atRest && (u == vector::zero);
            }
        }

        // A pressure difference would set the fluid moving
        scalar pMin = GREAT, pMax = -GREAT;
        for (const scalar pv : p.primitiveField())
        {
            pMin = min(pMin, pv);
            pMax = max(pMax, pv);
        }
        forAll(p.boundaryField(), patchi)
        {
            const fvPatchScalarField& pp = p.boundaryField()[patchi];
            atRest = atRest && keepsRest.found(pp.type());
            for (const scalar pv : pp)
            {
                pMin = min(pMin, pv);
                pMax = max(pMax, pv);
            }
        }
        reduce(pMin, minOp<scalar>());
        reduce(pMax, maxOp<scalar>());
        atRest = atRest && pMax <= pMin;

        solveFluid = !returnReduce(atRest, andOp<bool>());

        // Boundary conditions that do not change in time: a steady flow
        // stays steady under them
        static const wordHashSet steadyTypes
        ({
            "fixedValue", "noSlip", "slip", "zeroGradient", "cyclic",
            "processor", "processorCyclic", "empty", "symmetry",
            "symmetryPlane", "wedge", "calculated", "fixedGradient",
            "fixedFluxPressure", "inletOutlet"
        });
        std::string changing;
        forAll(U.boundaryField(), patchi)
        {
            const word& type = U.boundaryField()[patchi].type();
            if (changing.empty() && !steadyTypes.found(type))
            {
                changing = "U " + type + " on " + mesh.boundary()[patchi].name();
            }
        }
        forAll(p.boundaryField(), patchi)
        {
            const word& type = p.boundaryField()[patchi].type();
            if (changing.empty() && !steadyTypes.found(type))
            {
                changing = "p " + type + " on " + mesh.boundary()[patchi].name();
            }
        }

        if (solveFluid && changing.empty())
        {
            freezeWhenSteady = true;
            // A run resumed from a time the flow was frozen at keeps it
            // frozen (the uninterrupted run did not solve it again)
            if (steady.readFrozen(runTime))
            {
                solveFluid = false;
                Info<< "Fluid frozen as read (uniform/steadyFlow of time "
                    << runTime.timeName() << ": frozen when written)"
                    << nl << endl;
            }
            Info<< "Fluid solved until steady, then frozen (solveFluid auto): ";
            steady.describe(Info);
            if (cloud.coupling().twoWay())
            {
                Info<< "; solved again while the two-way source exceeds "
                    << steady.coupling() << " of max|grad p|";
            }
            Info<< nl << endl;
        }
        else if (solveFluid)
        {
            Info<< "Fluid solved every step (solveFluid auto): the boundary"
                << " condition " << changing << " may change in time" << nl
                << endl;
        }
    }
    else
    {
        FatalIOErrorInFunction(props)
            << "solveFluid " << choice << " in " << props.name()
            << ": valid are true, false, auto" << exit(FatalIOError);
    }

    if (!solveFluid)
    {
        Info<< "Fluid solve skipped (solveFluid " << choice << "): the flow"
            << " stays as read" << nl << endl;
    }
}
