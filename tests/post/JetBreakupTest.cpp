// The pieces of jetBreakup: the radius profile's mode amplitude of a
// synthetic perturbed cylinder, drops counted once across the periodic
// ends, an unbroken jet told from a drop, Rayleigh's dispersion relation
// and the growth-rate fit; and the utility on a synthetic case: its table
// and the exit status of -check.

#include "core/fields/ParticleCloud.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "core/time/TimeName.hpp"
#include "post/jet/JetBreakup.hpp"
#include "testTools/TemporaryDirectory.hpp"
#include "testTools/runApplication.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <cmath>
#include <vector>

using namespace sph;

namespace
{

// Lattice spacing 1, the jet along x from 0 to L.
JetBreakupSettings settings(scalar L)
{
    JetBreakupSettings s;
    s.l0 = 1;
    s.length = L;
    s.axis = Vector3::UnitX();
    s.sideA = Vector3::Zero();
    return s;
}

// Cubic lattice points (i + 1/2, j + 1/2, k + 1/2) within r(x) of the x axis,
// x shifted by `shift` (periodic in L).
template<class Radius>
std::vector<Vector3> body(scalar L, scalar rMax, Radius r, scalar shift = 0)
{
    std::vector<Vector3> p;
    const int n = int(std::ceil(rMax));
    for (int i = 0; i < int(L); ++i)
    for (int j = -n; j < n; ++j)
    for (int k = -n; k < n; ++k)
    {
        const Vector3 x(i + 0.5, j + 0.5, k + 0.5);
        if (x.y()*x.y() + x.z()*x.z() <= std::pow(r(x.x()), 2))
        {
            p.emplace_back(std::fmod(x.x() + shift, L), x.y(), x.z());
        }
    }
    return p;
}

} // namespace

TEST(JetBreakup, modeAmplitudeOfAnExactProfileIsItsEpsilon)
{
    const int n = 120;
    std::vector<scalar> r(n);
    for (int j = 0; j < n; ++j) r[j] = 5*(1 + 0.07*std::cos(2*pi*3*(j + 0.5)/n + 0.4));
    EXPECT_NEAR(modeAmplitude(r, 3), 0.07, 1e-12);
    EXPECT_NEAR(modeAmplitude(r, 4), 0, 1e-12);
    EXPECT_EQ(modeAmplitude(std::vector<scalar>(n, 0), 3), 0);
}

TEST(JetBreakup, syntheticCylinderGivesItsModeAmplitudeAndRadius)
{
    // R = 8, three waves of 10 % on L = 120: the lattice's steps blur the
    // profile, the mode stands out within a tenth of itself.
    const scalar L = 120, R = 8, eps = 0.1;
    const auto r = [&](scalar x) { return R*(1 + eps*std::cos(2*pi*3*x/L)); };
    JetBreakupSettings s = settings(L);
    s.waves = 3;
    JetBreakupAnalyser jet(s);
    const JetState& st = jet.analyse(body(L, R*(1 + eps), r, 0.3));
    EXPECT_NEAR(st.amplitude, eps, 0.1*eps);
    EXPECT_NEAR(st.meanRadius, R*std::sqrt(1 + eps*eps/2), 0.02*R);
    EXPECT_NEAR(st.neckMin, R*(1 - eps), 0.05*R);
    EXPECT_NEAR(st.neckMax, R*(1 + eps), 0.05*R);
    EXPECT_TRUE(st.intact);
    EXPECT_EQ(st.drops, 0u);
    EXPECT_EQ(st.structures, 1u);

    // The unperturbed cylinder has no such mode.
    JetBreakupAnalyser plain(s);
    EXPECT_LT(plain.analyse(body(L, R, [&](scalar) { return R; })).amplitude, 0.01);
}

