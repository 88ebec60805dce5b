// Morris's viscosity with the walls' own velocity (Viscosity_Morris1997.hpp).
#include "sph/forces/ExplicitForces.hpp"
#include "sph/forces/ViscosityModel.hpp"

namespace sph
{

namespace
{

class WallVelocityViscosity final : public ViscosityModel
{
public:
    static constexpr const char* typeName = "wall";

    WallVelocityViscosity(const Dictionary& dict, const ViscosityContext& c)
    :
        term_(c.nu, c.volume, kernelH(c.kernel), laplacianFactor(dict, c))
    {}

    void enable(ExplicitForces& forces) const override { forces.enable(term_); }

private:
    Viscosity_Morris1997 term_;
};

const ViscosityModel::Selection::Add<WallVelocityViscosity> addWallVelocityViscosity;

} // namespace

} // namespace sph
