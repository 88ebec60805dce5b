// Surface tension by inter-particle attraction (SurfaceTension_Kanaya):
// momentum, cost when off, the dictionary checks, the pull at a surface,
// and two small runs: a cube of liquid rounding itself off, and a drop on
// a wall that wets it or does not.

#include "solverTestTools.hpp"
#include "testTools/errorOf.hpp"

#include "post/droplet/DropletShape.hpp"
#include "post/droplet/SessileDrop.hpp"
#include "sph/forces/ExplicitForces.hpp"
#include "sph/forces/SurfaceTension_Kanaya.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/solver/SphSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using sph::scalar;
using sph::Vector3;

const scalar l0 = 1e-4;
const scalar rho0 = 1000;
const scalar gammaWater = 0.0728;      // surface tension [N/m]

//- The solver dictionaries for water-like liquid of viscosity nu under
//  surface tension in zero gravity, at spacing l0.
sph::test::SolverDicts zeroGravityWater(scalar nu)
{
    sph::test::SolverDicts d;
    d.l0 = l0;
    d.rho0 = rho0;
    d.nu = nu;
    d.g = Vector3::Zero();
    d.sigma = gammaWater;
    return d;
}

sph::SurfaceTensionSettings tension(scalar wetting = 1)
{
    sph::SurfaceTensionSettings s;
    s.sigma = gammaWater;
    s.coefficient = 1.232;
    s.wetting = wetting;
    return s;
}

//- Accelerations of every point (all of them targets) with g = 0, nu = 0.
std::vector<Vector3> accelerations(const sph::ExplicitForces& forces, const sph::Kernel& kernel,
                                   const std::vector<Vector3>& x)
{
    std::vector<std::uint32_t> targets(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) targets[i] = std::uint32_t(i);
    sph::NeighbourList lists(0.1);
    lists.build(x.data(), x.size(), targets.data(), targets.size(), sph::kernelSupport(kernel));
    const std::vector<Vector3> u(x.size(), Vector3::Zero());
    std::vector<Vector3> acc(x.size());
    forces.accelerations(kernel, lists, x.size(), x.data(), u.data(), acc.data());
    return acc;
}

std::vector<Vector3> randomCloud(std::size_t n, scalar side, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<scalar> uniform(0, side);
    std::vector<Vector3> x(n);
    for (Vector3& p : x) p = Vector3(uniform(rng), uniform(rng), uniform(rng));
    return x;
}

//- |sum of acc| over sum of |acc|: 0 when every pair force is equal and opposite.
scalar momentumImbalance(const std::vector<Vector3>& acc)
{
    Vector3 sum = Vector3::Zero();
    scalar norms = 0;
    for (const Vector3& a : acc)
    {
        sum += a;
        norms += a.norm();
    }
    return sum.norm()/norms;
}

const sph::Kernel wendland(std::in_place_type<sph::WendlandC2>, 1.3*l0);

//- A block of 8^3 lattice particles, index (i*8 + j)*8 + k.
std::vector<Vector3> latticeBlock8()
{
    std::vector<Vector3> x;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            for (int k = 0; k < 8; ++k)
                x.push_back(l0*Vector3(i + 0.5, j + 0.5, k + 0.5));
    return x;
}

} // namespace


TEST(SurfaceTension, totalForceOnAnIsolatedRandomCloudIsZero)
{
    sph::ExplicitForces forces(Vector3::Zero(), 0, l0*l0*l0, wendland, l0, nullptr);
    forces.setSurfaceTension(tension(), rho0, l0, wendland);
    const std::vector<Vector3> x = randomCloud(400, 6*l0, 7);
    const std::vector<Vector3> acc = accelerations(forces, wendland, x);
    // Round-off of a sum of 400 terms of about equal size.
    EXPECT_LT(momentumImbalance(acc), 1e-14);
    // The cloud is pulled together: every particle feels something.
    EXPECT_GT(acc[0].norm(), 0);
}


