#include "setup/regions/BoxRegion.hpp"

#include "core/dictionary/Dictionary.hpp"

namespace sph
{

namespace
{
const Region::Selection::Add<BoxRegion> addBoxRegion;
}

BoxRegion::BoxRegion(const std::string& name, const Dictionary& dict)
:
    Region(name, dict),
    min_(dict.get<Vector3>("min")),
    max_(dict.get<Vector3>("max"))
{
    if (!(min_.array() < max_.array()).all())
    {
        dict.fail("max", "max must be greater than min in every component");
    }
}

bool BoxRegion::contains(const Vector3& x) const
{
    return (x.array() >= min_.array()).all() && (x.array() <= max_.array()).all();
}

scalar BoxRegion::volume() const
{
    return (max_ - min_).prod();
}

} // namespace sph
