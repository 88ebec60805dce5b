// Periodic boundaries by transform: ghosts, wrapping, conservation.

#include "core/error/error.hpp"
#include "sph/boundaries/PeriodicHalo.hpp"
#include "sph/boundaries/PeriodicTransform.hpp"
#include "sph/pressure/DensityCorrector.hpp"
#include "sph/solver/SphSolver.hpp"
#include "solverTestTools.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace sph;

namespace
{

const char* const boxPairs =
    "x { transformType translational; separationVector (0.06 0 0); }"
    "y { transformType translational; separationVector (0 0.06 0); }"
    "z { transformType translational; separationVector (0 0 0.06); }";

} // namespace


TEST(Periodic, ghostsGiveEveryParticleAFullSupport)
{
    // A 6^3 lattice periodic in x, y and z is an infinite lattice: every
    // particle, including those at the sides, edges and corners, has the
    // density of the full lattice.
    test::SolverDicts d;
    d.g = Vector3::Zero();
    d.periodic = boxPairs;
    d.nCorrectors = 1;
    ParticleCloud cloud;
    test::fillBox(cloud, Vector3::Zero(), Vector3::Constant(6*d.l0), d.l0, d.rho0,
                  ParticleKind::fluid);
    SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                     d.gravity(), d.sphProperties());
    solver.step(1e-12);
    EXPECT_GT(solver.nGhosts(), cloud.size());

    const double full = solver.corrector().mass()*latticeKernelSum(solver.kernel(), d.l0);
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        ASSERT_NEAR(cloud.rho[i], full, 1e-10*full) << "particle " << i << " at "
            << cloud.positions[i].transpose();
    }
}


TEST(Periodic, boxKeepsEveryParticleAndItsMomentum)
{
    // A fully periodic box of jittered fluid drifting diagonally: particles
    // leave through every side and re-enter through the opposite one.
    test::SolverDicts d;
    d.g = Vector3::Zero();
    d.periodic = boxPairs;
    d.freeSurface = "full";
    ParticleCloud cloud;
    const Vector3 drift(0.5, 0.3, -0.2);
    test::fillBox(cloud, Vector3::Zero(), Vector3::Constant(6*d.l0), d.l0, d.rho0,
                  ParticleKind::fluid, drift);
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        // Deterministic disturbances: corrections and viscosity act.
        const double s = std::sin(double(7*i));
        cloud.positions[i] += 0.05*d.l0*Vector3(s, std::cos(double(3*i)), s*s - 0.5);
        cloud.U[i] += 0.05*Vector3(std::cos(double(5*i)), s, -s);
    }
    Vector3 p0 = Vector3::Zero();
    for (const Vector3& u : cloud.U) p0 += u;
    const std::size_t n = cloud.size();

    SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                     d.gravity(), d.sphProperties());
    const double dt = 2e-3;
    const int nSteps = 100;         // drift: 1.7 box lengths in x
    for (int s = 0; s < nSteps; ++s) solver.step(dt);
    solver.prepareWrite();

    ASSERT_EQ(cloud.size(), n);
    std::set<label> ids(cloud.origId.begin(), cloud.origId.end());
    EXPECT_EQ(ids.size(), n);
    EXPECT_EQ(*ids.begin(), 0);
    EXPECT_EQ(*ids.rbegin(), label(n - 1));

    Vector3 p = Vector3::Zero();
    for (std::size_t i = 0; i < n; ++i)
    {
        p += cloud.U[i];
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_GE(cloud.positions[i][c], 0);
            EXPECT_LT(cloud.positions[i][c], 6*d.l0);
        }
    }
    EXPECT_LT((p - p0).norm(), 1e-11*double(n)) << "momentum " << p.transpose()
        << " was " << p0.transpose();
    EXPECT_GT(solver.nRebuilds(), 5u);
}


TEST(Periodic, wrapTransformsPositionAndVelocity)
{
    PeriodicPair pair;
    pair.name = "x";
    pair.sideA.point = Vector3::Zero();
    pair.sideA.normal = Vector3::UnitX();
    pair.sideB.point = Vector3(1, 0, 0);
    pair.sideB.normal = -Vector3::UnitX();
    pair.forward = RigidTransform::translation(Vector3(1, 0, 0));
    pair.backward = pair.forward.inverse();
    const PeriodicHalo halo({pair}, 0.3);

    std::vector<Vector3> x {Vector3(-0.1, 0.2, 0.3), Vector3(1.05, 0, 0), Vector3(0.5, 0, 0)};
    std::vector<Vector3> u {Vector3(-1, 2, 3), Vector3(4, 5, 6), Vector3(7, 8, 9)};
    EXPECT_EQ(halo.wrap(x.data(), u.data(), x.size()), 2u);
    EXPECT_NEAR(x[0].x(), 0.9, 1e-15);
    EXPECT_NEAR(x[1].x(), 0.05, 1e-15);
    EXPECT_EQ(u[0], Vector3(-1, 2, 3));

    PeriodicHalo ghosts({pair}, 0.3);
    ghosts.build(x.data(), x.size());
    // 0.9 is within 0.3 of side B, 0.05 of side A, 0.5 of neither.
    ASSERT_EQ(ghosts.nGhosts(), 2u);
    std::vector<Vector3> all(x);
    all.resize(x.size() + ghosts.nGhosts());
    ghosts.refreshVectors(all.data(), x.size(), true);
    EXPECT_NEAR(all[3].x(), -0.1, 1e-15);
    EXPECT_NEAR(all[4].x(), 1.05, 1e-15);
}


