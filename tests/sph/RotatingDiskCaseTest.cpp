// sphFoam on a coarse rotating-disk sector (inflow, sinks, rotational
// periodicity): the particle ledger closes exactly at every write time, and
// a restart from a written time equals the uninterrupted run, particle
// creation included.

#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "testTools/TemporaryDirectory.hpp"
#include "solverTestTools.hpp"
#include "testTools/runApplication.hpp"

#include <gtest/gtest.h>


#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

const fs::path sphFoam = fs::path(SPH_BINARY_DIR)/"bin"/"sphFoam";

//- Polar lattice of an annular sector about z (particleSetup's), rigid
//  rotation at omega plus radial velocity vr.
void fillSector(ParticleCloud& cloud, double rMin, double rMax, double zMin, double zMax,
                double theta, double l0, double omega, double vr, ParticleKind kind)
{
    for (long k = std::lround(std::ceil(zMin/l0 - 0.5 - 1e-9));
         k <= std::lround(std::floor(zMax/l0 - 0.5 + 1e-9)); ++k)
        for (long i = std::lround(std::ceil(rMin/l0 - 0.5 - 1e-9));
             i <= std::lround(std::floor(rMax/l0 - 0.5 + 1e-9)); ++i)
        {
            const double r = (i + 0.5)*l0;
            const long n = std::max(1L, std::lround(r*theta/l0));
            for (long j = 0; j < n; ++j)
            {
                const double a = (j + 0.5)*theta/double(n);
                const Vector3 er(std::cos(a), std::sin(a), 0);
                const Vector3 x = r*er + (k + 0.5)*l0*Vector3::UnitZ();
                cloud.push_back(x, vr*er + omega*r*Vector3::UnitZ().cross(er), 1000, kind);
            }
        }
}

//- The disk tip at l0 = 1 mm in a 30 degree sector, 2 ms; with
//  surfaceTension, water's, by the flagship's model on a wetting disk.
void writeCase(const fs::path& dir, bool surfaceTension = false)
{
    test::writeText(dir/"system"/"controlDict",
        "application sphFoam; startFrom latestTime; startTime 0; stopAt endTime;"
        " endTime 0.002; deltaT 1e-5; adjustTimeStep yes; maxCo 0.2;"
        " writeControl adjustableRunTime; writeInterval 0.0005; purgeWrite 0;"
        " writeFormat binary; writePrecision 17; runTimeModifiable no; logInterval 20;");
    test::writeText(dir/"system"/"sphSchemes", "kernel wendlandC2; hRatio 1.3;"
                    " neighbourSearch { skin 0.1; }");
    test::writeText(dir/"system"/"sphSolution", "nCorrectors 5; relaxation 0.5;"
                    " freeSurface compressionOnly; guard { maxSpeed 100; }");
    test::writeText(dir/"constant"/"transportProperties", std::string("rho0 1000; nu 1e-6;")
        + (surfaceTension ? " sigma 0.0728; surfaceTensionCoefficient 1.545;"
                            " surfaceTensionModel surfaceAttraction; wettingFactor 1;" : ""));
    test::writeText(dir/"constant"/"g", "value (0 0 -9.81);");
    test::writeText(dir/"constant"/"sphProperties",
        "particleSpacing 0.001;"
        " periodic { sides { transformType rotational; rotationAxis (0 0 1);"
        " rotationCentre (0 0 0); rotationAngle 30; } }"
        " solidMotion { type rigidRotation; rotationAxis (0 0 1); rpm 2500; }"
        " inflow { type annularSector; centre (0 0 0); axis (0 0 1); radialRange (0.029 0.031);"
        " angleRange (0 30); axialRange (0 0.002); radialVelocity 1.0; rpm 2500; }"
        " sinks { rim { type beyondRadius; centre (0 0 0); axis (0 0 1); radius 0.037; } }");

    const double omega = 2500*2*pi/60;
    ParticleCloud cloud;
    fillSector(cloud, 0.029, 0.035, -0.002, 0, pi/6, 0.001, omega, 0, ParticleKind::solid);
    fillSector(cloud, 0.031, 0.035, 0, 0.002, pi/6, 0.001, omega, 1, ParticleKind::fluid);
    fillSector(cloud, 0.029, 0.031, 0, 0.002, pi/6, 0.001, omega, 1, ParticleKind::inflow);
    writeCloudFields(cloud, cloudPath(dir, "0"), "0/lagrangian/particles", WriteOptions());
}

