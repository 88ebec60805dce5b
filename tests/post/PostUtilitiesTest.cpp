// The post-processing utilities run as a user runs them, on synthetic
// cases whose answer is known: the tables land in postProcessing/, the
// errors are those built into the data, and -check sets the exit status.

#include "core/fields/ParticleCloud.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "core/time/TimeName.hpp"
#include "post/channel/StartupFlow.hpp"
#include "post/surge/SurgeFront.hpp"
#include "testTools/TemporaryDirectory.hpp"
#include "testTools/runApplication.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

//- Run a utility of this build on the case; its exit status.
int runUtility(const std::string& name, const fs::path& caseDir, const std::string& args = "")
{
    return sph::test::runApplication(name, caseDir, args);
}

void writeTime(const fs::path& caseDir, double t, const sph::ParticleCloud& cloud)
{
    sph::WriteOptions opts;
    opts.timePrecision = 10;
    const std::string name = sph::timeName(t, opts.timePrecision);
    sph::writeCloudFields(cloud, sph::cloudPath(caseDir, name), name + "/lagrangian/particles",
                          opts);
}

//- Rows of numbers of a postProcessing table ('#' lines skipped).
std::vector<std::vector<double>> readTable(const fs::path& file)
{
    std::ifstream in(file);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line); )
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        std::vector<double> row;
        for (double v; is >> v; ) row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

const char* const transport = "rho0 [1 -3 0 0 0 0 0] 1000;\nnu [0 2 -1 0 0 0 0] 1e-06;\n";

//- A dam-break case whose front is at Z = scale*Zref at each of
//  Martin & Moyce's times, or lead earlier: a block of fluid ending at the
//  front.
void writeDamBreak(const fs::path& caseDir, double scale, double lead = 0)
{
    const double a = 0.05715, l0 = a/20, g = 9.81;
    std::ostringstream spacing;
    spacing.precision(17);
    spacing << "particleSpacing " << l0 << ";\n";
    sph::test::writeText(caseDir/"constant"/"sphProperties", spacing.str());
    sph::test::writeText(caseDir/"constant"/"transportProperties", transport);
    sph::test::writeText(caseDir/"constant"/"g", "value (0 0 -9.81);\n");
    sph::test::writeText(caseDir/"system"/"surgeFrontDict",
                         "columnWidth 0.05715;\nwallPosition 0;\nmaxRelativeError 0.1;\n");
    for (const auto& [T, Z] : sph::martinMoyce1952())
    {
        const double front = scale*Z*a;
        sph::ParticleCloud cloud;
        for (int i = 0; i < 30; ++i)
        for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 3; ++j)
        {
            cloud.push_back(sph::Vector3(front - (i + 0.5)*l0, (j + 0.5)*l0, (k + 0.5)*l0),
                            sph::Vector3::Zero(), 1000, sph::ParticleKind::fluid);
        }
        writeTime(caseDir, (T - lead)/std::sqrt(2*g/a), cloud);
    }
}

} // namespace

TEST(PostUtilities, surgeFrontOfTheReferenceItselfHasNoErrorAndPassesTheCheck)
{
    sph::test::TemporaryCase tc("sphSurgeFrontUtility");
    writeDamBreak(tc.path(), 1.0);
    ASSERT_EQ(runUtility("surgeFront", tc.path(), "-check"), 0)
        << sph::test::readText(tc.path()/"log.surgeFront");

    const fs::path dir = tc.path()/"postProcessing"/"surgeFront"/sph::timeName(
        0.41/std::sqrt(2*9.81/0.05715), 10);
    const auto fronts = readTable(dir/"surgeFront.dat");
    ASSERT_EQ(fronts.size(), sph::martinMoyce1952().size());
    const auto rows = readTable(dir/"martinMoyce.dat");
    ASSERT_EQ(rows.size(), sph::martinMoyce1952().size());
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        EXPECT_NEAR(rows[i][0], sph::martinMoyce1952()[i].first, 1e-8);
        EXPECT_NEAR(rows[i][3], 0, 1e-6) << "T = " << rows[i][0];
    }
}

TEST(PostUtilities, surgeFrontTwentyPercentAheadFailsTheTenPercentCheck)
{
    sph::test::TemporaryCase tc("sphSurgeFrontUtility");
    writeDamBreak(tc.path(), 1.2);
    EXPECT_EQ(runUtility("surgeFront", tc.path()), 0);
    EXPECT_EQ(runUtility("surgeFront", tc.path(), "-check"), 1);
    const auto rows = readTable(tc.path()/"postProcessing"/"surgeFront"/sph::timeName(
        0.41/std::sqrt(2*9.81/0.05715), 10)/"martinMoyce.dat");
    ASSERT_FALSE(rows.empty());
    for (const auto& r : rows) EXPECT_NEAR(r[3], 0.2, 1e-6);
}

