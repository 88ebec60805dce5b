// u = (strainRate/2) (3 (d . axis) axis - d), d = x - centre: the potential
// flow of a drop's l = 2 mode (InitialVelocity.hpp).
#include "setup/velocity/InitialVelocity.hpp"

#include "core/dictionary/readEntries.hpp"

namespace sph
{

namespace
{

class AxisymmetricStrainVelocity final : public InitialVelocity
{
public:
    static constexpr const char* typeName = "axisymmetricStrain";

    explicit AxisymmetricStrainVelocity(const Dictionary& dict)
    :
        axis_(readDirection(dict, "axis")),
        centre_(dict.getOrDefault<Vector3>("centre", Vector3::Zero())),
        strainRate_(dict.get<double>("strainRate"))
    {}

    Vector3 operator()(const Vector3& x) const override
    {
        const Vector3 d = x - centre_;
        return (0.5*strainRate_)*(3*d.dot(axis_)*axis_ - d);
    }

private:
    Vector3 axis_;
    Vector3 centre_;
    scalar strainRate_;
};

const InitialVelocity::Selection::Add<AxisymmetricStrainVelocity> addAxisymmetricStrainVelocity;

} // namespace

} // namespace sph