//- controlDict's functions { entries }.
void addFunctions(const fs::path& dir, const std::string& entries)
{
    std::ofstream(dir/"system"/"controlDict", std::ios::app) << "functions {" << entries << " }\n";
}

int runSolver(const fs::path& dir, int threads = 2)
{
    return test::runApplication("sphFoam", dir, "", "OMP_NUM_THREADS=" + std::to_string(threads));
}

//- Rows of a postProcessing table (comment lines skipped).
std::vector<std::vector<double>> readTable(const fs::path& file)
{
    std::vector<std::vector<double>> rows;
    std::ifstream is(file);
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::vector<double> row;
        for (double v; ls >> v; ) row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

//- (timestep, file) of each DataSet of a .pvd.
std::vector<std::pair<double, std::string>> readPvd(const fs::path& file)
{
    const std::string text = test::readText(file);
    const std::regex dataSet("<DataSet timestep=\"([^\"]*)\"[^>]* file=\"([^\"]*)\"");
    std::vector<std::pair<double, std::string>> entries;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), dataSet);
         it != std::sregex_iterator(); ++it)
    {
        entries.emplace_back(std::stod((*it)[1].str()), (*it)[2].str());
    }
    return entries;
}

} // namespace


TEST(RotatingDiskCase, ledgerClosesAndRestartEqualsUninterruptedRun)
{
    ASSERT_TRUE(fs::exists(sphFoam)) << "build sphFoam first: " << sphFoam;
    test::TemporaryDirectory tmp("rotatingDiskRestart");
    const fs::path full = tmp.path()/"full";
    const fs::path restarted = tmp.path()/"restarted";
    writeCase(full);
    ASSERT_EQ(runSolver(full), 0) << test::readText(full/"log.sphFoam");
    EXPECT_NE(test::readText(full/"log.sphFoam").find("Surface tension: off"), std::string::npos);

    // The ledger: a row per write time, created = removed + present - initial.
    const auto rows = readTable(full/"postProcessing"/"particleAccounting"/"0"
                                /"particleAccounting.dat");
    ASSERT_EQ(rows.size(), 4u);
    const ParticleCloud initial = readCloudFields(cloudPath(full, "0"));
    for (const auto& row : rows)
    {
        ASSERT_EQ(row.size(), 12u);
        EXPECT_EQ(row[7], 0) << "imbalance at t = " << row[0];
        EXPECT_EQ(double(initial.size()) + row[1] - row[2], row[3]);
        EXPECT_EQ(row[4] + row[5] + row[6], row[3]);
    }
    EXPECT_GT(rows.back()[1], 0) << "nothing created";
    EXPECT_GT(rows.back()[2], 0) << "nothing removed";
    // 2 ms of a ring period of about 1 ms: the count is within a ring of Q t/l0^3.
    const double Q = 1.0*0.031*(pi/6)*0.002;
    EXPECT_LE(std::abs(rows.back()[1] - Q*0.002/1e-9), 32.0);

    fs::create_directories(restarted);
    fs::copy(full, restarted, fs::copy_options::recursive);
    fs::remove_all(restarted/"0.002");
    fs::remove_all(restarted/"0.0015");
    ASSERT_EQ(runSolver(restarted), 0) << test::readText(restarted/"log.sphFoam");
    EXPECT_NE(test::readText(restarted/"log.sphFoam").find("Reading particles from 0.001"),
              std::string::npos);

    const ParticleCloud a = readCloudFields(cloudPath(full, "0.002"));
    const ParticleCloud b = readCloudFields(cloudPath(restarted, "0.002"));
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if (a.origId[i] != b.origId[i] || a.kind[i] != b.kind[i]
         || a.positions[i] != b.positions[i] || a.U[i] != b.U[i])
        {
            ++differ;
        }
    }
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(test::readText(full/"0.002"/"uniform"/"particleAccounting"),
              test::readText(restarted/"0.002"/"uniform"/"particleAccounting"));
}


