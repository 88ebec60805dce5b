// The validation utilities' function objects (surgeFront, channelProfile,
// hydrostaticCheck) in controlDict's functions during a solve: at the
// written times they see the particles the utility reads back (binary, 17
// digits), so the tables of the solve equal the utility's, to the byte.
// The object's name differs from its type, so that the two do not write
// into the same postProcessing/ folder.

#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "solverTestTools.hpp"
#include "testTools/TemporaryDirectory.hpp"
#include "testTools/runApplication.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

//- A case of d's dictionaries and the cloud at time 0; control: the time
//  entries and functions of controlDict, schemesExtra: more of sphSchemes.
void writeCase(const fs::path& dir, const test::SolverDicts& d, const ParticleCloud& cloud,
               const std::string& control, const std::string& schemesExtra = "")
{
    using D = test::SolverDicts;
    test::writeText(dir/"system"/"controlDict",
        "application sphFoam; startFrom startTime; startTime 0; stopAt endTime;"
        " purgeWrite 0; writeFormat binary; writePrecision 17; runTimeModifiable no; "
        + control);
    test::writeText(dir/"system"/"sphSchemes", "kernel " + d.kernel + "; hRatio "
                    + D::num(d.hRatio) + "; neighbourSearch { skin 0.1; } " + schemesExtra);
    test::writeText(dir/"system"/"sphSolution", "nCorrectors " + std::to_string(d.nCorrectors)
                    + "; relaxation " + D::num(d.relaxation) + "; freeSurface "
                    + d.freeSurface + ";");
    test::writeText(dir/"constant"/"transportProperties",
                    "rho0 " + D::num(d.rho0) + "; nu " + D::num(d.nu) + ";");
    test::writeText(dir/"constant"/"g", "value " + D::vec(d.g) + ";");
    test::writeText(dir/"constant"/"sphProperties", "particleSpacing " + D::num(d.l0)
                    + "; periodic { " + d.periodic + " } solidMotion { type "
                    + d.solidMotion + "; }");
    writeCloudFields(cloud, cloudPath(dir, "0"), "0/lagrangian/particles", WriteOptions());
}

int runSolver(const fs::path& dir)
{
    return test::runApplication("sphFoam", dir);
}

//- The rows of a postProcessing table ('#' lines are not rows).
std::size_t rowCount(const fs::path& file)
{
    std::size_t rows = 0;
    std::istringstream is(test::readText(file));
    for (std::string line; std::getline(is, line); )
    {
        if (!line.empty() && line[0] != '#') ++rows;
    }
    return rows;
}

//- file of postProcessing/<solve>/<folder>/ equals the one of
//  postProcessing/<post>/<postFolder>/ and has rows rows.
void expectSameTable(const fs::path& dir, const std::string& solve, const std::string& folder,
                     const std::string& post, const std::string& postFolder,
                     const std::string& file, std::size_t rows)
{
    const fs::path during = dir/"postProcessing"/solve/folder/file;
    const fs::path after = dir/"postProcessing"/post/postFolder/file;
    ASSERT_TRUE(fs::exists(during)) << during;
    ASSERT_TRUE(fs::exists(after)) << after;
    EXPECT_EQ(test::readText(during), test::readText(after)) << file << " of " << folder;
    EXPECT_EQ(rowCount(during), rows) << test::readText(during);
}

} // namespace


TEST(ValidationFunctionObjects, surgeFrontDuringTheSolveEqualsTheUtilityOnTheWrittenTimes)
{
    // SphFoamCase's small dam break, a = 5 l0, to T = 0.1 sqrt(2 g/a) = 1.98:
    // seven of Martin & Moyce's points.
    test::TemporaryCase tc("sphSurgeFrontDuringTheSolve");
    test::SolverDicts d;
    d.periodic = "depth { transformType translational; separationVector (0 0.03 0); }";
    const std::string entries = "columnWidth 0.05; wallPosition 0; releaseLag 0.175;";
    writeCase(tc.path(), d, test::damBreakCloud(d),
              "endTime 0.1; deltaT 5e-4; adjustTimeStep no; writeControl timeStep;"
              " writeInterval 20; logInterval 50;"
              " functions { front { type surgeFront; " + entries + " } }");
    test::writeText(tc.path()/"system"/"surgeFrontDict", entries);
    ASSERT_EQ(runSolver(tc.path()), 0) << test::readText(tc.path()/"log.sphFoam");
    ASSERT_EQ(test::runApplication("surgeFront", tc.path(), "-noZero"), 0)
        << test::readText(tc.path()/"log.surgeFront");

    expectSameTable(tc.path(), "front", "0", "surgeFront", "0.01", "surgeFront.dat", 10);
    expectSameTable(tc.path(), "front", "0", "surgeFront", "0.01", "martinMoyce.dat", 7);
}


