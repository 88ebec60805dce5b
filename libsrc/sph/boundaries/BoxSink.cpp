// Removes the fluid inside the box min..max.
#include "sph/boundaries/Sink.hpp"

namespace sph
{

namespace
{

class BoxSink final : public Sink
{
public:
    static constexpr const char* typeName = "box";

    BoxSink(const std::string& name, const Dictionary& dict)
    :
        Sink(name),
        min_(dict.get<Vector3>("min")),
        max_(dict.get<Vector3>("max"))
    {
        if (!(min_.array() < max_.array()).all())
        {
            dict.fail("max", "every component of max must exceed that of min");
        }
    }

    bool contains(const Vector3& x) const override
    {
        return (x.array() >= min_.array()).all() && (x.array() <= max_.array()).all();
    }

private:
    Vector3 min_;
    Vector3 max_;
};

const Sink::Selection::Add<BoxSink> addBoxSink;

} // namespace

} // namespace sph