TEST(RotatingDiskCase, oneAndTwoThreadsAgreeWithSurfaceTensionInflowAndSinks)
{
    // Every piece of the flagship in one run (rotational periodicity, the
    // rotating wetting disk, inflow, sinks, the surface attraction and its
    // surface weights): the thread count changes only the order of the
    // statistics' reductions, not a particle's sums, so 1 and 2 threads
    // create, remove and move the same particles.
    ASSERT_TRUE(fs::exists(sphFoam)) << "build sphFoam first: " << sphFoam;
    test::TemporaryDirectory tmp("rotatingDiskThreads");
    std::vector<ParticleCloud> results;
    for (const int threads : {1, 2})
    {
        const fs::path dir = tmp.path()/("threads" + std::to_string(threads));
        writeCase(dir, true);
        ASSERT_EQ(runSolver(dir, threads), 0) << test::readText(dir/"log.sphFoam");
        EXPECT_NE(test::readText(dir/"log.sphFoam").find(
                      "Surface tension: sigma = 0.0728, surfaceAttraction, c = 1.545"),
                  std::string::npos) << test::readText(dir/"log.sphFoam");
        results.push_back(readCloudFields(cloudPath(dir, "0.002")));
    }
    const ParticleCloud& a = results[0];
    const ParticleCloud& b = results[1];
    ASSERT_EQ(a.size(), b.size());
    double maxDiff = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_EQ(a.origId[i], b.origId[i]) << "particle " << i;
        ASSERT_EQ(a.kind[i], b.kind[i]) << "particle " << i;
        maxDiff = std::max(maxDiff, (a.positions[i] - b.positions[i]).norm());
    }
    EXPECT_LE(maxDiff, 1e-13*0.001);
}


