#include "sph/boundaries/SolidMotion.hpp"

namespace sph
{

std::unique_ptr<SolidMotion> SolidMotion::New(const Dictionary& sphProperties)
{
    const Dictionary* dict = sphProperties.findDict("solidMotion");
    // Without a dictionary each wall keeps the velocity it was set up with.
    const Dictionary none("solidMotion");
    const Dictionary& d = dict ? *dict : none;
    return Selection::New(d, {"type", "solid motion", "ownVelocity"}, d);
}

} // namespace sph
