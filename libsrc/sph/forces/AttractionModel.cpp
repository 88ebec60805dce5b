// The paper's pairwise attraction between every pair of liquid particles
// (SurfaceTension_Kanaya.hpp); a wetting factor other than 1 weights the
// liquid-solid pairs.
#include "sph/forces/ExplicitForces.hpp"
#include "sph/forces/SurfaceTensionModel.hpp"

namespace sph
{

namespace
{

class AttractionModel final : public SurfaceTensionModel
{
public:
    static constexpr const char* typeName = "attraction";

    void enable(ExplicitForces& forces, const SurfaceTensionSettings& s, scalar rho0, scalar l0,
                const Kernel&) const override
    {
        // At wetting 1 every pair is alike: the unweighted term is cheaper.
        if (s.wetting != 1) forces.enable(SurfaceTension_KanayaWetting(s, rho0, l0));
        else forces.enable(SurfaceTension_Kanaya(s, rho0, l0));
    }

    scalar youngDupreCosine(const SurfaceTensionSettings& s) const override
    {
        return 2*s.wetting - 1;
    }
};

const SurfaceTensionModel::Selection::Add<AttractionModel> addAttractionModel;

} // namespace

} // namespace sph