TEST(ValidationFunctionObjects, channelProfileDuringTheSolveEqualsTheUtilityOnTheWrittenTimes)
{
    // tutorials/poiseuille to 0.05 s, half a decay time.
    test::TemporaryCase tc("sphChannelProfileDuringTheSolve");
    test::SolverDicts d;
    d.l0 = 5e-5;
    d.nu = 1e-6;
    d.g = Vector3(1e-4, 0, 0);
    d.freeSurface = "full";
    d.solidMotion = "ownVelocity";
    d.periodic = "flow { transformType translational; separationVector (0.0006 0 0); }"
                 " depth { transformType translational; separationVector (0 0 0.0003); }";
    const double l0 = d.l0, L = 20*l0;
    ParticleCloud cloud;
    test::fillBox(cloud, Vector3(0, -3*l0, 0), Vector3(12*l0, 0, 6*l0), l0, d.rho0,
                  ParticleKind::solid);
    test::fillBox(cloud, Vector3(0, L, 0), Vector3(12*l0, L + 3*l0, 6*l0), l0, d.rho0,
                  ParticleKind::solid);
    test::fillBox(cloud, Vector3::Zero(), Vector3(12*l0, L, 6*l0), l0, d.rho0,
                  ParticleKind::fluid);
    const std::string entries = "flow poiseuille; walls (0 0.001); nTerms 200;";
    writeCase(tc.path(), d, cloud,
              "endTime 0.05; deltaT 1e-4; adjustTimeStep yes; maxCo 0.2; maxDeltaT 5e-4;"
              " writeControl adjustableRunTime; writeInterval 0.01; logInterval 100;"
              " functions { profile { type channelProfile; " + entries + " } }",
              "viscosity { laplacianNormalisation lattice; wallVelocity extrapolated;"
              " betaMax 6; wallPlanes { lowerPlate { point (0 0 0); normal (0 1 0); }"
              " upperPlate { point (0 0.001 0); normal (0 -1 0); } } }");
    test::writeText(tc.path()/"system"/"channelProfileDict", entries);
    ASSERT_EQ(runSolver(tc.path()), 0) << test::readText(tc.path()/"log.sphFoam");
    ASSERT_EQ(test::runApplication("channelProfile", tc.path()), 0)
        << test::readText(tc.path()/"log.channelProfile");

    // The series starts at the first time after 0, in the solve too.
    expectSameTable(tc.path(), "profile", "0.01", "channelProfile", "0.01",
                    "channelProfile.dat", 5);
    for (const char* t : {"0.01", "0.02", "0.03", "0.04", "0.05"})
    {
        expectSameTable(tc.path(), "profile", t, "channelProfile", t, "profile.dat", 20);
    }
}


TEST(ValidationFunctionObjects, hydrostaticCheckDuringTheSolveEqualsTheUtilityOnTheWrittenTimes)
{
    // Hydrostatic's column, 6 x 3 x 12 l0 periodic in depth, for 0.1 s.
    test::TemporaryCase tc("sphHydrostaticCheckDuringTheSolve");
    test::SolverDicts d;
    d.relaxation = 1;
    d.nu = 1e-2;
    d.periodic = "depth { transformType translational; separationVector (0 0.03 0); }";
    const double l0 = d.l0, H = 12*l0, W = 6*l0;
    ParticleCloud cloud = test::columnInTank(d, W, H);
    const std::string entries = "columnWidth 2; surfaceLayer 3;";
    writeCase(tc.path(), d, cloud,
              "endTime 0.1; deltaT 5e-4; adjustTimeStep no; writeControl timeStep;"
              " writeInterval 40; logInterval 100;"
              " functions { rest { type hydrostaticCheck; " + entries + " } }");
    test::writeText(tc.path()/"system"/"hydrostaticCheckDict", entries);
    ASSERT_EQ(runSolver(tc.path()), 0) << test::readText(tc.path()/"log.sphFoam");
    ASSERT_EQ(test::runApplication("hydrostaticCheck", tc.path(), "-noZero"), 0)
        << test::readText(tc.path()/"log.hydrostaticCheck");

    expectSameTable(tc.path(), "rest", "0", "hydrostaticCheck", "0.02", "hydrostaticCheck.dat",
                    5);
}