TEST(RotatingDiskCase, functionObjectsDuringTheSolveEqualPostProcessOfTheWrittenTimes)
{
    // controlDict's functions run on the particles in memory: at the
    // written times they see what postProcess reads back (binary, 17
    // digits), so the film's and the ledger's tables agree to the last
    // digit; timeStep and runTime controls pick their steps; an object
    // that fails mid-run is switched off and the run goes on with its
    // rows so far kept.
    ASSERT_TRUE(fs::exists(sphFoam)) << "build sphFoam first: " << sphFoam;
    test::TemporaryDirectory tmp("rotatingDiskFunctions");
    const fs::path dir = tmp.path()/"case";
    writeCase(dir);
    addFunctions(dir,
        " film { type filmProfile; radialRange (0.031 0.035); binWidth 1;"
        " heightRange (0 0.004); }"
        " ligamentCount { type ligamentCount; }"
        " everyFifthStep { type ligamentCount; writeControl timeStep; writeInterval 5; }"
        " everyMillisecond { type ligamentCount; writeControl runTime; writeInterval 0.001; }"
        " failing { type ligamentCount; writeControl writeTime; writeInterval 2; }");
    // A file where the failing object's second table must go.
    fs::create_directories(dir/"postProcessing"/"failing");
    test::writeText(dir/"postProcessing"/"failing"/"0.002", "in the way\n");
    ASSERT_EQ(runSolver(dir), 0) << test::readText(dir/"log.sphFoam");
    const std::string log = test::readText(dir/"log.sphFoam");
    EXPECT_NE(log.find("function object failing failed at time 0.002"), std::string::npos) << log;

    test::writeText(dir/"system"/"filmProfileDict",
                    "radialRange (0.031 0.035); binWidth 1; heightRange (0 0.004);");
    ASSERT_EQ(test::runApplication("postProcess", dir, "-func filmProfile -func ligamentCount"
                                   " -func particleAccounting -noZero"), 0)
        << test::readText(dir/"log.postProcess");
    // sphFoam's own ledger table, and the one rebuilt from the folders' ledgers.
    const auto ledger = readTable(dir/"postProcessing"/"particleAccounting"/"0"
                                  /"particleAccounting.dat");
    ASSERT_EQ(ledger.size(), 4u);
    EXPECT_EQ(readTable(dir/"postProcessing"/"particleAccounting"/"0.0005"
                        /"particleAccounting.dat"), ledger);
    for (const char* t : {"0.0005", "0.001", "0.0015", "0.002"})
    {
        const std::string table = test::readText(dir/"postProcessing"/"film"/t/"filmProfile.dat");
        EXPECT_EQ(table, test::readText(dir/"postProcessing"/"filmProfile"/t/"filmProfile.dat"))
            << "time " << t;
        EXPECT_GE(readTable(dir/"postProcessing"/"film"/t/"filmProfile.dat").size(), 4u) << table;
    }
    const auto duringSolve = readTable(dir/"postProcessing"/"ligamentCount"/"0"
                                       /"ligamentCount.dat");
    ASSERT_EQ(duringSolve.size(), 4u);
    EXPECT_EQ(readTable(dir/"postProcessing"/"ligamentCount"/"0.0005"/"ligamentCount.dat"),
              duringSolve);

    // postProcess from time 0 keeps the solve's series and writes its own beside it.
    const std::string series = test::readText(dir/"postProcessing"/"ligamentCount"/"0"
                                              /"ligamentCount.dat");
    ASSERT_EQ(test::runApplication("postProcess", dir, "-func ligamentCount"), 0)
        << test::readText(dir/"log.postProcess");
    EXPECT_EQ(test::readText(dir/"postProcessing"/"ligamentCount"/"0"/"ligamentCount.dat"),
              series);
    EXPECT_EQ(readTable(dir/"postProcessing"/"ligamentCount"/"0"/"ligamentCount_1.dat").size(),
              5u);

    // The solver as postProcess, on one time.
    ASSERT_EQ(test::runApplication("sphFoam", dir, "-postProcess -func ligamentCount -time 0.002"),
              0) << test::readText(dir/"log.sphFoam");
    const auto latest = readTable(dir/"postProcessing"/"ligamentCount"/"0.002"
                                  /"ligamentCount.dat");
    ASSERT_EQ(latest.size(), 1u);
    EXPECT_EQ(latest[0], duringSolve.back());

    const auto fifth = readTable(dir/"postProcessing"/"everyFifthStep"/"0"/"ligamentCount.dat");
    const std::size_t steps = std::stoul(log.substr(log.find(": ", log.find("End at time")) + 2));
    EXPECT_EQ(fifth.size(), steps/5) << steps << " steps";
    const auto everyMs = readTable(dir/"postProcessing"/"everyMillisecond"/"0"
                                   /"ligamentCount.dat");
    ASSERT_EQ(everyMs.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
    {
        EXPECT_GE(everyMs[k][0], 0.001*double(k + 1) - 1e-12);
        EXPECT_LT(everyMs[k][0], 0.001*double(k + 1) + 2.5e-5) << "not the first step after it";
    }
    const auto failing = readTable(dir/"postProcessing"/"failing"/"0"/"ligamentCount.dat");
    ASSERT_EQ(failing.size(), 1u);
    EXPECT_EQ(failing[0], duringSolve[1]);

    // A name that is neither an entry nor a type: the types are listed
    // (sorted; more objects come between these two).
    EXPECT_EQ(test::runApplication("postProcess", dir, "-func ligamentCuont"), 1);
    const std::string error = test::readText(dir/"log.postProcess");
    const std::size_t types = error.find("types: ");
    ASSERT_NE(types, std::string::npos) << error;
    for (const char* type : {"filmProfile", "ligamentCount"})
    {
        EXPECT_NE(error.find(type, types), std::string::npos) << error;
    }
}


TEST(RotatingDiskCase, vtkExportDuringTheSolveEqualsTheUtilityOnTheWrittenTimes)
{
    // vtkExport in controlDict's functions writes each written time's .vtp,
    // with the structure fields ligamentCount (before it) added to the
    // folder, and rewrites the .pvd at every time; the utility run on the
    // written times afterwards writes the same bytes. An export every 10th
    // step has no folders: its files keep the names of the written times
    // free, and purgeWrite's removals move no name.
    ASSERT_TRUE(fs::exists(sphFoam)) << "build sphFoam first: " << sphFoam;
    test::TemporaryDirectory tmp("rotatingDiskVtkExport");
    const fs::path dir = tmp.path()/"case";
    writeCase(dir);
    addFunctions(dir,
        " ligamentCount { type ligamentCount; writeFields yes; }"
        " vtk { type vtkExport; fillAngle 60; }"
        " steps { type vtkExport; writeControl timeStep; writeInterval 10; fields (U rho); }");
    ASSERT_EQ(runSolver(dir), 0) << test::readText(dir/"log.sphFoam");
    const std::string log = test::readText(dir/"log.sphFoam");
    EXPECT_NE(log.find("vtk: "), std::string::npos) << log;
    EXPECT_NE(log.find("    writing VTK/vtk/case_4.vtp and VTK/vtk/case.pvd"), std::string::npos)
        << log;

    ASSERT_EQ(test::runApplication("vtkExport", dir, "-noZero -fillAngle 60"), 0)
        << test::readText(dir/"log.vtkExport");
    const std::vector<std::string> written{"0.0005", "0.001", "0.0015", "0.002"};
    const auto duringSolve = readPvd(dir/"VTK"/"vtk"/"case.pvd");
    ASSERT_EQ(duringSolve.size(), written.size());
    EXPECT_EQ(test::readText(dir/"VTK"/"vtk"/"case.pvd"), test::readText(dir/"VTK"/"case.pvd"));
    for (std::size_t k = 0; k < written.size(); ++k)
    {
        const std::string file = "case_" + std::to_string(k + 1) + ".vtp";
        EXPECT_EQ(duringSolve[k], std::make_pair(std::stod(written[k]), file));
        const std::string vtp = test::readText(dir/"VTK"/"vtk"/file);
        EXPECT_EQ(vtp, test::readText(dir/"VTK"/file)) << file;
        const std::size_t particles = readCloudFields(cloudPath(dir, written[k])).size();
        EXPECT_NE(vtp.find("NumberOfPoints=\"" + std::to_string(2*particles) + "\""),
                  std::string::npos) << file << ": " << particles << " particles and a copy";
        EXPECT_NE(vtp.find("Name=\"structureType\""), std::string::npos) << file;
    }
    EXPECT_FALSE(fs::exists(dir/"VTK"/"vtk"/"case.pvd.writing"));

    // Every 10th step, in memory: U and rho only, one file a step.
    const auto steps = readPvd(dir/"VTK"/"steps"/"case.pvd");
    const std::size_t nSteps = std::stoul(log.substr(log.find(": ", log.find("End at time")) + 2));
    ASSERT_EQ(steps.size(), nSteps/10);
    std::set<std::string> files;
    for (std::size_t k = 0; k < steps.size(); ++k)
    {
        if (k > 0)
        {
            EXPECT_LT(steps[k - 1].first, steps[k].first);
        }
        files.insert(steps[k].second);
        const std::string vtp = test::readText(dir/"VTK"/"steps"/steps[k].second);
        EXPECT_NE(vtp.find("Name=\"rho\""), std::string::npos) << steps[k].second;
        EXPECT_EQ(vtp.find("Name=\"origId\""), std::string::npos) << steps[k].second;
    }
    EXPECT_EQ(files.size(), steps.size());
    ASSERT_EQ(test::runApplication("postProcess", dir, "-func steps -time 0.001"), 0)
        << test::readText(dir/"log.postProcess");
    const auto added = readPvd(dir/"VTK"/"steps"/"case.pvd");
    for (const auto& entry : added) files.insert(entry.second);
    EXPECT_EQ(files.size(), added.size()) << "a file name used twice";
    EXPECT_EQ(std::count_if(added.begin(), added.end(),
                            [](const auto& e) { return e.first == 0.001; }), 1);

    // purgeWrite 1: the written times' files all stay listed.
    const fs::path purged = tmp.path()/"purged";
    writeCase(purged);
    std::ofstream(purged/"system"/"controlDict", std::ios::app)
        << "purgeWrite 1; functions { vtkExport { type vtkExport; } }\n";
    ASSERT_EQ(runSolver(purged), 0) << test::readText(purged/"log.sphFoam");
    ASSERT_FALSE(fs::exists(purged/"0.0015"));
    const auto kept = readPvd(purged/"VTK"/"purged.pvd");
    ASSERT_EQ(kept.size(), written.size());
    for (std::size_t k = 0; k < written.size(); ++k)
    {
        EXPECT_EQ(kept[k], std::make_pair(std::stod(written[k]),
                                          "purged_" + std::to_string(k + 1) + ".vtp"));
        EXPECT_TRUE(fs::exists(purged/"VTK"/kept[k].second));
    }
}