TEST(Periodic, rotationalPairsItCannotHandleAreRefusedWithTheirLocation)
{
    // A half-plane sector or wider, and a rotational pair with another pair.
    const char* const bad[] =
    {
        "particleSpacing 1e-4;\n"
        "periodic { sides { transformType rotational; rotationAxis (0 0 1);\n"
        " rotationCentre (0 0 0); rotationAngle 180; } }\n",
        "particleSpacing 1e-4;\n"
        "periodic { sides { transformType rotational; rotationAxis (0 0 1);\n"
        " rotationCentre (0 0 0); rotationAngle 9; }\n"
        " z { transformType translational; separationVector (0 0 1); } }\n"
    };
    const char* const keyword[] = {"rotationAngle", "transformType"};
    for (int k = 0; k < 2; ++k)
    {
        const Dictionary props = Dictionary::fromString(bad[k], "sphProperties");
        try
        {
            readPeriodicPairs(props, {}, 1e-4);
            ADD_FAILURE() << "accepted: " << bad[k];
        }
        catch (const IOError& e)
        {
            EXPECT_EQ(e.keyword(), keyword[k]);
            EXPECT_EQ(e.where().line, k == 0 ? 3 : 2) << e.what();
        }
    }
}


TEST(Periodic, rotationalPairRefusesParticlesNearTheAxis)
{
    // Near the axis the sector is narrower than the search radius: a
    // particle there would need ghosts of ghosts.
    const Dictionary props = Dictionary::fromString
    (
        "particleSpacing 0.01;\n"
        "periodic { sides { transformType rotational; rotationAxis (0 0 1);\n"
        " rotationCentre (0 0 0); rotationAngle 30; } }\n",
        "sphProperties"
    );
    const PeriodicHalo halo(readPeriodicPairs(props, {}, 0.01), 0.03);
    EXPECT_NEAR(halo.minRadius(), 0.06, 1e-15);
    std::vector<Vector3> x {Vector3(0.2, 0.01, 0), Vector3(0.059, 0.001, 0)};
    try
    {
        PeriodicHalo h(halo);
        h.build(x.data(), x.size());
        FAIL() << "a particle 0.059 from the axis was accepted";
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), "rotationAngle");
        EXPECT_EQ(e.where().line, 3);
    }
    x.pop_back();
    PeriodicHalo h(halo);
    EXPECT_NO_THROW(h.build(x.data(), x.size()));
}


TEST(Periodic, rotatesPositionAndVelocityAcrossTheSides)
{
    const Dictionary props = Dictionary::fromString
    (
        "particleSpacing 0.01; periodic { sides { transformType rotational;"
        " rotationAxis (0 0 1); rotationCentre (0.1 0 0); rotationAngle 30; } }",
        "sphProperties"
    );
    PeriodicHalo halo(readPeriodicPairs(props, {}, 0.01), 0.04);
    const Vector3 c(0.1, 0, 0);
    const auto at = [&c](double r, double deg, double z)
    {
        return Vector3(c.x() + r*std::cos(deg*pi/180), r*std::sin(deg*pi/180), z);
    };
    // Beyond side A (angle -2), beyond side B (angle 31), inside (15).
    std::vector<Vector3> x {at(1, -2, 0.1), at(1, 31, 0.2), at(1, 15, 0)};
    std::vector<Vector3> u {Vector3(1, 0, 3), Vector3(0, 1, 0), Vector3(1, 1, 1)};
    EXPECT_EQ(halo.wrap(x.data(), u.data(), x.size()), 2u);
    EXPECT_LT((x[0] - at(1, 28, 0.1)).norm(), 1e-14);
    EXPECT_LT((x[1] - at(1, 1, 0.2)).norm(), 1e-14);
    EXPECT_LT((u[0] - Vector3(std::cos(pi/6), std::sin(pi/6), 3)).norm(), 1e-14);
    EXPECT_LT((u[1] - Vector3(std::sin(pi/6), std::cos(pi/6), 0)).norm(), 1e-14);

    // Ghosts: angle 28 (within 0.04 of side B) is copied to -2, angle 1 to
    // 31; their velocities are rotated, not translated.
    halo.build(x.data(), x.size());
    ASSERT_EQ(halo.nGhosts(), 2u);
    std::vector<Vector3> all(x), vel(u);
    all.resize(5);
    vel.resize(5);
    halo.refreshVectors(all.data(), 3, true);
    halo.refreshVectors(vel.data(), 3, false);
    for (std::size_t g = 0; g < 2; ++g)
    {
        const std::uint32_t s = halo.sources()[g];
        const bool fromB = s == 0;
        EXPECT_LT((all[3 + g] - (fromB ? at(1, -2, 0.1) : at(1, 31, 0.2))).norm(), 1e-14);
        EXPECT_NEAR(vel[3 + g].norm(), u[s].norm(), 1e-14);
        EXPECT_NEAR(vel[3 + g].z(), u[s].z(), 1e-15);
        // The angle between the velocities is the sector angle.
        const double cosA = vel[3 + g].head<2>().normalized().dot(u[s].head<2>().normalized());
        EXPECT_NEAR(cosA, std::cos(pi/6), 1e-12);
    }
}
