// Each wall particle keeps its set-up velocity and moves with it: fixed
// walls set up with U = 0, Couette plates with their speed.
#include "sph/boundaries/SolidMotion.hpp"

namespace sph
{

namespace
{

class OwnVelocityWalls final : public SolidMotion
{
public:
    static constexpr const char* typeName = "ownVelocity";

    explicit OwnVelocityWalls(const Dictionary&) {}

    void move(Vector3* x, Vector3* u, const std::uint32_t* idx, std::size_t n,
              scalar dt) const override
    {
        #pragma omp parallel for schedule(static)
        for (std::size_t s = 0; s < n; ++s)
        {
            const std::uint32_t i = idx[s];
            x[i] += u[i]*dt;
        }
    }

    void report(std::ostream& os) const override
    {
        os << "Walls: each with its own set-up velocity\n";
    }
};

const SolidMotion::Selection::Add<OwnVelocityWalls> addOwnVelocityWalls;

} // namespace

} // namespace sph
