// Removes the fluid whose distance from the axis lies in radialRange and
// whose axial coordinate (from centre along axis) lies in axialRange.
#include "sph/boundaries/Sink.hpp"

#include "core/dictionary/readEntries.hpp"

#include <tuple>

namespace sph
{

namespace
{

class CylinderShellSink final : public Sink
{
public:
    static constexpr const char* typeName = "cylinderShell";

    CylinderShellSink(const std::string& name, const Dictionary& dict)
    :
        Sink(name),
        centre_(dict.get<Vector3>("centre")),
        axis_(readDirection(dict, "axis"))
    {
        std::tie(rMin_, rMax_) = readRange(dict, "radialRange");
        if (rMin_ < 0)
        {
            dict.fail("radialRange", "the inner radius must not be negative");
        }
        std::tie(zMin_, zMax_) = readRange(dict, "axialRange");
    }

    bool contains(const Vector3& x) const override
    {
        const Vector3 d = x - centre_;
        const scalar z = d.dot(axis_);
        const scalar r = (d - z*axis_).norm();
        return r >= rMin_ && r <= rMax_ && z >= zMin_ && z <= zMax_;
    }

private:
    Vector3 centre_;
    Vector3 axis_;
    scalar rMin_ = 0;
    scalar rMax_ = 0;
    scalar zMin_ = 0;
    scalar zMax_ = 0;
};

const Sink::Selection::Add<CylinderShellSink> addCylinderShellSink;

} // namespace

} // namespace sph
