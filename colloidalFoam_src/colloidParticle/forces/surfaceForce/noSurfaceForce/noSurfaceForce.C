#include "noSurfaceForce.H"
#include "vanDerWaalsModel.H"
#include "doubleLayerModel.H"
#include "hydrophobicModel.H"
#include "addToRunTimeSelectionTable.H"

// The `none` model of each surface-force family, in its family's table

namespace Foam
{
namespace vanDerWaalsModels
{
    typedef noSurfaceForce<vanDerWaalsModel> none;
}
namespace doubleLayerModels
{
    typedef noSurfaceForce<doubleLayerModel> none;
}
namespace hydrophobicModels
{
    typedef noSurfaceForce<hydrophobicModel> none;
}

defineTemplateTypeNameAndDebugWithName(vanDerWaalsModels::none, "none", 0);
defineTemplateTypeNameAndDebugWithName(doubleLayerModels::none, "none", 0);
defineTemplateTypeNameAndDebugWithName(hydrophobicModels::none, "none", 0);

namespace vanDerWaalsModels
{
    addToRunTimeSelectionTable(vanDerWaalsModel, none, dictionary);
}
namespace doubleLayerModels
{
    addToRunTimeSelectionTable(doubleLayerModel, none, dictionary);
}
namespace hydrophobicModels
{
    addToRunTimeSelectionTable(hydrophobicModel, none, dictionary);
}
}
