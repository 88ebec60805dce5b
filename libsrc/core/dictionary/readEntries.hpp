/*---------------------------------------------------------------------------*\
Description
    Reading and checking the geometric entries that setup regions, inflow,
    sinks and periodic sides share, so every reader rejects the same
    nonsense with the same message (at the entry's file and line).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/primitives/types.hpp"

#include <string>
#include <utility>

namespace sph
{

class Dictionary;

//- A scalar entry that must be > 0.
scalar readPositive(const Dictionary& dict, const std::string& keyword);

//- A non-zero vector entry, normalised.
Vector3 readDirection(const Dictionary& dict, const std::string& keyword);

//- A two-value entry `(lo hi)` with lo < hi.
std::pair<scalar, scalar> readRange(const Dictionary& dict, const std::string& keyword);

//- The unit direction of angle 0 about the unit axis: the optional
//  `referenceDirection` made normal to the axis, by default the coordinate
//  direction least aligned with it. Fails when it is parallel to the axis.
Vector3 readReferenceDirection(const Dictionary& dict, const Vector3& axis);

//- An angular speed [rad/s] given as exactly one of `rpm` [1/min] and
//  `omega` [rad/s].
scalar readAngularSpeed(const Dictionary& dict);

} // namespace sph
