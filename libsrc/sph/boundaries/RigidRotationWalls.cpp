// Walls turning about rotationAxis through rotationCentre at `rpm` or
// `omega` [rad/s]: each step rotates the positions by omega dt exactly and
// sets U = omega x (x - c), so the disk never drifts off its circle.
#include "sph/boundaries/SolidMotion.hpp"

#include "core/dictionary/readEntries.hpp"
#include "core/primitives/vectorText.hpp"

#include <Eigen/Geometry>

namespace sph
{

namespace
{

class RigidRotationWalls final : public SolidMotion
{
public:
    static constexpr const char* typeName = "rigidRotation";

    explicit RigidRotationWalls(const Dictionary& dict)
    {
        const Vector3 axis = readDirection(dict, "rotationAxis");
        centre_ = dict.getOrDefault<Vector3>("rotationCentre", Vector3::Zero());
        omega_ = readAngularSpeed(dict)*axis;
    }

    void start(const Vector3* x, Vector3* u, const std::uint32_t* idx,
               std::size_t n) const override
    {
        #pragma omp parallel for schedule(static)
        for (std::size_t s = 0; s < n; ++s)
        {
            const std::uint32_t i = idx[s];
            u[i] = omega_.cross(x[i] - centre_);
        }
    }

    void move(Vector3* x, Vector3* u, const std::uint32_t* idx, std::size_t n,
              scalar dt) const override
    {
        const scalar w = omega_.norm();
        const Eigen::Matrix<scalar, 3, 3> R =
            w > 0
          ? Eigen::AngleAxis<scalar>(w*dt, omega_/w).toRotationMatrix()
          : Eigen::Matrix<scalar, 3, 3>::Identity();
        #pragma omp parallel for schedule(static)
        for (std::size_t s = 0; s < n; ++s)
        {
            const std::uint32_t i = idx[s];
            x[i] = centre_ + R*(x[i] - centre_);
            u[i] = omega_.cross(x[i] - centre_);
        }
    }

    void report(std::ostream& os) const override
    {
        os << "Walls: rigid rotation at " << omega_.norm() << " rad/s about "
           << vectorText(omega_.normalized()) << " through " << vectorText(centre_) << "\n";
    }

private:
    Vector3 centre_ = Vector3::Zero();
    Vector3 omega_ = Vector3::Zero();
};

const SolidMotion::Selection::Add<RigidRotationWalls> addRigidRotationWalls;

} // namespace

} // namespace sph
