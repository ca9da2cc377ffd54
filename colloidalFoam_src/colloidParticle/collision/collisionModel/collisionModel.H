/*---------------------------------------------------------------------------*\
Class
    Foam::collisionModel

Description
    Run-time selectable particle-particle collision model (physics.md, Particle
    collisions), chosen by the keyword `model` of the `collision` sub-dictionary
    of constant/particleProperties (`none` when the dictionary is absent).
    The cloud calls collide() once per time step, after the particles moved.

SourceFiles
    collisionModel.C

\*---------------------------------------------------------------------------*/

#ifndef collisionModel_H
#define collisionModel_H

#include "dictionary.H"
#include "polyMesh.H"
#include "Random.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class pairNeighbours;

class colloidCloud;

class collisionModel
{
public:

    //- Runtime type information
    TypeName("collisionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        collisionModel,
        dictionary,
        (const dictionary& dict, const polyMesh& mesh),
        (dict, mesh)
    );


    // Constructors

        collisionModel(const dictionary&, const polyMesh&) {}

    virtual ~collisionModel() = default;


    // Member Functions

        //- False for `none`
        virtual bool active() const { return true; }

        //- The pair search to note each particle in as it ends its move
        //  (pairNeighbours::noteMoved), if the model has one
        virtual pairNeighbours* movedNotes() const { return nullptr; }

        //- Collide the particles of this processor (with those of other
        //  processors within reach); returns the number of collisions
        //  counted on this processor
        virtual label collide(colloidCloud& cloud) const = 0;
};

} // End namespace Foam

#endif