TEST(SurfaceTension, fluidAndWallForcesSumToZeroWithPartialWetting)
{
    sph::ExplicitForces forces(Vector3::Zero(), 0, l0*l0*l0, wendland, l0, nullptr);
    forces.setSurfaceTension(tension(0.3), rho0, l0, wendland);
    ASSERT_TRUE(forces.needsAttractionWeights());
    std::vector<Vector3> x = randomCloud(300, 6*l0, 11);
    std::vector<scalar> w(x.size(), 1);
    // A wall slab under the cloud, on the lattice.
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            for (int k = 1; k <= 3; ++k)
            {
                x.push_back(l0*Vector3(i + 0.5, j + 0.5, -k + 0.5));
                w.push_back(sph::SurfaceTension_KanayaWetting::solidWeight(0.3));
            }
    forces.setAttractionWeights(w.data());
    const std::vector<Vector3> acc = accelerations(forces, wendland, x);
    EXPECT_LT(momentumImbalance(acc), 1e-14);

    // The fluid alone takes momentum from the wall: towards it, along -z.
    Vector3 fluid = Vector3::Zero();
    for (std::size_t i = 0; i < 300; ++i) fluid += acc[i];
    EXPECT_LT(fluid.z(), 0);
}


TEST(SurfaceTension, isNotInTheForceLoopWhenSigmaIsZero)
{
    sph::ExplicitForces forces(Vector3::Zero(), 1e-6, l0*l0*l0, wendland, l0, nullptr);
    sph::SurfaceTensionSettings off = tension();
    off.sigma = 0;
    forces.setSurfaceTension(off, rho0, l0, wendland);
    EXPECT_EQ(forces.enabledTerms(), (std::vector<std::string>{"gravity", "viscosity"}));

    forces.setSurfaceTension(tension(), rho0, l0, wendland);
    EXPECT_EQ(forces.enabledTerms(),
              (std::vector<std::string>{"gravity", "viscosity", "surfaceTension"}));
    forces.setSurfaceTension(tension(0.5), rho0, l0, wendland);
    EXPECT_EQ(forces.enabledTerms(),
              (std::vector<std::string>{"gravity", "viscosity", "surfaceTensionWetting"}));

    // The solver reads sigma: absent or 0, the term is not instantiated.
    sph::test::SolverDicts d;
    sph::ParticleCloud cloud = sph::test::damBreakCloud(d);
    {
        sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                              d.gravity(), d.sphProperties());
        EXPECT_EQ(solver.forces().enabledTerms(),
                  (std::vector<std::string>{"gravity", "viscosity"}));
    }
    d.sigma = gammaWater;
    sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                          d.gravity(), d.sphProperties());
    EXPECT_TRUE(solver.forces().surfaceTension());
}


