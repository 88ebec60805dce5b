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

Viscosity_Morris1997Walls readTerm(const Dictionary& dict, const ViscosityContext& c,
                                   scalar lambda)
{
    // In this order, so that the first error is the same on every compiler.
    const scalar betaMax = dict.getScalarInRange("betaMax", 1.0, std::nullopt);
    std::vector<WallPlane> planes = readWallPlanes(dict);
    return Viscosity_Morris1997Walls(c.nu, c.volume, kernelH(c.kernel), lambda,
                                     std::move(planes), betaMax);
}

class ExtrapolatedWallViscosity final : public ViscosityModel
{
public:
    static constexpr const char* typeName = "extrapolated";

    ExtrapolatedWallViscosity(const Dictionary& dict, const ViscosityContext& c)
    :
        term_(readTerm(dict, c, laplacianFactor(dict, c)))
    {}

    void enable(ExplicitForces& forces) const override { forces.enable(term_); }

private:
    Viscosity_Morris1997Walls term_;
};

const ViscosityModel::Selection::Add<ExtrapolatedWallViscosity> addExtrapolatedWallViscosity;

} // namespace

} // namespace sph
