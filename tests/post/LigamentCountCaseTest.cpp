// ligamentCount run as a user runs it, on a synthetic 2 pi/40 sector case
// with known ligaments and drops: the tables in postProcessing/, the
// structure fields in the time folders, and those fields in vtkExport's
// .vtp for ParaView.

#include "core/fields/ParticleCloud.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "core/time/TimeName.hpp"
#include "core/time/TimeSelector.hpp"
#include "vtkIO/CaseVtkExport.hpp"
#include "testTools/TemporaryDirectory.hpp"

#include "diskScene.hpp"
#include "testTools/runApplication.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

using sph::test::DiskScene;

int runLigamentCount(const fs::path& caseDir, const std::string& args = "")
{
    return sph::test::runApplication("ligamentCount", caseDir, args);
}

std::vector<std::vector<double>> readTable(const fs::path& file)
{
    std::ifstream in(file);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line); )
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        std::vector<double> row;
        for (std::string v; is >> v; ) row.push_back(std::stod(v));
        rows.push_back(row);
    }
    return rows;
}

struct SectorCase
{
    sph::test::TemporaryCase dir{"sphLigamentCountCase"};
    std::vector<std::string> times;
    std::vector<std::size_t> dropParticles;     // of the last time written

    explicit SectorCase(const std::string& format = "binary")
    {
        sph::test::writeText(dir.path()/"constant"/"sphProperties",
            "particleSpacing 1e-4;\nperiodic { sides { transformType rotational;"
            " rotationAxis (0 0 1); rotationCentre (0 0 0); rotationAngle 9; } }\n");
        sph::test::writeText(dir.path()/"constant"/"transportProperties",
                             "rho0 [1 -3 0 0 0 0 0] 998.2;\n");
        sph::test::writeText(dir.path()/"system"/"controlDict",
                             "writeFormat " + format + ";\nwritePrecision 12;\n");
        sph::test::writeText(dir.path()/"system"/"ligamentCountDict",
                             "rpm 2500;\nwindowAngle 36;\nwriteFields yes;\n");
    }

    void write(double t, const sph::ParticleCloud& cloud)
    {
        sph::WriteOptions opts;
        const std::string name = sph::timeName(t, opts.timePrecision);
        sph::writeCloudFields(cloud, sph::cloudPath(dir.path(), name),
                              name + "/lagrangian/particles", opts);
        times.push_back(name);
    }
};

//- t = 0.0012: two ligaments and one drop; t = 0.0024: one ligament across
//  the side and three drops.
void writeTwoTimes(SectorCase& c)
{
    DiskScene a(9);
    a.addDiskAndFilm();
    a.addLigament(2, 8);
    a.addLigament(6, 12);
    c.dropParticles = {a.addSphere(4, 30, 2.0)};
    c.write(0.0012, a.cloud);

    DiskScene b(9);
    b.addDiskAndFilm();
    b.addLigament(0, 10);
    c.dropParticles = {b.addSphere(2, 25, 1.5), b.addSphere(5, 30, 2.5),
                       b.addSphere(8, 40, 3.0)};
    c.write(0.0024, b.cloud);
}

double diameterOf(std::size_t particles)
{
    return std::cbrt(6*double(particles)/M_PI)*DiskScene::l0;
}

} // namespace

TEST(LigamentCountCase, writesTheCountsDropsAndHistogramOfEachTime)
{
    SectorCase c;
    writeTwoTimes(c);
    ASSERT_EQ(runLigamentCount(c.dir.path()), 0)
        << sph::test::readText(c.dir.path()/"log.ligamentCount");

    const fs::path out = c.dir.path()/"postProcessing"/"ligamentCount";
    const std::string dat = sph::test::readText(out/c.times[0]/"ligamentCount.dat");
    EXPECT_NE(dat.find("ligamentsInWindow"), std::string::npos);
    const auto rows = readTable(out/c.times[0]/"ligamentCount.dat");
    ASSERT_EQ(rows.size(), 2u);
    // Time, t/T, in window (4 sectors), in sector, drops, d10, d32.
    EXPECT_NEAR(rows[0][1], 0.0012*2500/60, 1e-9);
    EXPECT_EQ(rows[0][2], 8);
    EXPECT_EQ(rows[0][3], 2);
    EXPECT_EQ(rows[0][4], 1);
    EXPECT_NEAR(rows[0][5], diameterOf(33), 1e-11);     // radius 2 l0: 33 particles
    EXPECT_EQ(rows[1][2], 4);
    EXPECT_EQ(rows[1][3], 1);
    EXPECT_EQ(rows[1][4], 3);

    const auto drops = readTable(out/c.times[1]/"drops.dat");
    ASSERT_EQ(drops.size(), 3u);
    double sum2 = 0, sum3 = 0;
    for (std::size_t d = 0; d < 3; ++d)
    {
        EXPECT_EQ(drops[d][0], 2 + double(d));      // ids after the one ligament
        EXPECT_EQ(drops[d][1], double(c.dropParticles[d]));
        EXPECT_NEAR(drops[d][2], diameterOf(c.dropParticles[d]), 1e-7*drops[d][2]);
        sum2 += std::pow(drops[d][2], 2);
        sum3 += std::pow(drops[d][2], 3);
    }
    EXPECT_NEAR(rows[1][6], sum3/sum2, 1e-7*rows[1][6]);
    const auto histogram = readTable(out/c.times[1]/"dropSizeHistogram.dat");
    ASSERT_EQ(histogram.size(), 20u);
    double binned = 0;
    for (const auto& h : histogram) binned += h[3];
    EXPECT_EQ(binned, 3);
    EXPECT_EQ(readTable(out/c.times[1]/"ligaments.dat").size(), 1u);

    // -latestTime: one row, in a table under the latest time.
    ASSERT_EQ(runLigamentCount(c.dir.path(), "-latestTime"), 0);
    EXPECT_EQ(readTable(out/c.times[1]/"ligamentCount.dat").size(), 1u);
}