TEST(SurfaceTension, refusesAKernelThatDoesNotReachTwoSpacings)
{
    sph::test::SolverDicts d;
    d.sigma = gammaWater;
    d.hRatio = 0.95;
    sph::ParticleCloud cloud = sph::test::damBreakCloud(d);
    const std::string msg = sph::test::errorOf([&]
    {
        sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                              d.gravity(), d.sphProperties());
    });
    EXPECT_NE(msg.find("hRatio"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2 l0"), std::string::npos) << msg;

    // sigma > 0 without a coefficient says where to get one.
    const sph::Dictionary transport = sph::Dictionary::fromString("rho0 1000; nu 1e-6; sigma 0.07;",
                                                                  "transportProperties");
    const std::string missing = sph::test::errorOf([&]
    {
        sph::SurfaceTensionSettings::read(transport, d.sphSchemes(), wendland, l0);
    });
    EXPECT_NE(missing.find("calibrateSurfaceTension"), std::string::npos) << missing;
}


TEST(SurfaceTension, cancelsInsideAndPullsInwardAtTheSurface)
{
    const std::vector<Vector3> x = latticeBlock8();
    sph::ExplicitForces forces(Vector3::Zero(), 0, l0*l0*l0, wendland, l0, nullptr);
    forces.setSurfaceTension(tension(), rho0, l0, wendland);
    const std::vector<Vector3> acc = accelerations(forces, wendland, x);
    const auto index = [](int i, int j, int k) { return std::size_t((i*8 + j)*8 + k); };
    const scalar scale = 1.232*gammaWater/(rho0*l0*l0);

    // Two or more spacings from every face the neighbourhood is full.
    EXPECT_LT(acc[index(3, 4, 3)].norm(), 1e-12*scale);
    // On the middle of the face x = 0 the pull is along +x, inward.
    const Vector3 face = acc[index(0, 3, 4)] + acc[index(0, 4, 3)];
    EXPECT_GT(face.x(), 0.5*scale);
    EXPECT_LT(std::abs(face.y()) + std::abs(face.z()), 1e-9*face.x());
}


TEST(SurfaceTension, surfaceAttractionWeighsTheSurfaceLayerOnly)
{
    const std::vector<Vector3> x = latticeBlock8();
    const auto index = [](int i, int j, int k) { return std::size_t((i*8 + j)*8 + k); };
    sph::ExplicitForces forces(Vector3::Zero(), 0, l0*l0*l0, wendland, l0, nullptr);
    sph::SurfaceTensionSettings s = tension();
    s.model = "surfaceAttraction";
    forces.setSurfaceTension(s, rho0, l0, wendland);
    ASSERT_TRUE(forces.needsSurfaceWeights());
    ASSERT_TRUE(forces.needsAttractionWeights());

    std::vector<std::uint32_t> targets(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) targets[i] = std::uint32_t(i);
    sph::NeighbourList lists(0.1);
    lists.build(x.data(), x.size(), targets.data(), targets.size(), sph::kernelSupport(wendland));
    std::vector<scalar> w(x.size(), -1);
    forces.surfaceWeights(wendland, lists, x.size(), x.data(), w.data());
    // Full support: the colour is flat, no surface; the face is surface.
    EXPECT_LT(w[index(3, 4, 3)], 1e-12);
    EXPECT_EQ(w[index(0, 3, 4)], 1);
    EXPECT_EQ(w[index(0, 0, 0)], 1);
    for (const scalar wi : w)
    {
        EXPECT_GE(wi, 0);
        EXPECT_LE(wi, 1);
    }

    // At h = l0 (the tutorials' setting) the support ends at 2 l0, where
    // the kernel vanishes: the second layer of a face sees a full
    // neighbourhood and does not pull; only the face does.
    {
        const sph::Kernel narrow(std::in_place_type<sph::WendlandC2>, l0);
        sph::ExplicitForces f1(Vector3::Zero(), 0, l0*l0*l0, narrow, l0, nullptr);
        f1.setSurfaceTension(s, rho0, l0, narrow);
        sph::NeighbourList l1(0.1);
        l1.build(x.data(), x.size(), targets.data(), targets.size(), sph::kernelSupport(narrow));
        std::vector<scalar> w1(x.size(), -1);
        f1.surfaceWeights(narrow, l1, x.size(), x.data(), w1.data());
        EXPECT_EQ(w1[index(0, 3, 4)], 1);
        EXPECT_LT(w1[index(1, 3, 4)], 1e-12);
        EXPECT_LT(w1[index(3, 4, 3)], 1e-12);
    }

    forces.setAttractionWeights(w.data());
    const std::vector<Vector3> u(x.size(), Vector3::Zero());
    std::vector<Vector3> acc(x.size());
    forces.accelerations(wendland, lists, x.size(), x.data(), u.data(), acc.data());
    EXPECT_LT(momentumImbalance(acc), 1e-14);
    const scalar scale = 1.232*gammaWater/(rho0*l0*l0);
    EXPECT_LT(acc[index(3, 4, 3)].norm(), 1e-12*scale);
    const Vector3 face = acc[index(0, 3, 4)] + acc[index(0, 4, 3)];
    EXPECT_GT(face.x(), 0.1*scale);
}


TEST(SurfaceTension, refusesAnUnknownModel)
{
    sph::test::SolverDicts d;
    d.sigma = gammaWater;
    d.hRatio = 1;
    d.surfaceTensionModel = "csf";
    sph::ParticleCloud cloud = sph::test::damBreakCloud(d);
    const std::string msg = sph::test::errorOf([&]
    {
        sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                              d.gravity(), d.sphProperties());
    });
    EXPECT_NE(msg.find("surfaceTensionModel"), std::string::npos) << msg;
    EXPECT_NE(msg.find("surfaceAttraction"), std::string::npos) << msg;
}


