#include "sph/boundaries/PeriodicTransform.hpp"

#include "core/dictionary/readEntries.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

RigidTransform RigidTransform::translation(const Vector3& separation)
{
    RigidTransform T;
    T.t = separation;
    return T;
}

RigidTransform RigidTransform::rotation(const Vector3& axis, const Vector3& centre, scalar angle)
{
    RigidTransform T;
    T.R = Eigen::AngleAxis<scalar>(angle, axis).toRotationMatrix();
    T.t = centre - T.R*centre;
    return T;
}

std::vector<PeriodicPair> readPeriodicPairs
(
    const Dictionary& sphProperties,
    const std::vector<Vector3>& positions,
    scalar l0
)
{
    std::vector<PeriodicPair> pairs;
    const Dictionary* periodic = sphProperties.findDict("periodic");
    if (!periodic)
    {
        return pairs;
    }

    for (const std::string& name : periodic->keys())
    {
        if (!periodic->isDict(name))
        {
            periodic->fail(name, "expected a sub-dictionary { transformType ...; }, types: "
                                 + PeriodicPair::Selection::wordList());
        }
        const Dictionary& dict = periodic->subDict(name);
        pairs.push_back(*PeriodicPair::Selection::New
        (
            dict, {"transformType", "periodic transform", ""},
            name, dict, sphProperties, positions, l0
        ));
        // Ghosts of ghosts across a rotational pair and another would need
        // transforms that do not commute.
        if (pairs.back().rotational && periodic->keys().size() != 1)
        {
            dict.fail("transformType", "a rotational pair must be the only periodic pair;"
                                       " combinations with other pairs are not supported");
        }
    }
    return pairs;
}


std::optional<PeriodicPair> readRotationalPair(const Dictionary& sphProperties)
{
    // Translational pairs are placed from the positions; here they are
    // read only to be checked, so any placement serves.
    for (const PeriodicPair& pair : readPeriodicPairs(sphProperties, {}, 1))
    {
        if (pair.rotational) return pair;
    }
    return std::nullopt;
}

} // namespace sph
