#include "setup/regions/SurfacePerturbation.hpp"

#include <cmath>

namespace sph
{

std::unique_ptr<SurfacePerturbation> SurfacePerturbation::New
(
    const Dictionary& dict,
    scalar radius,
    scalar length
)
{
    return Selection::New(dict, {"type", "surface perturbation", ""}, dict, radius, length);
}

SurfacePerturbation::SurfacePerturbation
(
    const Dictionary& dict,
    scalar radius,
    scalar length,
    std::vector<Mode> modes
)
:
    modes_(std::move(modes)),
    length_(length)
{
    scalar sum = 0, sumSquares = 0;
    for (const Mode& m : modes_)
    {
        sum += m.amplitude;
        sumSquares += m.amplitude*m.amplitude;
    }
    if (!(sum < 1))
    {
        dict.fail("amplitude", "the radius would reach zero: the sum of the modes' amplitudes"
                  " (random: amplitude sqrt(2 modes)) is " + std::to_string(sum)
                  + ", expected < 1");
    }
    baseRadius_ = radius/std::sqrt(1 + 0.5*sumSquares);
}

scalar SurfacePerturbation::radius(scalar s) const
{
    scalar f = 0;
    for (const Mode& m : modes_) f += m.amplitude*std::cos(2*pi*m.waves*s/length_ + m.phase);
    return baseRadius_*(1 + f);
}

scalar SurfacePerturbation::maxRadius() const
{
    scalar sum = 0;
    for (const Mode& m : modes_) sum += m.amplitude;
    return baseRadius_*(1 + sum);
}

} // namespace sph
