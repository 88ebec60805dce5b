#pragma once

#include "core/primitives/types.hpp"

#include <sstream>
#include <string>

namespace sph
{

//- "(x y z)", as in a dictionary.
inline std::string vectorText(const Vector3& v)
{
    std::ostringstream os;
    os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
    return os.str();
}

} // namespace sph
