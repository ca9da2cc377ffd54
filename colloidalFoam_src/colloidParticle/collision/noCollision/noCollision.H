/*---------------------------------------------------------------------------*\
Class
    Foam::collisionModels::none

Description
    No particle-particle collisions (`collision { model none; }`).

\*---------------------------------------------------------------------------*/

#ifndef noCollision_H
#define noCollision_H

#include "collisionModel.H"

namespace Foam
{
namespace collisionModels
{

class none
:
    public collisionModel
{
public:

    TypeName("none");

    none(const dictionary& dict, const polyMesh& mesh)
    :
        collisionModel(dict, mesh)
    {}

    bool active() const override { return false; }

    label collide(colloidCloud&) const override { return 0; }
};

} // End namespace collisionModels
} // End namespace Foam

#endif
