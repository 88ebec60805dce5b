// The rotating disk's pieces: rotational periodicity in the solver (a
// ballistic drop, a rotating ring), the inflow buffer's flux and lattice,
// sinks, and the particle ledger.

#include "core/error/error.hpp"
#include "sph/boundaries/AnnularSectorInflow.hpp"
#include "sph/boundaries/Sink.hpp"
#include "sph/solver/SphSolver.hpp"
#include "solverTestTools.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

using namespace sph;

namespace
{

std::string sectorPair(double degrees)
{
    return "sides { transformType rotational; rotationAxis (0 0 1);"
           " rotationCentre (0 0 0); rotationAngle " + test::SolverDicts::num(degrees) + "; }";
}

double angleOf(const Vector3& x)
{
    return std::atan2(x.y(), x.x());
}

Matrix3 rotationZ(double angle)
{
    return Eigen::AngleAxis<double>(angle, Vector3::UnitZ()).toRotationMatrix();
}

//- particleSetup's polar lattice of an annular sector about z through the
//  origin (rings at (i + 1/2) l0, round(r theta/l0) per ring, layers at
//  (k + 1/2) l0), with spacing s; rigid rotation at omega.
void fillSector(ParticleCloud& cloud, double rMin, double rMax, double zMin, double zMax,
                double theta, double s, double omega, ParticleKind kind, double rho0)
{
    for (long k = std::lround(std::ceil(zMin/s - 0.5 - 1e-9));
         k <= std::lround(std::floor(zMax/s - 0.5 + 1e-9)); ++k)
    {
        for (long i = std::lround(std::ceil(rMin/s - 0.5 - 1e-9));
             i <= std::lround(std::floor(rMax/s - 0.5 + 1e-9)); ++i)
        {
            const double r = (i + 0.5)*s;
            const long n = std::max(1L, std::lround(r*theta/s));
            for (long j = 0; j < n; ++j)
            {
                const double a = (j + 0.5)*theta/double(n);
                const Vector3 x(r*std::cos(a), r*std::sin(a), (k + 0.5)*s);
                cloud.push_back(x, omega*Vector3::UnitZ().cross(x), rho0, kind);
            }
        }
    }
}

double angularMomentum(const ParticleCloud& cloud)
{
    double L = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] == ParticleKind::fluid) L += cloud.positions[i].cross(cloud.U[i]).z();
    }
    return L;
}

} // namespace


TEST(RotatingDisk, ballisticDropCrossingTheSidesFollowsTheInertialStraightLine)
{
    // One free particle (no gravity, no neighbours): in the inertial frame
    // it flies straight. Through a 20 degree periodic sector it crosses
    // the sides four times; folded back into the sector, the straight line
    // and its velocity must agree with the solver's particle to round-off.
    test::SolverDicts d;
    d.g = Vector3::Zero();
    d.periodic = sectorPair(20);
    const double theta = 20*pi/180;
    const Vector3 x0(0.3, 0.3*std::tan(5*pi/180), 0.02);
    const Vector3 u0(0, 3, 0.1);
    ParticleCloud cloud;
    cloud.push_back(x0, u0, d.rho0, ParticleKind::fluid);
    SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                     d.gravity(), d.sphProperties());

    const double dt = 3e-3;
    int crossings = 0;
    double worstX = 0, worstU = 0;
    for (int n = 1; n <= 367; ++n)
    {
        solver.step(dt);
        const Vector3 X = x0 + u0*(n*dt);
        crossings = std::max(crossings, int(std::floor(angleOf(X)/theta)));
        // The solver wraps at its neighbour-list rebuilds; compare the
        // particle with the image of the line in the sector it is in.
        const double k = std::round((angleOf(X) - angleOf(cloud.positions[0]))/theta);
        const Matrix3 image = rotationZ(-k*theta);
        worstX = std::max(worstX, (cloud.positions[0] - image*X).norm()/X.norm());
        worstU = std::max(worstU, (cloud.U[0] - image*u0).norm()/u0.norm());
    }
    EXPECT_GE(crossings, 4);
    const double a = angleOf(cloud.positions[0]);
    EXPECT_GE(a, -1e-3);
    EXPECT_LE(a, theta + 1e-3);
    EXPECT_LT(worstX, 1e-12);
    EXPECT_LT(worstU, 1e-12);
}


