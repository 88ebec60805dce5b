#include "setup/regions/EllipsoidRegion.hpp"

#include "core/dictionary/Dictionary.hpp"

namespace sph
{

namespace
{
const Region::Selection::Add<EllipsoidRegion> addEllipsoidRegion;
}

EllipsoidRegion::EllipsoidRegion(const std::string& name, const Dictionary& dict)
:
    Region(name, dict),
    centre_(dict.get<Vector3>("centre")),
    radii_(dict.get<Vector3>("radii"))
{
    if (!(radii_.array() > 0).all())
    {
        dict.fail("radii", "every semi-axis must be positive");
    }
}

bool EllipsoidRegion::contains(const Vector3& x) const
{
    return (x - centre_).cwiseQuotient(radii_).squaredNorm() <= 1;
}

std::pair<Vector3, Vector3> EllipsoidRegion::bounds() const
{
    return {centre_ - radii_, centre_ + radii_};
}

scalar EllipsoidRegion::volume() const
{
    return 4.0/3.0*pi*radii_.prod();
}

} // namespace sph
