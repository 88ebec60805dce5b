#include "setup/regions/AnnularSectorRegion.hpp"

#include "core/dictionary/Dictionary.hpp"
#include "setup/regions/geometry.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <vector>

namespace sph
{

namespace
{

const Region::Selection::Add<AnnularSectorRegion> addAnnularSectorRegion;

// Angles this close to a side count as on it (boundary included).
constexpr scalar angleTolerance = 1e-12;

scalar wrapAngle(scalar theta)
{
    const scalar wrapped = std::fmod(theta, 2*pi);
    return wrapped < 0 ? wrapped + 2*pi : wrapped;
}

} // namespace

AnnularSectorRegion::AnnularSectorRegion(const std::string& name, const Dictionary& dict)
:
    Region(name, dict)
{
    extent_.centre = dict.get<Vector3>("centre");
    extent_.axis = readDirection(dict, "axis");

    const Vector3 reference = dict.found("referenceDirection")
        ? readDirection(dict, "referenceDirection")
        : normalTo(extent_.axis);
    const Vector3 normal = reference - reference.dot(extent_.axis)*extent_.axis;
    if (normal.norm() < 1e-9)
    {
        dict.fail("referenceDirection", "must not be parallel to the axis");
    }
    extent_.reference = normal.normalized();

    std::tie(extent_.rMin, extent_.rMax) = readRange(dict, "radialRange");
    if (extent_.rMin < 0) dict.fail("radialRange", "the inner radius must not be negative");

    const auto [a0, a1] = readRange(dict, "angleRange");
    if (a1 - a0 > 360)
    {
        std::ostringstream msg;
        msg << "the angle span must be in (0, 360] degrees, got " << a1 - a0;
        dict.fail("angleRange", msg.str());
    }
    extent_.angleStart = a0*pi/180;
    extent_.angleSpan = (a1 - a0)*pi/180;

    std::tie(extent_.axialMin, extent_.axialMax) = readRange(dict, "axialRange");
}

bool AnnularSectorRegion::contains(const Vector3& x) const
{
    const PolarExtent& e = extent_;
    const Vector3 d = x - e.centre;
    const scalar z = d.dot(e.axis);
    if (z < e.axialMin || z > e.axialMax) return false;

    const Vector3 radial = d - z*e.axis;
    const scalar r = radial.norm();
    if (r < e.rMin || r > e.rMax) return false;
    if (e.angleSpan >= 2*pi || r == 0) return true;

    const scalar theta = std::atan2(radial.dot(e.axis.cross(e.reference)),
                                    radial.dot(e.reference));
    const scalar phi = wrapAngle(theta - e.angleStart);
    return phi <= e.angleSpan + angleTolerance || phi >= 2*pi - angleTolerance;
}

std::pair<Vector3, Vector3> AnnularSectorRegion::bounds() const
{
    // Coordinate k is c_k + z a_k + r (cos t e1_k + sin t e2_k): linear in z
    // and r, so its extremes lie at the ends of the ranges or, in angle, at
    // the sides or where cos(t - phi_k) = +-1.
    const PolarExtent& e = extent_;
    const Vector3 e1 = e.reference;
    const Vector3 e2 = e.axis.cross(e.reference);

    Vector3 lo, hi;
    for (int k = 0; k < 3; ++k)
    {
        std::vector<scalar> angles{e.angleStart, e.angleStart + e.angleSpan};
        const scalar phi = std::atan2(e2[k], e1[k]);
        for (scalar t : {phi, phi + pi})
        {
            if (wrapAngle(t - e.angleStart) <= e.angleSpan)
            {
                angles.push_back(t);
            }
        }

        scalar radialLo = std::numeric_limits<scalar>::max();
        scalar radialHi = std::numeric_limits<scalar>::lowest();
        for (scalar t : angles)
        {
            const scalar g = std::cos(t)*e1[k] + std::sin(t)*e2[k];
            for (scalar r : {e.rMin, e.rMax})
            {
                radialLo = std::min(radialLo, r*g);
                radialHi = std::max(radialHi, r*g);
            }
        }
        const scalar zLo = std::min(e.axialMin*e.axis[k], e.axialMax*e.axis[k]);
        const scalar zHi = std::max(e.axialMin*e.axis[k], e.axialMax*e.axis[k]);
        lo[k] = e.centre[k] + zLo + radialLo;
        hi[k] = e.centre[k] + zHi + radialHi;
    }
    return {lo, hi};
}

scalar AnnularSectorRegion::volume() const
{
    const PolarExtent& e = extent_;
    return 0.5*e.angleSpan*(e.rMax*e.rMax - e.rMin*e.rMin)*(e.axialMax - e.axialMin);
}

} // namespace sph