TEST(PostUtilities, surgeFrontCheckWithLagNeedsTheReleaseLagAndStillFailsAFrontTooFast)
{
    sph::test::TemporaryCase tc("sphSurgeFrontUtility");
    writeDamBreak(tc.path(), 1.2);
    EXPECT_EQ(runUtility("surgeFront", tc.path(), "-checkWithLag"), 1);
    EXPECT_NE(sph::test::readText(tc.path()/"log.surgeFront").find("no releaseLag"), std::string::npos)
        << sph::test::readText(tc.path()/"log.surgeFront");

    // 20 % ahead at every time: delayed by 0.175 it is still 12 % ahead at
    // T = 2.51 (1.2 Z_ref(2.335) = 3.36 against 3.00).
    const fs::path dict = tc.path()/"system"/"surgeFrontDict";
    sph::test::writeText(dict, sph::test::readText(dict) + "releaseLag 0.175;\n");
    EXPECT_EQ(runUtility("surgeFront", tc.path(), "-checkWithLag"), 1)
        << sph::test::readText(tc.path()/"log.surgeFront");

    // The reference's front reached 0.175 earlier: unshifted it is ahead
    // (11.7 % at T = 1.19), with the lag it is the reference.
    sph::test::TemporaryCase early("sphSurgeFrontUtility");
    writeDamBreak(early.path(), 1.0, 0.175);
    const fs::path earlyDict = early.path()/"system"/"surgeFrontDict";
    sph::test::writeText(earlyDict, sph::test::readText(earlyDict) + "releaseLag 0.175;\n");
    EXPECT_EQ(runUtility("surgeFront", early.path(), "-check"), 1);
    EXPECT_EQ(runUtility("surgeFront", early.path(), "-checkWithLag"), 0)
        << sph::test::readText(early.path()/"log.surgeFront");
}

TEST(PostUtilities, channelProfileOfTheSeriesSolutionPassesAndOfAPlugFlowFails)
{
    for (const bool exact : {true, false})
    {
        sph::test::TemporaryCase tc("sphChannelProfileUtility");
        const double L = 1e-3, l0 = L/20, nu = 1e-6, F = 1e-4;
        sph::test::writeText(tc.path()/"constant"/"sphProperties", "particleSpacing 5e-05;\n");
        sph::test::writeText(tc.path()/"constant"/"transportProperties", transport);
        sph::test::writeText(tc.path()/"constant"/"g", "value (1e-4 0 0);\n");
        sph::test::writeText(tc.path()/"system"/"channelProfileDict",
                             "flow poiseuille;\nwalls (0 0.001);\nnTerms 200;\n");
        const auto flow = sph::StartupFlow::poiseuille(F, L, nu, 400);
        for (const double t : {0.0, 0.05, 0.5})
        {
            sph::ParticleCloud cloud;
            for (int i = 0; i < 3; ++i)
            for (int j = -3; j < 23; ++j)
            {
                const double y = (j + 0.5)*l0;
                const bool wall = j < 0 || j >= 20;
                const double u = wall ? 0 : (exact ? flow.velocity(y, t) : F*t);
                cloud.push_back(sph::Vector3((i + 0.5)*l0, y, 0), sph::Vector3(u, 0, 0), 1000,
                                wall ? sph::ParticleKind::solid : sph::ParticleKind::fluid);
            }
            writeTime(tc.path(), t, cloud);
        }
        const int status = runUtility("channelProfile", tc.path(), "-check");
        EXPECT_EQ(status, exact ? 0 : 1) << sph::test::readText(tc.path()/"log.channelProfile");
        const auto rows = readTable(tc.path()/"postProcessing"/"channelProfile"/"0.05"
                                    /"channelProfile.dat");
        ASSERT_EQ(rows.size(), 2u);     // time 0 is left out
        if (exact)
        {
            for (const auto& r : rows) EXPECT_LT(r[4], 1e-6);
        }
        const auto profile = readTable(tc.path()/"postProcessing"/"channelProfile"/"0.5"
                                       /"profile.dat");
        EXPECT_EQ(profile.size(), 20u);
    }
}