TEST(RotatingDisk, rotatingRingInASectorIsTheFullRingAndStaysUniform)
{
    // A ring of liquid in rigid rotation, laid 2 % closer than l0 so that
    // the corrections act, with the same number of particles on every
    // ring: the full ring is then symmetric under a turn by one angular
    // step, and so must be the periodic 30 degree sector of it. The sector
    // must (a) keep every ring uniform to round-off, seam included, and
    // (b) carry 1/12 of the full ring's angular momentum at all times.
    // The full ring's own angular momentum is not exactly constant: a
    // correction moves a particle by v_cr dt at the tangential velocity it
    // has, which changes r x v by dt v_cr x v (an O(dt) property of the
    // corrector's position update, not of the periodicity); it is printed.
    test::SolverDicts d;
    d.g = Vector3::Zero();
    d.nu = 1e-6;
    const double theta = pi/6;
    const double omega = 20;
    const double s = 0.98*d.l0;
    const int perSector = int(std::lround(0.23*theta/s));
    const auto fill = [&](ParticleCloud& cloud, int sectors)
    {
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < perSector*sectors; ++j)
                {
                    const double r = 0.2 + (i + 0.5)*s;
                    const double a = (j + 0.5)*theta/perSector;
                    const Vector3 x(r*std::cos(a), r*std::sin(a), (k + 0.5)*s);
                    cloud.push_back(x, omega*Vector3::UnitZ().cross(x), d.rho0,
                                    ParticleKind::fluid);
                }
    };
    ParticleCloud sector, full;
    fill(sector, 1);
    fill(full, 12);
    test::SolverDicts dFull = d;
    d.periodic = sectorPair(30);
    SphSolver periodic(sector, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                       d.gravity(), d.sphProperties());
    SphSolver ring(full, dFull.sphSchemes(), dFull.sphSolution(), dFull.transportProperties(),
                   dFull.gravity(), dFull.sphProperties());

    const double L0 = angularMomentum(full);
    const double dt = 0.2*d.l0/(omega*0.26);
    double worstL = 0, worstRing = 0, maxError = 0;
    for (int n = 0; n < 40; ++n)
    {
        periodic.step(dt);
        ring.step(dt);
        maxError = std::max(maxError, periodic.statistics().maxDensityError);
        worstL = std::max(worstL, std::abs(12*angularMomentum(sector) - angularMomentum(full))
                                  /std::abs(L0));
        // Density on each ring (set-up ring and layer by id).
        std::map<long, std::pair<double, double>> range;
        for (std::size_t p = 0; p < sector.size(); ++p)
        {
            const long cls = sector.origId[p]/perSector;
            auto it = range.emplace(cls, std::make_pair(sector.rho[p], sector.rho[p])).first;
            it->second.first = std::min(it->second.first, sector.rho[p]);
            it->second.second = std::max(it->second.second, sector.rho[p]);
        }
        for (const auto& [cls, lohi] : range)
        {
            worstRing = std::max(worstRing, (lohi.second - lohi.first)/d.rho0);
        }
    }
    const double drift = std::abs(angularMomentum(full) - L0)/std::abs(L0);
    std::cout << "max density error " << maxError << ", full ring's angular momentum drift "
              << drift << ", sector vs full ring " << worstL << ", spread on a ring "
              << worstRing << "\n";
    EXPECT_GT(maxError, 1e-3) << "the corrections had nothing to do";
    EXPECT_LT(worstL, 1e-10);
    EXPECT_LT(worstRing, 1e-10) << "density not uniform along a ring (seam)";
    EXPECT_LT(drift, 1e-3);
}


namespace
{

const char* const paperInflow =
    "particleSpacing 1e-4;"
    "inflow { type annularSector; centre (0 0 0); axis (0 0 1); radialRange (0.0306 0.031);"
    " angleRange (0 9); axialRange (0 0.0004); radialVelocity 1.0; rpm 2500; }"
    "sinks { edge { type beyondRadius; centre (0 0 0); axis (0 0 1); radius 0.031; } }"
    "periodic { sides { transformType rotational; rotationAxis (0 0 1);"
    " rotationCentre (0 0 0); rotationAngle 9; } }";

} // namespace


