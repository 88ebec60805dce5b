#include "sph/solver/TimeStepLimits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

namespace
{

constexpr scalar infinity = std::numeric_limits<scalar>::infinity();

//- sqrt(|g| H), H the extent of the particles along g.
scalar gravityVelocityScale(const Vector3& g, const std::vector<Vector3>& x)
{
    const scalar gMag = g.norm();
    if (!(gMag > 0) || x.empty())
    {
        return 0;
    }
    const Vector3 n = g/gMag;
    scalar lo = std::numeric_limits<scalar>::max();
    scalar hi = -lo;
    for (const Vector3& p : x)
    {
        lo = std::min(lo, n.dot(p));
        hi = std::max(hi, n.dot(p));
    }
    return std::sqrt(gMag*(hi - lo));
}

} // namespace


TimeStepLimits::TimeStepLimits
(
    const Dictionary& sphSolution,
    const CaseConstants& c,
    const Kernel& kernel,
    const std::vector<Vector3>& x
)
:
    l0_(c.l0),
    velocityScale_(gravityVelocityScale(c.g, x)),
    viscous_(c.nu > 0 ? 0.125*kernelH(kernel)*kernelH(kernel)/c.nu : infinity),
    capillaryFactor_(sphSolution.getOrDefault<double>("capillaryTimeStepFactor", 0.1)),
    capillary_
    (
        c.sigma > 0 ? capillaryFactor_*std::sqrt(c.rho0*c.l0*c.l0*c.l0/(2*pi*c.sigma)) : infinity
    )
{
    if (!(capillaryFactor_ > 0 && capillaryFactor_ <= 1))
    {
        sphSolution.fail("capillaryTimeStepFactor",
                         "expected a factor in (0, 1] of the capillary time-step limit");
    }
}


scalar TimeStepLimits::wanted(scalar maxCo, scalar vMax) const
{
    const scalar v = std::max(vMax, velocityScale_);
    const scalar travel = v > 0 ? maxCo*l0_/v : infinity;
    return std::min({travel, viscous_, capillary_});
}

} // namespace sph
