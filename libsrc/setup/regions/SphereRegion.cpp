#include "setup/regions/SphereRegion.hpp"

#include "core/dictionary/Dictionary.hpp"
#include "setup/regions/geometry.hpp"

namespace sph
{

namespace
{
const Region::Selection::Add<SphereRegion> addSphereRegion;
}

SphereRegion::SphereRegion(const std::string& name, const Dictionary& dict)
:
    Region(name, dict),
    centre_(dict.get<Vector3>("centre")),
    radius_(readPositive(dict, "radius"))
{}

bool SphereRegion::contains(const Vector3& x) const
{
    return (x - centre_).squaredNorm() <= radius_*radius_;
}

std::pair<Vector3, Vector3> SphereRegion::bounds() const
{
    const Vector3 r = Vector3::Constant(radius_);
    return {centre_ - r, centre_ + r};
}

scalar SphereRegion::volume() const
{
    return 4.0/3.0*pi*radius_*radius_*radius_;
}

} // namespace sph