TEST(LigamentCountCase, structureFieldsGoIntoTheTimeFolderAndTheVtp)
{
    for (const std::string format : {"binary", "ascii"})
    {
        SectorCase c(format);
        writeTwoTimes(c);
        ASSERT_EQ(runLigamentCount(c.dir.path()), 0)
            << sph::test::readText(c.dir.path()/"log.ligamentCount");

        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(c.dir.path(), c.times[1]));
        ASSERT_TRUE(cloud.hasField("structure"));
        ASSERT_TRUE(cloud.hasField("structureType"));
        const auto& structure = cloud.labelField("structure");
        EXPECT_EQ(std::count(structure.begin(), structure.end(), 1), 90);  // 10 layers of 9
        for (std::size_t d = 0; d < 3; ++d)
        {
            EXPECT_EQ(std::size_t(std::count(structure.begin(), structure.end(), sph::label(2 + d))),
                      c.dropParticles[d]) << format << ", drop " << d;
        }
        EXPECT_NE(sph::test::readText(sph::cloudPath(c.dir.path(), c.times[1])/"structure")
                      .find("format      " + format), std::string::npos);

        sph::CaseVtkExport vtk(c.dir.path(), "sector", sph::CaseVtkExport::Options());
        sph::TimeInstant t;
        t.name = c.times[1];
        t.value = 0.0024;
        const auto written = vtk.write(t);
        vtkNew<vtkXMLPolyDataReader> reader;
        reader->SetFileName(written.file.string().c_str());
        reader->Update();
        vtkDataArray* array = reader->GetOutput()->GetPointData()->GetArray("structure");
        ASSERT_NE(array, nullptr) << format;
        ASSERT_EQ(array->GetNumberOfTuples(), vtkIdType(cloud.size()));
        for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
        {
            ASSERT_EQ(sph::label(array->GetTuple1(i)), structure[std::size_t(i)]) << "point " << i;
        }
        EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("structureType"), nullptr);
    }
}

TEST(LigamentCountCase, periodicCopiesInTheVtpCarryTheStructureTypeOfTheirSource)
{
    // renderParticles colours the window's copies by this array: each copy
    // must show the class ligamentCount gave its computed particle.
    SectorCase c;
    writeTwoTimes(c);
    ASSERT_EQ(runLigamentCount(c.dir.path()), 0)
        << sph::test::readText(c.dir.path()/"log.ligamentCount");
    const sph::ParticleCloud cloud =
        sph::readCloudFields(sph::cloudPath(c.dir.path(), c.times[1]));
    const auto& type = cloud.labelField("structureType");
    const auto count = [&](sph::label t)
    {
        return std::size_t(std::count(type.begin(), type.end(), t));
    };
    EXPECT_EQ(count(1), 90u);                               // the ligament
    EXPECT_EQ(count(2), c.dropParticles[0] + c.dropParticles[1] + c.dropParticles[2]);
    EXPECT_GT(count(0), 0u);                                // the film
    std::size_t solidOrInflow = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != sph::ParticleKind::fluid) ++solidOrInflow;
    }
    EXPECT_EQ(count(-1), solidOrInflow);

    sph::CaseVtkExport::Options opts;
    opts.copies = sph::CaseVtkExport::Copies::fillAngle;
    opts.fillAngle = 36;
    sph::CaseVtkExport vtk(c.dir.path(), "sector", opts);
    sph::TimeInstant t;
    t.name = c.times[1];
    t.value = 0.0024;
    const auto written = vtk.write(t);
    ASSERT_EQ(written.copies, 3);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(written.file.string().c_str());
    reader->Update();
    vtkPointData* data = reader->GetOutput()->GetPointData();
    vtkDataArray* exported = data->GetArray("structureType");
    vtkDataArray* copyIndex = data->GetArray("copyIndex");
    ASSERT_NE(exported, nullptr);
    ASSERT_NE(copyIndex, nullptr);
    const vtkIdType n = vtkIdType(cloud.size());
    ASSERT_EQ(exported->GetNumberOfTuples(), 4*n);
    for (vtkIdType id = 0; id < 4*n; ++id)
    {
        ASSERT_EQ(copyIndex->GetTuple1(id), double(id/n)) << "point " << id;
        ASSERT_EQ(sph::label(exported->GetTuple1(id)), type[std::size_t(id % n)])
            << "point " << id << " (copy " << id/n << ")";
    }
}

TEST(LigamentCountCase, missingDictionaryOrRpmIsAnErrorNamingIt)
{
    SectorCase c;
    writeTwoTimes(c);
    sph::test::writeText(c.dir.path()/"system"/"ligamentCountDict", "windowAngle 36;\n");
    EXPECT_EQ(runLigamentCount(c.dir.path()), 1);
    const std::string log = sph::test::readText(c.dir.path()/"log.ligamentCount");
    EXPECT_NE(log.find("ligamentCountDict"), std::string::npos) << log;
    EXPECT_NE(log.find("'rpm'"), std::string::npos) << log;

    fs::remove(c.dir.path()/"system"/"ligamentCountDict");
    EXPECT_EQ(runLigamentCount(c.dir.path()), 1);
    EXPECT_NE(sph::test::readText(c.dir.path()/"log.ligamentCount").find("ligamentCountDict"),
              std::string::npos);
}