TEST(JetBreakup, chainOfSpheresAcrossThePeriodicEndGivesOneDropEach)
{
    // m spheres of radius 4 at x = (i + 1/2) L/m, the chain shifted so that
    // one sphere straddles x = 0 = L.
    const scalar L = 60;
    for (int m : {1, 2, 3, 5})
    {
        const auto r = [&](scalar x)
        {
            const scalar spacing = L/m;
            const scalar d = std::fmod(x, spacing) - 0.5*spacing;
            return std::sqrt(std::max<scalar>(0, 16 - d*d));
        };
        JetBreakupAnalyser jet(settings(L));
        const JetState& st = jet.analyse(body(L, 4, r, 0.5*L/m));
        EXPECT_EQ(st.drops, std::size_t(m)) << m << " spheres";
        EXPECT_FALSE(st.intact) << m;
        EXPECT_EQ(st.dropParticles.size(), std::size_t(m));
        EXPECT_EQ(st.neckMin, 0) << m;
    }
}

TEST(JetBreakup, aSmallDropBetweenTwoMainOnesIsASatellite)
{
    // Spheres of radius 5 at x = 15 and 45 and of radius 2 at x = 30 in
    // L = 60: the fastest mode's wavelength holds about 380 particles, so
    // the small sphere (33 particles, under a quarter of that) is a
    // satellite and the two others (about 520 each) are main drops.
    const scalar L = 60;
    const auto r = [](scalar x)
    {
        const scalar dBig = std::min(std::abs(x - 15), std::abs(x - 45));
        const scalar dSmall = std::abs(x - 30);
        return std::max(std::sqrt(std::max<scalar>(0, 25 - dBig*dBig)),
                        std::sqrt(std::max<scalar>(0, 4 - dSmall*dSmall)));
    };
    JetBreakupAnalyser jet(settings(L));
    const JetState& st = jet.analyse(body(L, 5, r));
    ASSERT_EQ(st.drops, 3u);
    EXPECT_EQ(st.satellites, 1u);
    EXPECT_EQ(st.mainDrops(), 2u);
    EXPECT_LT(st.dropParticles.back(), 40u);
    EXPECT_GE(st.dropParticles.back(), 20u);
}


TEST(JetBreakup, pinchedJetIsOneDropAndStrayParticlesAreNotCounted)
{
    // Cut once (slices 20 to 22 empty): one finite piece, whatever side of
    // the periodic end it lies on. A lone particle is stray.
    const scalar L = 60;
    const auto r = [](scalar x) { return x > 20 && x < 23 ? 0.0 : 4.0; };
    for (scalar shift : {0.0, 30.0, 50.0})
    {
        std::vector<Vector3> p = body(L, 4, r, shift);
        p.emplace_back(std::fmod(21.5 + shift, L), 0, 0);
        JetBreakupAnalyser jet(settings(L));
        const JetState& st = jet.analyse(p);
        EXPECT_EQ(st.drops, 1u) << shift;
        EXPECT_EQ(st.structures, 1u) << shift;
        EXPECT_FALSE(st.intact) << shift;
    }
}

TEST(JetBreakup, rayleighGrowthRateIsFastestAtKR0697)
{
    const scalar sigma = 0.0728, rho = 998.2, R = 5e-4;
    const scalar scale = std::sqrt(sigma/(rho*R*R*R));
    EXPECT_NEAR(rayleighGrowthRate(sigma, rho, R, 0.697)/scale, 0.3433, 5e-4);
    EXPECT_LT(rayleighGrowthRate(sigma, rho, R, 0.65), rayleighGrowthRate(sigma, rho, R, 0.697));
    EXPECT_LT(rayleighGrowthRate(sigma, rho, R, 0.75), rayleighGrowthRate(sigma, rho, R, 0.697));
    EXPECT_EQ(rayleighGrowthRate(sigma, rho, R, 1.0), 0);
    EXPECT_EQ(rayleighGrowthRate(sigma, rho, R, 1.3), 0);
}

