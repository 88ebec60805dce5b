// Sides separationVector apart, side A placed as PeriodicTransform.hpp
// says (the domain box's face, or centred on the start positions).
#include "sph/boundaries/PeriodicTransform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

namespace
{

//- Position of side A along n (a scalar s: the plane n.x = s).
scalar sideAOffset
(
    const Dictionary& sphProperties,
    const std::vector<Vector3>& positions,
    const Vector3& n,
    scalar length,
    scalar l0
)
{
    if (const Dictionary* domain = sphProperties.findDict("domain"))
    {
        const Vector3 lo = domain->get<Vector3>("min");
        const Vector3 hi = domain->get<Vector3>("max");
        const scalar extent = std::abs(n.dot(hi - lo));
        if (std::abs(extent - length) <= 1e-9*length)
        {
            return std::min(n.dot(lo), n.dot(hi));
        }
    }

    scalar lo = std::numeric_limits<scalar>::max();
    scalar hi = -lo;
    for (const Vector3& x : positions)
    {
        const scalar s = n.dot(x);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    if (positions.empty())
    {
        lo = hi = 0;
    }
    const scalar half = 0.5*l0;
    return std::round((0.5*(lo + hi) - 0.5*length)/half)*half;
}


struct TranslationalPair final : PeriodicPair
{
    static constexpr const char* typeName = "translational";

    TranslationalPair(const std::string& pairName, const Dictionary& dict,
                      const Dictionary& sphProperties, const std::vector<Vector3>& positions,
                      scalar l0)
    {
        const Vector3 L = dict.get<Vector3>("separationVector");
        const scalar length = L.norm();
        if (!(length > 0))
        {
            dict.fail("separationVector", "the separation vector must not be zero");
        }
        const Vector3 n = L/length;
        const scalar a = sideAOffset(sphProperties, positions, n, length, l0);

        name = pairName;
        sideA.point = a*n;
        sideA.normal = n;
        sideB.point = a*n + L;
        sideB.normal = -n;
        forward = RigidTransform::translation(L);
        backward = forward.inverse();
    }
};

const PeriodicPair::Selection::Add<TranslationalPair> addTranslationalPair;

} // namespace

} // namespace sph
