/*---------------------------------------------------------------------------*\
Class
    Foam::doubleLayerModel

Description
    Run-time selectable electric double-layer force between a colloidal
    sphere and a plane wall (physics.md, Electric double layer, Gregory 1975,
    linear Poisson-Boltzmann with the Derjaguin approximation), and between two
    spheres (physics.md, Sphere-sphere forces). Selected by the keyword
    `doubleLayer` in the `colloidal` sub-dictionary of
    constant/particleProperties.  Forces are positive for repulsion.

    The electrolyte (concentration, valence, T, epsilonR, zetaParticle,
    zetaWall) is read by the concrete models through electrolyte.  The
    interface is surfaceForceModel's; `none`: noSurfaceForce.

SourceFiles
    doubleLayerModel.C

\*---------------------------------------------------------------------------*/

#ifndef doubleLayerModel_H
#define doubleLayerModel_H

#include "surfaceForceModel.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class doubleLayerModel
:
    public surfaceForceModel
{
public:

    //- Electrolyte and surface properties derived from the dictionary
    struct electrolyte
    {
        //- Ion number density n = 1000 c N_A [1/m^3]
        scalar n;
        //- Debye parameter kappa [1/m] (physics.md, Electric double layer)
        scalar kappa;
        //- Thermal energy k_B T [J]
        scalar kT;
        //- Reduced potentials y = z e zeta/(k_B T) of particle and wall
        scalar yParticle;
        scalar yWall;

        //- Read concentration [mol/L], valence, T [K], epsilonR, zeta [V]
        explicit electrolyte(const dictionary& dict);
    };


    //- Runtime type information
    TypeName("doubleLayerModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        doubleLayerModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    // Constructors

        explicit doubleLayerModel(const dictionary&) {}

    virtual ~doubleLayerModel() = default;


    // The force, energy and sphere-sphere force: surfaceForceModel
};

} // End namespace Foam

#endif
