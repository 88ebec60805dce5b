#include "vtkIO/SectorRotation.hpp"

#include "core/dictionary/Dictionary.hpp"
#include "sph/boundaries/PeriodicTransform.hpp"

#include <cmath>
#include <sstream>

namespace sph
{

namespace
{
// Sector counts closer than this to a whole number are taken as whole, so
// 360/9 or a fill of 90 deg with 9 deg sectors is not one copy too many.
constexpr double wholeSectorTolerance = 1e-6;
} // namespace

SectorRotation::SectorRotation(const Vector3& axis, const Vector3& centre,
                               double angleDeg)
:
    axis_(axis.normalized()),
    centre_(centre),
    angleDeg_(angleDeg)
{
    if (axis.norm() == 0)
    {
        throw Error("SectorRotation: the rotation axis is the zero vector");
    }
}

SectorRotation SectorRotation::fromSphProperties(const Dictionary& sphProperties)
{
    const Dictionary* periodic = sphProperties.findDict("periodic");
    if (!periodic)
    {
        sphProperties.fail("periodic",
            "periodic copies need a 'periodic' dictionary with an entry of "
            "transformType rotational (rotationAxis, rotationCentre, rotationAngle)");
    }

    if (const std::optional<PeriodicPair> pair = readRotationalPair(sphProperties))
    {
        SectorRotation rotation(pair->axis, pair->centre, pair->angle*180/pi);
        rotation.angleWhere_ = pair->where;
        return rotation;
    }

    periodic->fail("transformType",
        "no entry with transformType rotational: periodic copies are drawn "
        "only for rotational periodicity");
}

SectorRotation SectorRotation::fromCase(const std::filesystem::path& caseDir)
{
    return fromSphProperties(
        Dictionary::fromFile(caseDir/"constant"/"sphProperties"));
}

int SectorRotation::copiesToFill(double fillDeg) const
{
    const double sectors = std::ceil(fillDeg/angleDeg_ - wholeSectorTolerance);
    return sectors > 1 ? int(sectors) - 1 : 0;
}

int SectorRotation::copiesForFullCircle() const
{
    const double sectors = 360.0/angleDeg_;
    if (std::abs(sectors - std::round(sectors)) > wholeSectorTolerance)
    {
        std::ostringstream msg;
        msg << "the sector angle " << angleDeg_ << " deg does not divide 360 deg"
            << " (360/angle = " << sectors << "), so copies cannot fill the"
            << " full circle; choose the angle to fill with -fillAngle";
        throw IOError(angleWhere_, "rotationAngle", msg.str());
    }
    return int(std::round(sectors)) - 1;
}

SectorRotation::Copy SectorRotation::copy(int k) const
{
    const double radians = k*angleDeg_*pi/180.0;
    return Copy{Eigen::AngleAxisd(radians, axis_).toRotationMatrix(), centre_};
}

} // namespace sph
