// u = value: a region moving as a whole.
#include "setup/velocity/InitialVelocity.hpp"

namespace sph
{

namespace
{

class UniformVelocity final : public InitialVelocity
{
public:
    static constexpr const char* typeName = "uniform";

    explicit UniformVelocity(const Dictionary& dict)
    :
        value_(dict.get<Vector3>("value"))
    {}

    Vector3 operator()(const Vector3&) const override { return value_; }

private:
    Vector3 value_;
};

const InitialVelocity::Selection::Add<UniformVelocity> addUniformVelocity;

} // namespace

} // namespace sph
