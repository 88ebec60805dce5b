// A water column in a tank settles and stays at rest (quick version of
// tutorials/hydrostatic): a quasi-2D slab, periodic in depth.

#include "sph/solver/SphSolver.hpp"
#include "solverTestTools.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace sph;

TEST(Hydrostatic, columnSettlesWithFlatSurfaceAndNoPenetration)
{
    // 6 x 3 x 12 fluid particles in a tank with 3 wall layers (a full
    // kernel support), 3 layers deep and periodic in y.
    test::SolverDicts d;
    d.relaxation = 1;
    d.nu = 1e-2;                // damps the start-up waves within the run
    d.periodic = "depth { transformType translational; separationVector (0 0.03 0); }";
    const double l0 = d.l0;
    const double H = 12*l0;
    const double W = 6*l0;
    ParticleCloud cloud = test::columnInTank(d, W, H);

    SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                     d.gravity(), d.sphProperties());
    const double maxCo = 0.1;
    const double dt = solver.wantedDeltaT(maxCo);
    const double vRef = std::sqrt(9.81*H);

    const int nSteps = 2000;
    double worstError = 0;
    for (int s = 0; s < nSteps; ++s)
    {
        solver.step(dt);
        worstError = std::max(worstError, solver.statistics().maxDensityError);
    }

    double vMax = 0;
    double zMin = 1;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != ParticleKind::fluid) continue;
        const Vector3& x = cloud.positions[i];
        vMax = std::max(vMax, cloud.U[i].norm());
        zMin = std::min(zMin, x.z());
        EXPECT_GT(x.x(), 0) << "through the left wall";
        EXPECT_LT(x.x(), W) << "through the right wall";
    }
    // The surface height over each lattice column: the highest fluid
    // particle within l0 of the column's centre line (particles shift
    // sideways by a fraction of l0 as the lattice settles).
    double topLo = 1;
    double topHi = -1;
    for (int column = 0; column < 6; ++column)
    {
        const double xc = (column + 0.5)*l0;
        double top = -1;
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            if (cloud.kind[i] == ParticleKind::fluid && std::abs(cloud.positions[i].x() - xc) < l0)
            {
                top = std::max(top, cloud.positions[i].z());
            }
        }
        topLo = std::min(topLo, top);
        topHi = std::max(topHi, top);
    }

    std::cout << "hydrostatic after " << nSteps << " steps: max speed/sqrt(g H) = " << vMax/vRef
              << ", density error = " << solver.statistics().maxDensityError
              << " (worst " << worstError << "), surface range = " << (topHi - topLo)/l0
              << " l0, lowest fluid particle at " << zMin/l0 << " l0\n";
    EXPECT_LT(vMax, 0.01*vRef) << "max speed / sqrt(g H) = " << vMax/vRef;
    EXPECT_LT(solver.statistics().maxDensityError, 0.01);
    EXPECT_LT(worstError, 0.02) << "worst density error during the settling";
    EXPECT_LT(topHi - topLo, 0.5*l0) << "free surface from " << topLo/l0 << " to "
                                     << topHi/l0 << " l0";
    EXPECT_GT(zMin, 0.25*l0) << "the bottom layer stays off the wall";
}

// constant/g rampTime: gravity rises as (1 - cos(pi t/T))/2, from 0 with
// zero slope to full gravity at T, and stays full after.
TEST(Hydrostatic, gravityRampRisesSmoothlyFromZeroToFullGravity)
{
    const double T = 0.1;
    EXPECT_EQ(SphSolver::gravityRamp(0, T), 0);
    EXPECT_NEAR(SphSolver::gravityRamp(0.5*T, T), 0.5, 1e-15);
    EXPECT_NEAR(SphSolver::gravityRamp(1e-4*T, T), 0, 1e-7) << "zero slope at the start";
    EXPECT_EQ(SphSolver::gravityRamp(T, T), 1);
    EXPECT_EQ(SphSolver::gravityRamp(3*T, T), 1);
    EXPECT_EQ(SphSolver::gravityRamp(0, 0), 1) << "rampTime 0: no ramp";
    double last = -1;
    for (int i = 0; i <= 100; ++i)
    {
        const double s = SphSolver::gravityRamp(i*T/100, T);
        EXPECT_GT(s, last) << "rises monotonically";
        last = s;
    }
}

// A lone fluid particle (no neighbour: no correction, no viscosity) gains
// s(t) g dt in a step started at t, and full g dt without setTime.
TEST(Hydrostatic, loneParticleFallsWithTheRampedGravity)
{
    test::SolverDicts d;
    const Dictionary g = Dictionary::fromString("value (0 0 -9.81); rampTime 0.2;", "g");
    for (const double t : {-1.0, 0.0, 0.05, 0.1, 0.3})
    {
        ParticleCloud cloud;
        cloud.push_back(Vector3(0.5, 0.5, 0.5), Vector3::Zero(), d.rho0, ParticleKind::fluid);
        SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(), g,
                         d.sphProperties());
        EXPECT_EQ(solver.gravityRampTime(), 0.2);
        if (t >= 0) solver.setTime(t);
        const double dt = 1e-3;
        solver.step(dt);
        const double s = t >= 0 ? SphSolver::gravityRamp(t, 0.2) : 1;
        EXPECT_NEAR(cloud.U[0].z(), -9.81*s*dt, 1e-15) << "step from t = " << t;
        EXPECT_NEAR(cloud.positions[0].z(), 0.5 - 9.81*s*dt*dt, 1e-15);
    }
}
