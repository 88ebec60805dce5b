// The pairwise attraction weighted by each particle's surface weight, so
// that the liquid's interior carries no cohesive pressure
// (SurfaceTension_Kanaya.hpp, "Surface weights").
#include "sph/forces/ExplicitForces.hpp"
#include "sph/forces/SurfaceTensionModel.hpp"

namespace sph
{

namespace
{

class SurfaceAttractionModel final : public SurfaceTensionModel
{
public:
    static constexpr const char* typeName = "surfaceAttraction";

    void enable(ExplicitForces& forces, const SurfaceTensionSettings& s, scalar rho0, scalar l0,
                const Kernel& kernel) const override
    {
        forces.enable(SurfaceTension_KanayaWetting(s, rho0, l0));
        forces.enableSurfaceWeights(kernel, l0);
    }

    scalar youngDupreCosine(const SurfaceTensionSettings& s) const override
    {
        return SurfaceTensionSettings::latticeAdhesion()*s.coefficient*s.wetting - 1;
    }
};

const SurfaceTensionModel::Selection::Add<SurfaceAttractionModel> addSurfaceAttractionModel;

} // namespace

} // namespace sph
