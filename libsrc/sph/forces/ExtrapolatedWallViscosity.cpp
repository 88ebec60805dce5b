// Morris's viscosity with the fluid velocity extrapolated through the
// wallPlanes, so that the no-slip plane is the wall (Viscosity_Morris1997.hpp).
#include "sph/forces/ExplicitForces.hpp"
#include "sph/forces/ViscosityModel.hpp"

#include "core/dictionary/readEntries.hpp"

#include <optional>
#include <vector>

namespace sph
{

namespace
{

std::vector<WallPlane> readWallPlanes(const Dictionary& dict)
{
    std::vector<WallPlane> planes;
    const Dictionary& planesDict = dict.subDict("wallPlanes");
    for (const std::string& key : planesDict.keys())
    {
        const Dictionary& w = planesDict.subDict(key);
        planes.push_back({w.get<Vector3>("point"), readDirection(w, "normal")});
    }
    if (planes.empty())
    {
        dict.fail("wallPlanes", "wallVelocity extrapolated needs at least one plane");
    }
    return planes;
}

class ExtrapolatedWallViscosity final : public ViscosityModel
{
public:
    static constexpr const char* typeName = "extrapolated";

    ExtrapolatedWallViscosity(const Dictionary& dict, const ViscosityContext& c)
    :
        term_(c.nu, c.volume, kernelH(c.kernel), laplacianFactor(dict, c), readWallPlanes(dict),
              dict.getScalarInRange("betaMax", 1.0, std::nullopt))
    {}

    void enable(ExplicitForces& forces) const override { forces.enable(term_); }

private:
    Viscosity_Morris1997Walls term_;
};

const ViscosityModel::Selection::Add<ExtrapolatedWallViscosity> addExtrapolatedWallViscosity;

} // namespace

} // namespace sph
