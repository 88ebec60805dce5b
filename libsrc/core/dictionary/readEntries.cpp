#include "core/dictionary/readEntries.hpp"

#include "core/dictionary/Dictionary.hpp"

#include <sstream>
#include <vector>

namespace sph
{

scalar readPositive(const Dictionary& dict, const std::string& keyword)
{
    const scalar value = dict.get<double>(keyword);
    if (!(value > 0))
    {
        std::ostringstream msg;
        msg << "must be positive, got " << value;
        dict.fail(keyword, msg.str());
    }
    return value;
}

Vector3 readDirection(const Dictionary& dict, const std::string& keyword)
{
    const Vector3 v = dict.get<Vector3>(keyword);
    if (v.norm() == 0) dict.fail(keyword, "a direction must not be the zero vector");
    return v.normalized();
}

std::pair<scalar, scalar> readRange(const Dictionary& dict, const std::string& keyword)
{
    const std::vector<double> values = dict.get<std::vector<double>>(keyword);
    if (values.size() != 2)
    {
        dict.fail(keyword, "expected two values (min max), found "
                         + std::to_string(values.size()));
    }
    if (!(values[0] < values[1]))
    {
        std::ostringstream msg;
        msg << "min must be less than max, got (" << values[0] << " " << values[1] << ")";
        dict.fail(keyword, msg.str());
    }
    return {values[0], values[1]};
}

Vector3 readReferenceDirection(const Dictionary& dict, const Vector3& axis)
{
    Vector3 reference = Vector3::Zero();
    if (dict.found("referenceDirection"))
    {
        reference = readDirection(dict, "referenceDirection");
    }
    else
    {
        Eigen::Index least = 0;
        axis.cwiseAbs().minCoeff(&least);
        reference[least] = 1;
    }
    reference -= reference.dot(axis)*axis;
    if (reference.norm() < 1e-9)
    {
        dict.fail("referenceDirection", "must not be parallel to the axis");
    }
    return reference.normalized();
}


scalar readAngularSpeed(const Dictionary& dict)
{
    const bool hasRpm = dict.found("rpm");
    if (hasRpm == dict.found("omega"))
    {
        dict.fail(hasRpm ? "omega" : "rpm",
                  "give exactly one of 'rpm' [1/min] and 'omega' [rad/s]");
    }
    return hasRpm ? dict.get<double>("rpm")*2*pi/60 : dict.get<double>("omega");
}

} // namespace sph