TEST(SurfaceTension, refusesAWettingFactorOutsideItsRange)
{
    sph::test::SolverDicts d;
    d.sigma = gammaWater;
    d.hRatio = 1;
    sph::ParticleCloud cloud = sph::test::damBreakCloud(d);
    for (const double w : {-0.5, 3.5})
    {
        d.wettingFactor = w;
        const std::string msg = sph::test::errorOf([&]
        {
            sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                                  d.gravity(), d.sphProperties());
        });
        EXPECT_NE(msg.find("wettingFactor"), std::string::npos) << msg;
        EXPECT_NE(msg.find("[0, 3]"), std::string::npos) << msg;
    }
    // Above 1 (a wall that attracts more than liquid) is accepted.
    d.wettingFactor = 2;
    EXPECT_EQ(sph::test::errorOf([&]
    {
        sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                              d.gravity(), d.sphProperties());
    }), "");
}


TEST(SurfaceTension, capillaryTimeStepLimitApplies)
{
    sph::test::SolverDicts d;
    d.l0 = l0;
    d.rho0 = rho0;
    d.g = Vector3::Zero();
    d.nu = 0;
    sph::ParticleCloud cloud;
    sph::test::fillBox(cloud, Vector3::Zero(), Vector3::Constant(4*l0), l0, rho0,
                       sph::ParticleKind::fluid);
    {
        sph::SphSolver still(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                             d.gravity(), d.sphProperties());
        EXPECT_TRUE(std::isinf(still.wantedDeltaT(0.2)));
    }
    d.sigma = gammaWater;
    const scalar brackbill = std::sqrt(rho0*l0*l0*l0/(2*sph::pi*gammaWater));
    for (const scalar factor : {0.1, 0.3})
    {
        d.sphSolutionExtra = "capillaryTimeStepFactor " + d.num(factor) + ";";
        const sph::Dictionary sphSolution = d.sphSolution();
        sph::SphSolver solver(cloud, d.sphSchemes(), sphSolution, d.transportProperties(),
                              d.gravity(), d.sphProperties());
        EXPECT_EQ(solver.capillaryTimeStepFactor(), factor);
        EXPECT_NEAR(solver.wantedDeltaT(0.2), factor*brackbill, 1e-12*brackbill);
        EXPECT_TRUE(sphSolution.unusedEntries().empty());
    }
    for (const char* bad : {"0", "1.5", "-0.2"})
    {
        d.sphSolutionExtra = std::string("capillaryTimeStepFactor ") + bad + ";";
        EXPECT_THROW(sph::SphSolver(cloud, d.sphSchemes(), d.sphSolution(),
                                    d.transportProperties(), d.gravity(), d.sphProperties()),
                     sph::Error) << bad;
    }
}


namespace
{

//- Mean density of the fluid particles within `radius` of the centroid.
scalar coreDensity(const sph::ParticleCloud& cloud, const Vector3& centre, scalar radius)
{
    scalar sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != sph::ParticleKind::fluid) continue;
        if ((cloud.positions[i] - centre).norm() < radius)
        {
            sum += cloud.rho[i];
            ++n;
        }
    }
    return sum/n;
}

void run(sph::SphSolver& solver, scalar endTime)
{
    for (scalar t = 0; t < endTime;)
    {
        const scalar dt = solver.wantedDeltaT(0.2);
        solver.step(dt);
        t += dt;
    }
}

} // namespace


