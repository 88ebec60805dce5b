#include "setup/regions/CylinderRegion.hpp"

#include "core/dictionary/Dictionary.hpp"
#include "setup/regions/geometry.hpp"

namespace sph
{

namespace
{
const Region::Selection::Add<CylinderRegion> addCylinderRegion;
}

CylinderRegion::CylinderRegion(const std::string& name, const Dictionary& dict)
:
    Region(name, dict),
    point1_(dict.get<Vector3>("point1")),
    point2_(dict.get<Vector3>("point2")),
    radius_(readPositive(dict, "radius")),
    axis_(point2_ - point1_),
    length_(axis_.norm())
{
    if (length_ == 0) dict.fail("point2", "point2 must differ from point1");
    axis_ /= length_;
    if (const Dictionary* surface = dict.findDict("surfacePerturbation"))
    {
        surface_ = SurfacePerturbation::New(*surface, radius_, length_);
    }
    else if (dict.found("surfacePerturbation"))
    {
        dict.fail("surfacePerturbation", "expected a sub-dictionary { type mode|random; ... }");
    }
}

bool CylinderRegion::contains(const Vector3& x) const
{
    const Vector3 d = x - point1_;
    const scalar z = d.dot(axis_);
    const scalar r = surface_ ? surface_->radius(z) : radius_;
    return z >= 0 && z <= length_ && (d - z*axis_).squaredNorm() <= r*r;
}

std::pair<Vector3, Vector3> CylinderRegion::bounds() const
{
    return geometry::cylinderBounds(point1_, point2_,
                                    surface_ ? surface_->maxRadius() : radius_);
}

scalar CylinderRegion::volume() const
{
    // Also with a surfacePerturbation, whose R0 keeps this volume.
    return pi*radius_*radius_*length_;
}

std::optional<PolarExtent> CylinderRegion::polarExtent() const
{
    // The polar rings cannot follow a radius that varies along the axis.
    if (surface_) return std::nullopt;
    return PolarExtent{point1_, axis_, normalTo(axis_), 0, radius_, 0, 2*pi, 0, length_};
}

} // namespace sph
