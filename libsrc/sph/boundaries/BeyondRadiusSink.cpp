// Removes the fluid farther than `radius` from the axis through centre.
#include "sph/boundaries/Sink.hpp"

#include "core/dictionary/readEntries.hpp"

namespace sph
{

namespace
{

class BeyondRadiusSink final : public Sink
{
public:
    static constexpr const char* typeName = "beyondRadius";

    BeyondRadiusSink(const std::string& name, const Dictionary& dict)
    :
        Sink(name),
        centre_(dict.get<Vector3>("centre")),
        axis_(readDirection(dict, "axis")),
        radius_(dict.get<double>("radius"))
    {
        if (!(radius_ > 0))
        {
            dict.fail("radius", "the radius must be > 0");
        }
    }

    bool contains(const Vector3& x) const override
    {
        const Vector3 d = x - centre_;
        return (d - d.dot(axis_)*axis_).norm() > radius_;
    }

private:
    Vector3 centre_;
    Vector3 axis_;
    scalar radius_;
};

const Sink::Selection::Add<BeyondRadiusSink> addBeyondRadiusSink;

} // namespace

} // namespace sph