namespace
{

//- 10^3 particles of water-like liquid, l0 = 0.1 mm, viscous enough
//  (nu = 1e-4 m^2/s, Ohnesorge number 0.4) to settle in a few capillary
//  times rho nu L/gamma = 1.4 ms rather than to ring (attraction:
//  sphericity 0.993 after 0.75 ms, 0.998 after 1.5 ms).
void cubePullsItselfIntoASphere(const std::string& model, scalar coefficient)
{
    sph::test::SolverDicts d = zeroGravityWater(1e-4);
    d.hRatio = 1;
    d.surfaceTensionModel = model;
    d.surfaceTensionCoefficient = coefficient;
    sph::ParticleCloud cloud;
    sph::test::fillBox(cloud, Vector3::Zero(), Vector3::Constant(10*l0), l0, rho0,
                       sph::ParticleKind::fluid);
    const std::size_t n = cloud.size();
    const scalar volume = scalar(n)*l0*l0*l0;
    const sph::DropletShape start = sph::dropletShape(cloud, l0);

    sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                          d.gravity(), d.sphProperties());
    run(solver, 1.5e-3);

    const sph::DropletShape end = sph::dropletShape(cloud, l0);
    // A cube's is 0.961 (0.966 for the 10^3 lattice block); a ball's is 1.
    EXPECT_LT(start.sphericity(volume), 0.97);
    EXPECT_GT(end.sphericity(volume), 0.985);
    // All three axes alike.
    const scalar spread = end.extent.maxCoeff() - end.extent.minCoeff();
    EXPECT_LT(spread, 1.5*l0);

    // Volume N m/rho of the core, where the support is full: within 1 %.
    const scalar Rv = std::cbrt(3*volume/(4*sph::pi));
    const scalar rhoCore = coreDensity(cloud, end.centroid, Rv - 2.6*l0);
    EXPECT_NEAR(rhoCore/rho0, 1, 0.01);
    EXPECT_EQ(cloud.size(), n);
}

} // namespace


TEST(SurfaceTension, cubeOfLiquidPullsItselfIntoASphereAtConstantVolume)
{
    cubePullsItselfIntoASphere("attraction", 1.232);
}


TEST(SurfaceTension, cubePullsItselfIntoASphereUnderSurfaceAttraction)
{
    // About the coefficient calibrated in tutorials/oscillatingDroplet.
    cubePullsItselfIntoASphere("surfaceAttraction", 1.55);
}


namespace
{

std::string describe(const sph::SessileDrop& d, scalar spacing = l0)
{
    std::ostringstream os;
    os << "height " << d.height/spacing << " l0, radius " << d.radius/spacing << " l0, "
       << 100*d.firstLayer << " % of the liquid in the first layer";
    return os.str();
}

//- The dictionaries of the drop on a wall: zero gravity, hRatio 1.
sph::test::SolverDicts wallDicts(scalar wetting, const std::string& model = "attraction",
                                 scalar coefficient = 1.232)
{
    sph::test::SolverDicts d = zeroGravityWater(1e-4);
    d.wettingFactor = wetting;
    d.hRatio = 1;
    d.surfaceTensionModel = model;
    d.surfaceTensionCoefficient = coefficient;
    return d;
}

sph::SessileDrop dropOnWall(const sph::test::SolverDicts& d, scalar endTime = 6e-3)
{
    const scalar l0 = d.l0;
    sph::ParticleCloud cloud;
    // A wall 3 layers thick (the kernel support) under a hemisphere of
    // radius 5 l0 resting on it, wide enough for a film of one layer.
    sph::test::fillBox(cloud, Vector3(-13*l0, -13*l0, -3*l0), Vector3(13*l0, 13*l0, 0), l0,
                       d.rho0, sph::ParticleKind::solid);
    const int r = 5;
    for (int i = -r; i < r; ++i)
        for (int j = -r; j < r; ++j)
            for (int k = 0; k < r; ++k)
            {
                const Vector3 x = l0*Vector3(i + 0.5, j + 0.5, k + 0.5);
                if (x.norm() < r*l0) cloud.push_back(x, Vector3::Zero(), d.rho0, sph::ParticleKind::fluid);
            }
    sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                          d.gravity(), d.sphProperties());
    run(solver, endTime);
    return sph::sessileDrop(cloud, l0, Vector3::Zero(), Vector3::UnitZ());
}

} // namespace


