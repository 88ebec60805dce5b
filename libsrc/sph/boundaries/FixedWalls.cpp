// Walls at rest: velocity zero, positions never change.
#include "sph/boundaries/SolidMotion.hpp"

namespace sph
{

namespace
{

class FixedWalls final : public SolidMotion
{
public:
    static constexpr const char* typeName = "fixed";

    explicit FixedWalls(const Dictionary&) {}

    void start(const Vector3*, Vector3* u, const std::uint32_t* idx, std::size_t n) const override
    {
        #pragma omp parallel for schedule(static)
        for (std::size_t s = 0; s < n; ++s)
        {
            u[idx[s]].setZero();
        }
    }

    void move(Vector3* x, Vector3* u, const std::uint32_t* idx, std::size_t n,
              scalar) const override
    {
        start(x, u, idx, n);
    }

    void report(std::ostream& os) const override { os << "Walls: fixed\n"; }
};

const SolidMotion::Selection::Add<FixedWalls> addFixedWalls;

} // namespace

} // namespace sph
