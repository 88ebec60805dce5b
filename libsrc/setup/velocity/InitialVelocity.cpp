#include "setup/velocity/InitialVelocity.hpp"

namespace sph
{

namespace
{

class Zero final : public InitialVelocity
{
public:
    Vector3 operator()(const Vector3&) const override { return Vector3::Zero(); }
};

} // namespace

std::unique_ptr<InitialVelocity> InitialVelocity::New(const Dictionary& dict)
{
    return Selection::New(dict, {"type", "initial velocity", ""}, dict);
}

std::unique_ptr<InitialVelocity> InitialVelocity::zero()
{
    return std::make_unique<Zero>();
}

} // namespace sph
