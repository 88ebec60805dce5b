// u = omega x (x - centre) + radialVelocity e_r + axialVelocity axis: a film
// turning with its disk and fed outwards.
#include "setup/velocity/InitialVelocity.hpp"

#include "core/dictionary/readEntries.hpp"

#include <Eigen/Geometry>

namespace sph
{

namespace
{

class RigidRotationVelocity final : public InitialVelocity
{
public:
    static constexpr const char* typeName = "rigidRotation";

    explicit RigidRotationVelocity(const Dictionary& dict)
    :
        axis_(readDirection(dict, "axis")),
        centre_(dict.getOrDefault<Vector3>("centre", Vector3::Zero())),
        omega_(readAngularSpeed(dict)*axis_),
        radialVelocity_(dict.getOrDefault<double>("radialVelocity", 0)),
        axialVelocity_(dict.getOrDefault<double>("axialVelocity", 0))
    {}

    Vector3 operator()(const Vector3& x) const override
    {
        const Vector3 d = x - centre_;
        const Vector3 radial = d - d.dot(axis_)*axis_;
        const scalar r = radial.norm();
        Vector3 u = omega_.cross(d) + axialVelocity_*axis_;
        // On the axis the radial direction is undefined: no radial part.
        if (r > 0) u += radialVelocity_/r*radial;
        return u;
    }

    Vector3 omega() const override { return omega_; }

private:
    Vector3 axis_;
    Vector3 centre_;
    Vector3 omega_;
    scalar radialVelocity_;
    scalar axialVelocity_;
};

const InitialVelocity::Selection::Add<RigidRotationVelocity> addRigidRotationVelocity;

} // namespace

} // namespace sph