TEST(JetBreakup, growthFitReadsTheRateOfTheFirstRunInsideTheRange)
{
    std::vector<scalar> t, a;
    for (int i = 0; i < 40; ++i)
    {
        t.push_back(i*1e-3);
        a.push_back(0.01*std::exp(250*t.back()));
    }
    // 0.1 - 0.4 is t in 9.2 - 14.8 ms: samples 10..14.
    const GrowthFit fit = fitGrowthRate(t, a, 0.1, 0.4, t.size());
    ASSERT_TRUE(fit.valid);
    EXPECT_NEAR(fit.rate, 250, 1e-9);
    EXPECT_EQ(fit.samples, 5u);
    EXPECT_NEAR(fit.tStart, 10e-3, 1e-12);
    EXPECT_NEAR(fit.tEnd, 14e-3, 1e-12);
    EXPECT_FALSE(fitGrowthRate(t, a, 0.1, 0.4, 12).valid);    // break-up at sample 12
}

namespace
{

void writeTime(const std::filesystem::path& caseDir, double t, const std::vector<Vector3>& points)
{
    ParticleCloud cloud;
    for (const Vector3& x : points) cloud.push_back(x, Vector3::Zero(), 1000, ParticleKind::fluid);
    WriteOptions opts;
    opts.timePrecision = 10;
    const std::string name = timeName(t, opts.timePrecision);
    writeCloudFields(cloud, cloudPath(caseDir, name), name + "/lagrangian/particles", opts);
}

std::size_t dataRows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::size_t rows = 0;
    for (std::string line; std::getline(in, line); ) rows += !line.empty() && line[0] != '#';
    return rows;
}

} // namespace

TEST(JetBreakup, utilityChecksTheDropCountAgainstTheFastestMode)
{
    // R = 5 l0 on L = 180 l0 (L/lambda_opt = 3.97 for the mean radius): an
    // intact perturbed jet at t = 0, then four drops, or the jet still
    // whole. -check passes only for the drops.
    const scalar L = 180, R = 5;
    const auto jet = [&](scalar x) { return R*(1 + 0.05*std::cos(2*pi*4*x/L)); };
    const auto drops = [&](scalar x)
    {
        const scalar d = std::fmod(x, L/4) - L/8;
        return std::sqrt(std::max<scalar>(0, 81 - d*d));    // spheres of 9 l0
    };
    for (const bool broken : {true, false})
    {
        test::TemporaryCase tc(broken ? "sphJetBreakupBroken" : "sphJetBreakupWhole");
        const scalar l0 = 1e-4;
        test::writeText(tc.path()/"constant"/"sphProperties",
            "particleSpacing 1e-4;\nperiodic { axis { transformType translational;"
            " separationVector (0.018 0 0); } }\ndomain { min (0 -0.001 -0.001);"
            " max (0.018 0.001 0.001); }\n");
        test::writeText(tc.path()/"constant"/"transportProperties",
            "rho0 [1 -3 0 0 0 0 0] 998.2;\nsigma [1 0 -2 0 0 0 0] 0.0728;\n");
        const auto scaled = [&](std::vector<Vector3> p)
        {
            for (Vector3& x : p) x *= l0;
            return p;
        };
        writeTime(tc.path(), 0, scaled(body(L, 1.05*R, jet)));
        writeTime(tc.path(), 0.02, broken ? scaled(body(L, 9, drops, 3))
                                          : scaled(body(L, 1.05*R, jet)));
        EXPECT_EQ(test::runApplication("jetBreakup", tc.path(), "-check"), broken ? 0 : 1)
            << test::readText(tc.path()/"log.jetBreakup");
        const std::string log = test::readText(tc.path()/"log.jetBreakup");
        EXPECT_NE(log.find("L/lambda_opt = 3.9"), std::string::npos) << log;
        EXPECT_EQ(dataRows(tc.path()/"postProcessing"/"jetBreakup"/"0"/"jetBreakup.dat"), 2u);
    }
}
