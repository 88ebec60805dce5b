#include "sph/forces/ViscosityModel.hpp"

#include "sph/forces/ExplicitForces.hpp"

namespace sph
{

std::unique_ptr<ViscosityModel> ViscosityModel::New
(
    const Dictionary* dict,
    const ViscosityContext& context
)
{
    const Dictionary none("viscosity");
    const Dictionary& d = dict ? *dict : none;
    return Selection::New(d, {"wallVelocity", "viscosity", "wall"}, d, context);
}


scalar ViscosityModel::laplacianFactor(const Dictionary& dict, const ViscosityContext& c)
{
    return dict.getWord("laplacianNormalisation", {"none", "lattice"}, "none") == "lattice"
         ? ExplicitForces::latticeLaplacianFactor(c.kernel, c.l0, c.volume) : scalar(1);
}

} // namespace sph