TEST(PostUtilities, hydrostaticCheckPassesALatticeAtRestAndFailsAMovingOne)
{
    for (const bool atRest : {true, false})
    {
        sph::test::TemporaryCase tc("sphHydrostaticUtility");
        const double l0 = 0.0025;
        sph::test::writeText(tc.path()/"constant"/"sphProperties", "particleSpacing 0.0025;\n");
        sph::test::writeText(tc.path()/"constant"/"transportProperties", transport);
        sph::test::writeText(tc.path()/"constant"/"g", "value (0 0 -9.81);\n");
        sph::ParticleCloud cloud;
        for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 20; ++k)
        {
            cloud.push_back(sph::Vector3((i + 0.5)*l0, (j + 0.5)*l0, (k + 0.5)*l0),
                            sph::Vector3(0, 0, atRest ? 0 : 0.05), 1000,
                            sph::ParticleKind::fluid);
        }
        writeTime(tc.path(), 0.5, cloud);
        EXPECT_EQ(runUtility("hydrostaticCheck", tc.path(), "-latestTime -check"), atRest ? 0 : 1)
            << sph::test::readText(tc.path()/"log.hydrostaticCheck");
        const auto rows = readTable(tc.path()/"postProcessing"/"hydrostaticCheck"/"0.5"
                                    /"hydrostaticCheck.dat");
        ASSERT_EQ(rows.size(), 1u);
        EXPECT_NEAR(rows[0][4], atRest ? 0 : 0.05/std::sqrt(9.81*20*l0), 1e-7);
    }
}

TEST(PostUtilities, hydrostaticCheckFailsWhenAnySelectedTimeExceedsALimit)
{
    // Moving at 0.1, at rest at 0.2: the latest time alone passes, the
    // range from 0.1 does not.
    sph::test::TemporaryCase tc("sphHydrostaticUtilityRange");
    const double l0 = 0.0025;
    sph::test::writeText(tc.path()/"constant"/"sphProperties", "particleSpacing 0.0025;\n");
    sph::test::writeText(tc.path()/"constant"/"transportProperties", transport);
    sph::test::writeText(tc.path()/"constant"/"g", "value (0 0 -9.81);\n");
    for (const double t : {0.1, 0.2})
    {
        sph::ParticleCloud cloud;
        for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 20; ++k)
        {
            cloud.push_back(sph::Vector3((i + 0.5)*l0, (j + 0.5)*l0, (k + 0.5)*l0),
                            sph::Vector3(0, 0, t < 0.15 ? 0.05 : 0), 1000,
                            sph::ParticleKind::fluid);
        }
        writeTime(tc.path(), t, cloud);
    }
    EXPECT_EQ(runUtility("hydrostaticCheck", tc.path(), "-latestTime -check"), 0)
        << sph::test::readText(tc.path()/"log.hydrostaticCheck");
    std::filesystem::remove(tc.path()/"log.hydrostaticCheck");
    EXPECT_EQ(runUtility("hydrostaticCheck", tc.path(), "-time 0.1: -check"), 1)
        << sph::test::readText(tc.path()/"log.hydrostaticCheck");
}


TEST(PostUtilities, dropletOscillationFindsTheRayleighPeriodOfAnOscillatingEllipsoid)
{
    // A lattice ball of R = 8 l0 whose points are stretched by
    // (1 + e, 1/sqrt(1 + e), 1/sqrt(1 + e)) with e(t) = 0.1 cos(2 pi t/T),
    // T Rayleigh's period of the ball's volume-equivalent radius, sampled
    // 40 times per period over 2.5 periods: the utility measures T.
    sph::test::TemporaryDirectory dir("dropletOscillation");
    const fs::path caseDir = dir.path();
    const double l0 = 1e-4, rho0 = 1000, sigma = 0.07;
    sph::test::writeText(caseDir/"constant"/"sphProperties", "particleSpacing 1e-4;\n");
    sph::test::writeText(caseDir/"constant"/"transportProperties",
                         std::string(transport) + "sigma [1 0 -2 0 0 0 0] 0.07;\n");
    std::vector<sph::Vector3> ball;
    for (int i = -8; i < 8; ++i)
        for (int j = -8; j < 8; ++j)
            for (int k = -8; k < 8; ++k)
            {
                const sph::Vector3 x = l0*sph::Vector3(i + 0.5, j + 0.5, k + 0.5);
                if (x.norm() < 8*l0) ball.push_back(x);
            }
    const double R = std::cbrt(3*double(ball.size())/(4*sph::pi))*l0;
    const double T = 2*sph::pi/std::sqrt(8*sigma/(rho0*R*R*R));
    for (int n = 0; n <= 100; ++n)
    {
        const double t = n*T/40;
        const double e = 0.1*std::cos(2*sph::pi*t/T);
        sph::ParticleCloud cloud;
        for (const sph::Vector3& x : ball)
        {
            const sph::Vector3 y(x.x()*(1 + e), x.y()/std::sqrt(1 + e), x.z()/std::sqrt(1 + e));
            cloud.push_back(y, sph::Vector3::Zero(), rho0, sph::ParticleKind::fluid);
        }
        writeTime(caseDir, t, cloud);
    }
    ASSERT_EQ(runUtility("dropletOscillation", caseDir), 0);
    const auto rows = readTable(caseDir/"postProcessing"/"dropletOscillation"/"0"/"dropletOscillation.dat");
    ASSERT_EQ(rows.size(), 101u);
    ASSERT_EQ(rows[0].size(), 5u);
    EXPECT_GT(rows[0][1], rows[0][2]);              // stretched along x at t = 0
    EXPECT_GT(rows[20][2], rows[20][1]);            // and the other way half a period later

    std::ifstream log(caseDir/"log.dropletOscillation");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    const auto at = text.find("Measured period");
    ASSERT_NE(at, std::string::npos) << text;
    const double period = std::stod(text.substr(at + std::string("Measured period").size()));
    EXPECT_NEAR(period, T, 0.005*T);
}