TEST(RotatingDisk, inflowCreatesTheSpecifiedFluxOnTheSetupLattice)
{
    // The paper's 2 pi/40 buffer at its resolution, driven alone (the
    // inflow particles' motion does not depend on the rest): created
    // particles per second against Q/l0^3, Q = 1 m/s x 31 mm x 9 deg x
    // 400 um, over 120 ring periods at a step that does not divide one.
    const Dictionary props = Dictionary::fromString(paperInflow, "sphProperties");
    const double l0 = 1e-4;
    const std::vector<Vector3> noPositions;
    const std::optional<PeriodicPair> sector = readRotationalPair(props);
    ASSERT_TRUE(sector);
    AnnularSectorInflow inflow(props.subDict("inflow"), {props, noPositions, l0, 998.2, 0, &*sector});
    Sinks sinks(props.subDict("sinks"));
    EXPECT_EQ(inflow.ringCount(), 48);
    EXPECT_EQ(inflow.layerCount(), 4);
    EXPECT_NEAR(inflow.innerRadius(), 0.03065, 1e-12);
    const double Q = 1.0*0.031*(9*pi/180)*0.0004;
    EXPECT_NEAR(inflow.volumeFlux(), Q, 1e-15);
    EXPECT_NEAR(inflow.creationRate()*l0*l0*l0/Q, 1, 1e-12);

    // The setup's buffer: 4 rings from 30.65 mm.
    ParticleCloud cloud;
    const double omega = 2500*2*pi/60;
    fillSector(cloud, 0.0306, 0.031, 0, 0.0004, 9*pi/180, l0, omega, ParticleKind::inflow, 998.2);
    const long initial = long(cloud.size());
    long created = 0, removed = 0;
    const double dt = 4.7e-6;
    const double T = 120*inflow.ringSpacing()/inflow.radialVelocity();
    std::vector<std::uint32_t> idx;
    double t = 0;
    for (; t < T; )
    {
        idx.clear();
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            if (cloud.kind[i] == ParticleKind::inflow) idx.push_back(std::uint32_t(i));
        }
        inflow.move(cloud.positions.data(), cloud.U.data(), idx.data(), idx.size(), dt);
        t += dt;
        ParticleChanges changes;
        inflow.changeParticles(cloud, t, changes);
        sinks.changeParticles(cloud, t, changes);
        created += long(changes.created);
        removed += long(changes.removed);
        // New rings lie inside the 9 degree periodic sector, however far the
        // disk has turned (they are appended, and sinks remove only fluid).
        for (std::size_t i = cloud.size() - changes.created; i < cloud.size(); ++i)
        {
            const double theta = std::atan2(cloud.positions[i].y(), cloud.positions[i].x());
            ASSERT_GE(theta, 0.0) << "t = " << t;
            ASSERT_LE(theta, 9*pi/180) << "t = " << t;
        }
        ASSERT_EQ(initial + created - removed, long(cloud.size()));
    }
    const double expected = Q*t/(l0*l0*l0);
    EXPECT_LT(std::abs(created/expected - 1), 0.01) << created << " created, Q t/l0^3 = " << expected;
    EXPECT_LE(std::abs(created - expected), 192.0) << "more than one ring off";
    EXPECT_GT(removed, 0);

    // The buffer now: rings exactly dr apart (no hole, no overlap), each
    // the setup's 48 x 4, the newest within a step of the inner radius,
    // velocities radial 1 m/s plus Omega r.
    std::map<long, int> rings;
    double rLo = 1, rHi = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != ParticleKind::inflow) continue;
        const Vector3& x = cloud.positions[i];
        const double r = x.head<2>().norm();
        rLo = std::min(rLo, r);
        rHi = std::max(rHi, r);
        const double k = (r - inflow.innerRadius())/inflow.ringSpacing();
        ASSERT_NEAR(k - std::floor(k + 0.5), (rLo - inflow.innerRadius())/inflow.ringSpacing()
                                             - std::floor((rLo - inflow.innerRadius())
                                                          /inflow.ringSpacing() + 0.5), 1e-6);
        ++rings[std::lround(k)];
        const Vector3 er(x.x()/r, x.y()/r, 0);
        const Vector3 expectedU = 1.0*er + omega*r*Vector3::UnitZ().cross(er);
        ASSERT_LT((cloud.U[i] - expectedU).norm(), 1e-9);
    }
    EXPECT_GE(rLo, inflow.innerRadius() - 1e-12);
    EXPECT_LT(rLo, inflow.innerRadius() + dt*1.0 + 1e-12);
    EXPECT_LE(rHi, inflow.outerRadius());
    for (const auto& [k, count] : rings)
    {
        EXPECT_EQ(count, 48*4) << "ring " << k;
    }
}