TEST(SurfaceTension, dropSpreadsOnAWettingWallAndLetsGoOfANonWettingOne)
{
    // Set up as a hemisphere: height = wetted radius = 5 l0 (contact
    // angle 90 degrees). With complete wetting (cos theta = 2 w - 1 = 1)
    // it spreads, flatter than the hemisphere and on a wider footprint.
    // The spreading is slow: height/radius is 0.91, 0.83, 0.80 after 3,
    // 6, 12 ms, not yet a film (see SurfaceTension_Kanaya.hpp). Without
    // attraction by the wall (cos theta = -1) the contact line retracts:
    // the drop balls up and lets go of the wall (no fluid particle within
    // l0 of it after 6 ms), pushed off by the wall's compression as it
    // rounds itself.
    const sph::SessileDrop wet = dropOnWall(wallDicts(1));
    const sph::SessileDrop dry = dropOnWall(wallDicts(0));
    EXPECT_LT(wet.height/wet.radius, 0.9) << describe(wet);
    EXPECT_GT(wet.radius, 5.5*l0) << describe(wet);
    EXPECT_LT(dry.radius, 2.5*l0) << describe(dry);
}


TEST(SurfaceTension, dropSpreadsIntoAFilmOnAWallThatAttractsMoreThanLiquid)
{
    // The tutorials' model: liquid pairs weighted by their surface
    // weights, the wall pulling all the liquid it reaches with its wetting
    // factor w. The lattice sum of the wall's pull gives Young-Dupre
    // cos theta = 2.05 w - 1: w = 1 (the paper's wall that acts as liquid)
    // is the marginal case, spreading coefficient 0.05 gamma, and its drop
    // stops on the lattice as a cap of 47 degrees. At w = 2 (spreading
    // coefficient 2.1 gamma) it becomes a film of one layer: 95 % of the
    // liquid in the first layer after 30 ms, 97-99 % after 40 ms (3 to 8
    // particles on top, depending on the pair force's rounding), all of it
    // after 50 ms, 1 and 2 threads alike (docs/surfaceTension.md, "Wetting").
    const sph::SessileDrop film = dropOnWall(wallDicts(2, "surfaceAttraction", 1.545), 50e-3);
    EXPECT_GT(film.firstLayer, 0.95) << describe(film);
    EXPECT_LT(film.height, 2*l0) << describe(film);
    // Spread out: 276 particles on a layer l0 thick cover a disc of
    // radius 9.4 l0 at l0^3 each.
    EXPECT_GT(film.radius, 9*l0) << describe(film);
}


TEST(SurfaceTension, dropStaysACapOnAPartlyWettingWallAndLetsGoOfANonWettingOne)
{
    // At w = 0.5 the hemisphere flattens to a cap and stays one: height/
    // radius 0.85, 0.81, 0.76, 0.76 after 10, 20, 30, 60 ms (74 degrees;
    // the continuum estimate of Young-Dupre gives 75, the lattice sum 88),
    // with a third of the liquid in the first layer.
    // With the wall's attraction off (contact angle 180 degrees) there is
    // no cap: the drop balls up and lets go of the wall (no fluid particle
    // within l0 of it after 6 ms), pushed off by the wall's compression as
    // it rounds itself.
    const sph::SessileDrop cap = dropOnWall(wallDicts(0.5, "surfaceAttraction", 1.545), 20e-3);
    const sph::SessileDrop dry = dropOnWall(wallDicts(0, "surfaceAttraction", 1.545));
    EXPECT_GT(cap.height/cap.radius, 0.6) << describe(cap);
    EXPECT_LT(cap.height/cap.radius, 0.9) << describe(cap);
    EXPECT_LT(cap.firstLayer, 0.5) << describe(cap);
    EXPECT_LT(dry.radius, 2.5*l0) << describe(dry);
}


