// The sides of a sector of a body of revolution (the disk's): half-planes
// through rotationAxis at angle 0 (referenceDirection) and rotationAngle.
#include "sph/boundaries/PeriodicTransform.hpp"

#include "core/dictionary/readEntries.hpp"

#include <Eigen/Geometry>

namespace sph
{

namespace
{

struct RotationalPair final : PeriodicPair
{
    static constexpr const char* typeName = "rotational";

    RotationalPair(const std::string& pairName, const Dictionary& dict, const Dictionary&,
                   const std::vector<Vector3>&, scalar)
    {
        name = pairName;
        rotational = true;
        where = dict.entry("rotationAngle").where;
        axis = readDirection(dict, "rotationAxis");
        centre = dict.getOrDefault<Vector3>("rotationCentre", Vector3::Zero());
        const scalar degrees = dict.get<double>("rotationAngle");
        if (!(degrees > 0 && degrees < 180))
        {
            dict.fail
            (
                "rotationAngle",
                "the sector angle must lie in (0, 180) degrees: the sides are planes"
                " through the axis, and only a sector narrower than a half-plane lies"
                " between them"
            );
        }
        angle = degrees*pi/180;

        const Vector3 reference = readReferenceDirection(dict, axis);

        forward = RigidTransform::rotation(axis, centre, angle);
        backward = forward.inverse();
        // Half-planes at angle 0 and theta through the axis, normals inward.
        sideA.point = centre;
        sideA.normal = axis.cross(reference);
        sideB.point = centre;
        sideB.normal = -(forward.R*sideA.normal);
    }
};

const PeriodicPair::Selection::Add<RotationalPair> addRotationalPair;

} // namespace

} // namespace sph