TEST(RotatingDisk, inflowRingsAreWrappedOnlyIntoAPeriodicSectorOfTheirOwnAngle)
{
    // At t = 1 ms the disk has turned by 15 degrees: a new ring lies in the
    // 9 degree sector only with periodic sides of that angle.
    const Dictionary props = Dictionary::fromString(paperInflow, "sphProperties");
    const std::vector<Vector3> noPositions;
    const double l0 = 1e-4;
    const std::optional<PeriodicPair> sector = readRotationalPair(props);
    ASSERT_TRUE(sector);
    PeriodicPair other = *sector;
    other.angle = 18*pi/180;
    const auto firstAngle = [&](const PeriodicPair* pair)
    {
        AnnularSectorInflow inflow(props.subDict("inflow"), {props, noPositions, l0, 998.2, 0, pair});
        ParticleCloud cloud;
        inflow.create(cloud, 1e-3);
        double lo = 10;
        for (const Vector3& x : cloud.positions) lo = std::min(lo, std::atan2(x.y(), x.x()));
        return lo*180/pi;
    };
    EXPECT_LT(firstAngle(&*sector), 9.0);
    EXPECT_GT(firstAngle(nullptr), 9.0);
    EXPECT_GT(firstAngle(&other), 9.0);
}


TEST(RotatingDisk, sinkRegionsRemoveOnlyFluidInside)
{
    const Dictionary props = Dictionary::fromString
    (
        "sinks { b { type box; min (0 0 0); max (1 1 1); }"
        " s { type cylinderShell; centre (0 0 0); axis (0 0 1); radialRange (2 3);"
        " axialRange (-1 1); }"
        " r { type beyondRadius; centre (0 0 0); axis (0 0 1); radius 10; } }",
        "sphProperties"
    );
    ParticleCloud cloud;
    cloud.push_back(Vector3(0.5, 0.5, 0.5), Vector3::Zero(), 1, ParticleKind::fluid);   // box
    cloud.push_back(Vector3(0.5, 0.5, 0.5), Vector3::Zero(), 1, ParticleKind::solid);   // kept
    cloud.push_back(Vector3(-2.5, 0, 0.5), Vector3::Zero(), 1, ParticleKind::fluid);    // shell
    cloud.push_back(Vector3(-2.5, 0, 1.5), Vector3::Zero(), 1, ParticleKind::fluid);    // kept
    cloud.push_back(Vector3(0, 11, 100), Vector3::Zero(), 1, ParticleKind::fluid);      // radius
    cloud.push_back(Vector3(0, 11, 100), Vector3::Zero(), 1, ParticleKind::inflow);     // kept
    cloud.push_back(Vector3(-1.5, 0, 0), Vector3::Zero(), 1, ParticleKind::fluid);      // kept
    ParticleChanges changes;
    Sinks(props.subDict("sinks")).changeParticles(cloud, 0, changes);
    EXPECT_EQ(changes.removed, 3u);
    ASSERT_EQ(cloud.size(), 4u);
    EXPECT_EQ(cloud.origId, (std::vector<label>{1, 3, 5, 6}));

    const Dictionary bad = Dictionary::fromString("sinks { x { type sphere; } }", "sphProperties");
    EXPECT_THROW(Sink::New("x", bad.subDict("sinks").subDict("x")), IOError);
}