TEST(SurfaceTension, nonWettingDropStaysACapUnderGravity)
{
    // The hemisphere of 5 l0 with the wall's attraction off, now at
    // l0 = 0.3 mm under gravity (Bond number rho g R^2/gamma = 0.2 on the
    // drop's volume-equivalent radius, 4.0 l0). It balls up and hops off
    // the wall as in zero gravity (no contact at 10 and 20 ms), lands
    // again, and sits on it as a non-wetting cap: height 6.9 l0 on a
    // footprint of radius 1.7-1.8 l0 (151-152 degrees) at 100 and 150 ms,
    // 2 % of the liquid in the first layer, 1 and 2 threads alike. A
    // wetting wall (w = 1) spreads the same drop to 38 degrees by 100 ms.
    const scalar spacing = 3e-4;
    sph::test::SolverDicts d = wallDicts(0, "surfaceAttraction", 1.545);
    d.l0 = spacing;
    d.g = Vector3(0, 0, -9.81);
    const sph::SessileDrop cap = dropOnWall(d, 0.1);
    EXPECT_GT(cap.firstLayer, 0) << "the drop is not on the wall: " << describe(cap, spacing);
    EXPECT_GT(cap.contactAngle(), 2*M_PI/3) << describe(cap, spacing);
    EXPECT_GT(cap.height, 6*spacing) << describe(cap, spacing);
    d.wettingFactor = 1;
    const sph::SessileDrop wet = dropOnWall(d, 0.1);
    std::cout << "non-wetting: " << describe(cap, spacing) << ", " << cap.contactAngle()*180/M_PI
              << " degrees; wetting: " << describe(wet, spacing) << ", "
              << wet.contactAngle()*180/M_PI << " degrees\n";
    EXPECT_LT(wet.contactAngle(), M_PI/2) << describe(wet, spacing);
}


namespace
{

//- Mean distance of each fluid particle to its nearest fluid neighbour, in
//  l0 (brute force: the test clouds are small).
scalar meanNearestNeighbour(const sph::ParticleCloud& cloud)
{
    scalar sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != sph::ParticleKind::fluid) continue;
        scalar best = std::numeric_limits<scalar>::max();
        for (std::size_t j = 0; j < cloud.size(); ++j)
        {
            if (j != i && cloud.kind[j] == sph::ParticleKind::fluid)
            {
                best = std::min(best, (cloud.positions[i] - cloud.positions[j]).norm());
            }
        }
        sum += best;
        ++n;
    }
    return sum/scalar(n)/l0;
}

//- A water cube (8^3, h = 1.3 l0) under surface tension for 1.5 ms:
//  mean nearest-neighbour distance and largest extent, in l0.
std::pair<scalar, scalar> cubeAfterAttraction(const std::string& sphSolutionExtra)
{
    sph::test::SolverDicts d = zeroGravityWater(1e-6);
    d.sphSolutionExtra = sphSolutionExtra;
    sph::ParticleCloud cloud;
    sph::test::fillBox(cloud, Vector3::Zero(), Vector3::Constant(8*l0), l0, rho0,
                       sph::ParticleKind::fluid);
    sph::SphSolver solver(cloud, d.sphSchemes(), d.sphSolution(), d.transportProperties(),
                          d.gravity(), d.sphProperties());
    run(solver, 1.5e-3);
    return {meanNearestNeighbour(cloud), sph::dropletShape(cloud, l0).extent.maxCoeff()/l0};
}

} // namespace


TEST(SurfaceTension, tensileCorrectionKeepsAttractedLiquidFromPairingUp)
{
    // At h = 1.3 l0 the summation density barely sees two particles pair
    // up, and the attraction pulls them together: the cube turns into a
    // gas of pairs (measured: mean nearest-neighbour distance 0.51 l0, the
    // cube spread over 29 l0). The tensileCorrection's short-range
    // repulsion, at its default strength, keeps the liquid's spacing near
    // l0 (0.88 l0) and the cube compact (8.8 l0).
    const auto [pairedSpacing, pairedExtent] = cubeAfterAttraction("");
    const auto [spacing, extent] =
        cubeAfterAttraction("tensileCorrection { strength 0.1; distance 0.2; }");
    EXPECT_LT(pairedSpacing, 0.75);
    EXPECT_GT(spacing, 0.85);
    EXPECT_LT(extent, 10.);
}
