// A white spectrum: every n = 1..`modes` with eps = amplitude sqrt(2/modes)
// (rms of r/R0 - 1 = amplitude) and a random phase, seeded by `seed`, so the
// instability picks its own wavelength.
#include "setup/regions/SurfacePerturbation.hpp"

#include <cmath>
#include <random>

namespace sph
{

namespace
{

std::vector<SurfacePerturbation::Mode> readRandomModes(const Dictionary& dict)
{
    const scalar amplitude = dict.getScalarInRange("amplitude", 0, 1);
    const int count = dict.get<int>("modes");
    if (count < 1) dict.fail("modes", "expected the number of modes, >= 1");
    const scalar eps = amplitude*std::sqrt(2.0/count);
    // Raw 32-bit draws: std::mt19937's sequence is fixed by the standard,
    // the distributions' mapping of it is not.
    std::mt19937 draw(static_cast<std::mt19937::result_type>(
        dict.getOrDefault<long>("seed", 1)));
    std::vector<SurfacePerturbation::Mode> modes;
    for (int n = 1; n <= count; ++n)
    {
        const scalar phase = 2*pi*(scalar(draw())/4294967296.0);
        modes.push_back({n, eps, phase});
    }
    return modes;
}

class RandomPerturbation final : public SurfacePerturbation
{
public:
    static constexpr const char* typeName = "random";

    RandomPerturbation(const Dictionary& dict, scalar radius, scalar length)
    :
        SurfacePerturbation(dict, radius, length, readRandomModes(dict))
    {}
};

const SurfacePerturbation::Selection::Add<RandomPerturbation> addRandomPerturbation;

} // namespace

} // namespace sph
