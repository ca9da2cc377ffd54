// icoFoam's momentum predictor and PISO loop (physics.md, Fluid, Eq. 4.2)

fvVectorMatrix UEqn
(
    fvm::ddt(U)
  + fvm::div(phi, U)
  - fvm::laplacian(nu, U)
);

// physics.md, Two-way coupling: the drag momentum of the particles as the
// explicit source f of Eq. 4.2, f = sum dP/(rho V dt); in UEqn, so the PISO
// correctors keep it
if (cloud.coupling().twoWay())
{
    UEqn -= cloud.momentumSource();
}

if (piso.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));
}

while (piso.correct())
{
    volScalarField rAU(1.0/UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + fvc::interpolate(rAU)*fvc::ddtCorr(U, phi)
    );

    adjustPhi(phiHbyA, U, p);

    constrainPressure(p, U, phiHbyA, rAU);

    while (piso.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(rAU, p) == fvc::div(phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(piso.finalInnerIter())));

        if (piso.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux();
        }
    }

    #include "continuityErrs.H"

    U = HbyA - rAU*fvc::grad(p);
    U.correctBoundaryConditions();
}
