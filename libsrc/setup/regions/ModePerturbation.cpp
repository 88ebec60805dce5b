// One mode: n = `waves` wavelengths along L, eps = `amplitude`, phase
// `phase` [deg] (default 0: a bulge at point1).
#include "setup/regions/SurfacePerturbation.hpp"

namespace sph
{

namespace
{

std::vector<SurfacePerturbation::Mode> readMode(const Dictionary& dict)
{
    const scalar amplitude = dict.getScalarInRange("amplitude", 0, 1);
    const int waves = dict.get<int>("waves");
    if (waves < 1) dict.fail("waves", "expected a whole number of wavelengths >= 1");
    const scalar phase = dict.getOrDefault<double>("phase", 0)*pi/180;
    return {{waves, amplitude, phase}};
}

class ModePerturbation final : public SurfacePerturbation
{
public:
    static constexpr const char* typeName = "mode";

    ModePerturbation(const Dictionary& dict, scalar radius, scalar length)
    :
        SurfacePerturbation(dict, radius, length, readMode(dict))
    {}
};

const SurfacePerturbation::Selection::Add<ModePerturbation> addModePerturbation;

} // namespace

} // namespace sph