TEST(PostUtilities, sessileDropMeasuresTheCapAndTheFilmAndStatesYoungDupre)
{
    // A lattice hemisphere of 8 l0 at t = 0 and a film one layer thick at
    // t = 1 ms on the wall z = 0.
    sph::test::TemporaryDirectory dir("sessileDrop");
    const fs::path caseDir = dir.path();
    const double l0 = 1e-4;
    sph::test::writeText(caseDir/"constant"/"sphProperties", "particleSpacing 1e-4;\n");
    sph::test::writeText(caseDir/"system"/"sphSchemes", "kernel wendlandC2;\nhRatio 1;\n");
    sph::test::writeText(caseDir/"system"/"sessileDropDict",
                         "wallPoint (0 0 0);\nwallNormal (0 0 1);\n");
    const auto writeTransport = [&](const std::string& wetting)
    {
        sph::test::writeText(caseDir/"constant"/"transportProperties",
                             std::string(transport) + "sigma [1 0 -2 0 0 0 0] 0.0728;\n"
                             "surfaceTensionModel surfaceAttraction;\n"
                             "surfaceTensionCoefficient 1.545;\nwettingFactor " + wetting + ";\n");
    };
    sph::ParticleCloud cap, film;
    for (int i = -8; i < 8; ++i)
        for (int j = -8; j < 8; ++j)
        {
            for (int k = 0; k < 8; ++k)
            {
                const sph::Vector3 x = l0*sph::Vector3(i + 0.5, j + 0.5, k + 0.5);
                if (x.norm() < 8*l0) cap.push_back(x, sph::Vector3::Zero(), 1000, sph::ParticleKind::fluid);
            }
            film.push_back(l0*sph::Vector3(i + 0.5, j + 0.5, 0.5), sph::Vector3::Zero(), 1000,
                           sph::ParticleKind::fluid);
        }
    writeTime(caseDir, 0, cap);
    writeTime(caseDir, 1e-3, film);

    // Young-Dupre at w = 0.5: cos theta = 1.33 c w - 1 = 0.027.
    writeTransport("0.5");
    ASSERT_EQ(runUtility("sessileDrop", caseDir), 0);
    const auto rows = readTable(caseDir/"postProcessing"/"sessileDrop"/"0"/"sessileDrop.dat");
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[0].size(), 6u);
    EXPECT_NEAR(rows[0][4], 90, 5);                 // the hemisphere's angle, degrees
    EXPECT_LT(rows[0][5], 0.25);
    EXPECT_NEAR(rows[1][1], l0, 1e-12);             // the film: one layer high,
    EXPECT_EQ(rows[1][5], 1);                       // all of it in the first layer
    std::ifstream log(caseDir/"log.sessileDrop");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("Young-Dupre contact angle 88.4 degrees"), std::string::npos) << text;

    writeTransport("1");
    ASSERT_EQ(runUtility("sessileDrop", caseDir), 0);
    std::ifstream log1(caseDir/"log.sessileDrop");
    const std::string text1((std::istreambuf_iterator<char>(log1)), std::istreambuf_iterator<char>());
    EXPECT_NE(text1.find("complete wetting"), std::string::npos) << text1;
}
