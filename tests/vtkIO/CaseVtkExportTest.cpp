// vtkExport's library: a cloud written into a case, exported, and read
// back with VTK's own reader.

#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "core/time/TimeName.hpp"
#include "vtkIO/CaseVtkExport.hpp"

#include "testTools/TemporaryDirectory.hpp"
#include "testTools/errorOf.hpp"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <cmath>
#include <functional>
#include <random>
#include <type_traits>

namespace fs = std::filesystem;

namespace
{

constexpr std::size_t nParticles = 57;

//- A cloud with every kind of field, values varying with the seed.
sph::ParticleCloud makeCloud(unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    sph::ParticleCloud cloud("particles");
    for (std::size_t i = 0; i < nParticles; ++i)
    {
        cloud.push_back(sph::Vector3(uniform(gen), uniform(gen), uniform(gen)),
                        sph::Vector3(uniform(gen), uniform(gen), uniform(gen)),
                        1000 + uniform(gen),
                        sph::ParticleKind(i % 3),
                        sph::label(1000 + 7*i));
    }
    auto& p = cloud.addScalarField("p");
    auto& force = cloud.addVectorField("F");
    auto& cell = cloud.addLabelField("cellIndex");
    for (std::size_t i = 0; i < nParticles; ++i)
    {
        p[i] = 1e5*uniform(gen);
        force[i] = sph::Vector3(uniform(gen), uniform(gen), uniform(gen));
        cell[i] = sph::label(i*i) - 300;
    }
    return cloud;
}

void writeTime(const fs::path& caseDir, const std::string& time,
               const sph::ParticleCloud& cloud)
{
    sph::WriteOptions opts;
    opts.format = sph::WriteOptions::Format::binary;
    sph::writeCloudFields(cloud, sph::cloudPath(caseDir, time, cloud.name()),
                          time + "/lagrangian/" + cloud.name(), opts);
}

void writeSphProperties(const fs::path& caseDir, const std::string& body)
{
    sph::test::writeText(caseDir/"constant"/"sphProperties",
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object sphProperties; }\n" + body);
}

std::string rotationalPeriodic(const std::string& axis, const std::string& centre,
                               double angle)
{
    return "periodic\n{\n    sides\n    {\n"
           "        transformType rotational;\n"
           "        rotationAxis (" + axis + ");\n"
           "        rotationCentre (" + centre + ");\n"
           "        rotationAngle " + std::to_string(angle) + ";\n"
           "    }\n}\n";
}

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& file)
{
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
    return poly;
}

//- Rodrigues' rotation formula, written out independently of Eigen.
sph::Vector3 rodrigues(const sph::Vector3& v, const sph::Vector3& axis, double degrees)
{
    const sph::Vector3 k = axis/axis.norm();
    const double t = degrees*sph::pi/180.0;
    return v*std::cos(t) + k.cross(v)*std::sin(t) + k*(k.dot(v))*(1 - std::cos(t));
}

sph::Vector3 tupleOf(vtkDataArray* array, vtkIdType i)
{
    double t[3];
    array->GetTuple(i, t);
    return sph::Vector3(t[0], t[1], t[2]);
}

sph::Vector3 pointOf(vtkPolyData* poly, vtkIdType i)
{
    double x[3];
    poly->GetPoint(i, x);
    return sph::Vector3(x[0], x[1], x[2]);
}

//- Every field of the cloud appears in the file with the exact values.
void expectSameFields(const sph::ParticleCloud& cloud, vtkPolyData* poly)
{
    ASSERT_EQ(poly->GetNumberOfPoints(), vtkIdType(cloud.size()));
    ASSERT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        EXPECT_EQ(pointOf(poly, vtkIdType(i)), cloud.positions[i]) << "point " << i;
    }

    vtkPointData* pd = poly->GetPointData();
    cloud.forEachField([&](const std::string& name, const auto& values)
    {
        if (name == "positions") return;
        vtkDataArray* array = pd->GetArray(name.c_str());
        ASSERT_NE(array, nullptr) << "no point array " << name;
        ASSERT_EQ(array->GetNumberOfTuples(), vtkIdType(values.size())) << name;
        using Value = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<Value, sph::Vector3>)
        {
            ASSERT_EQ(array->GetDataType(), VTK_DOUBLE) << name;
            ASSERT_EQ(array->GetNumberOfComponents(), 3) << name;
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                EXPECT_EQ(tupleOf(array, vtkIdType(i)), values[i]) << name << " " << i;
            }
        }
        else if constexpr (std::is_same_v<Value, sph::scalar>)
        {
            ASSERT_EQ(array->GetDataType(), VTK_DOUBLE) << name;
            ASSERT_EQ(array->GetNumberOfComponents(), 1) << name;
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                EXPECT_EQ(array->GetTuple1(vtkIdType(i)), values[i]) << name << " " << i;
            }
        }
        else
        {
            ASSERT_EQ(array->GetDataType(), VTK_INT) << name;
            ASSERT_EQ(array->GetNumberOfComponents(), 1) << name;
            auto* ints = vtkIntArray::SafeDownCast(array);
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                EXPECT_EQ(ints->GetValue(vtkIdType(i)), int(values[i])) << name << " " << i;
            }
        }
    });
}

struct PvdEntry
{
    double time;
    std::string file;
};

//- The DataSet entries of a .pvd, parsed by VTK's XML parser.
std::vector<PvdEntry> readPvd(const fs::path& file)
{
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile(file.string().c_str()));
    EXPECT_NE(root, nullptr) << file;
    if (!root) return {};
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    EXPECT_NE(collection, nullptr);
    if (!collection) return {};

    std::vector<PvdEntry> entries;
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
    {
        vtkXMLDataElement* d = collection->GetNestedElement(i);
        EXPECT_STREQ(d->GetName(), "DataSet");
        double t = 0;
        EXPECT_TRUE(d->GetScalarAttribute("timestep", t));
        entries.push_back(PvdEntry{t, d->GetAttribute("file")});
    }
    return entries;
}

using sph::test::errorOf;

} // namespace


TEST(CaseVtkExport, writesEveryFieldExactlyAsPointData)
{
    sph::test::TemporaryCase tc("sphVtkIO-fields");
    const auto cloud = makeCloud(1);
    writeTime(tc.path(), "0.5", cloud);

    sph::CaseVtkExport vtk(tc.path(), tc.name(), {});
    const auto written = vtk.write({0.5, "0.5"});

    EXPECT_EQ(written.file, tc.path()/"VTK"/(tc.name() + "_0.vtp"));
    EXPECT_EQ(written.particles, nParticles);
    EXPECT_EQ(written.points, nParticles);
    const auto poly = readVtp(written.file);
    expectSameFields(cloud, poly);
    EXPECT_EQ(poly->GetPointData()->GetArray("periodicCopy"), nullptr);
    EXPECT_EQ(poly->GetPointData()->GetNumberOfArrays(), 7);    // U rho kind origId p F cellIndex
}

TEST(CaseVtkExport, writesCompressedInlineBinaryWithoutAppendedSection)
{
    sph::test::TemporaryCase tc("sphVtkIO-format");
    writeTime(tc.path(), "0", makeCloud(2));

    sph::CaseVtkExport vtk(tc.path(), tc.name(), {});
    const auto written = vtk.write({0, "0"});

    const std::string text = sph::test::readText(written.file);
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
    EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
}

TEST(CaseVtkExport, asciiFileHoldsTheSameValues)
{
    sph::test::TemporaryCase tc("sphVtkIO-ascii");
    const auto cloud = makeCloud(3);
    writeTime(tc.path(), "0", cloud);

    sph::CaseVtkExport::Options opts;
    opts.ascii = true;
    sph::CaseVtkExport vtk(tc.path(), tc.name(), opts);
    const auto written = vtk.write({0, "0"});

    const std::string text = sph::test::readText(written.file);
    EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(text.find("compressor="), std::string::npos);
    expectSameFields(cloud, readVtp(written.file));
}

TEST(CaseVtkExport, writesOneVertexCellPerPoint)
{
    sph::test::TemporaryCase tc("sphVtkIO-vertices");
    writeTime(tc.path(), "0", makeCloud(4));

    sph::CaseVtkExport vtk(tc.path(), tc.name(), {});
    const auto poly = readVtp(vtk.write({0, "0"}).file);

    ASSERT_EQ(poly->GetNumberOfVerts(), vtkIdType(nParticles));
    EXPECT_EQ(poly->GetNumberOfLines(), 0);
    EXPECT_EQ(poly->GetNumberOfPolys(), 0);
    vtkCellArray* verts = poly->GetVerts();
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < verts->GetNumberOfCells(); ++c)
    {
        verts->GetCellAtId(c, ids);
        ASSERT_EQ(ids->GetNumberOfIds(), 1);
        EXPECT_EQ(ids->GetId(0), c);
    }
}

TEST(CaseVtkExport, writesOnlyTheRequestedFields)
{
    sph::test::TemporaryCase tc("sphVtkIO-select");
    writeTime(tc.path(), "0", makeCloud(5));

    sph::CaseVtkExport::Options opts;
    opts.fields = {"rho", "F"};
    sph::CaseVtkExport vtk(tc.path(), tc.name(), opts);
    const auto poly = readVtp(vtk.write({0, "0"}).file);

    vtkPointData* pd = poly->GetPointData();
    EXPECT_EQ(pd->GetNumberOfArrays(), 2);
    EXPECT_NE(pd->GetArray("rho"), nullptr);
    EXPECT_NE(pd->GetArray("F"), nullptr);
}

TEST(CaseVtkExport, unknownFieldErrorListsTheCloudsFields)
{
    sph::test::TemporaryCase tc("sphVtkIO-unknown");
    writeTime(tc.path(), "0", makeCloud(6));

    sph::CaseVtkExport::Options opts;
    opts.fields = {"rhoo"};
    sph::CaseVtkExport vtk(tc.path(), tc.name(), opts);
    const std::string message = errorOf([&] { vtk.write({0, "0"}); });

    EXPECT_NE(message.find("'rhoo'"), std::string::npos) << message;
    EXPECT_NE(message.find("cellIndex"), std::string::npos) << message;
}

TEST(CaseVtkExport, collectionListsEveryTimeWithItsFileAndValue)
{
    sph::test::TemporaryCase tc("sphVtkIO-series");
    const std::vector<std::string> names = {"0", "0.001", "0.0025", "0.01"};
    for (std::size_t i = 0; i < names.size(); ++i) writeTime(tc.path(), names[i], makeCloud(10 + i));

    sph::CaseVtkExport vtk(tc.path(), tc.name(), {});
    for (const auto& t : sph::listTimes(tc.path())) vtk.write(t);
    vtk.writeCollection();

    const auto entries = readPvd(tc.path()/"VTK"/(tc.name() + ".pvd"));
    ASSERT_EQ(entries.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        EXPECT_EQ(entries[i].time, std::stod(names[i]));
        EXPECT_EQ(entries[i].file, tc.name() + "_" + std::to_string(i) + ".vtp");
        expectSameFields(makeCloud(10 + i), readVtp(tc.path()/"VTK"/entries[i].file));
    }
}

TEST(CaseVtkExport, partialExportKeepsIndicesAndMergesTheCollection)
{
    sph::test::TemporaryCase tc("sphVtkIO-partial");
    const std::vector<std::string> names = {"0", "0.1", "0.2"};
    for (std::size_t i = 0; i < names.size(); ++i) writeTime(tc.path(), names[i], makeCloud(20 + i));
    const auto pvd = tc.path()/"VTK"/(tc.name() + ".pvd");

    {
        sph::CaseVtkExport latest(tc.path(), tc.name(), {});
        EXPECT_EQ(latest.write({0.2, "0.2"}).file.filename(), tc.name() + "_2.vtp");
        latest.writeCollection();
    }
    ASSERT_EQ(readPvd(pvd).size(), 1u);

    sph::CaseVtkExport first(tc.path(), tc.name(), {});
    first.write({0, "0"});
    first.write({0.2, "0.2"});      // written again: listed once
    first.writeCollection();

    const auto entries = readPvd(pvd);
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].time, 0.0);
    EXPECT_EQ(entries[0].file, tc.name() + "_0.vtp");
    EXPECT_EQ(entries[1].time, 0.2);
    EXPECT_EQ(entries[1].file, tc.name() + "_2.vtp");
}

TEST(CaseVtkExport, collectionDropsEntriesWhoseFileIsGone)
{
    sph::test::TemporaryCase tc("sphVtkIO-gone");
    writeTime(tc.path(), "0", makeCloud(25));
    writeTime(tc.path(), "1", makeCloud(26));
    const auto pvd = tc.path()/"VTK"/(tc.name() + ".pvd");
    {
        sph::CaseVtkExport all(tc.path(), tc.name(), {});
        for (const auto& t : sph::listTimes(tc.path())) all.write(t);
        all.writeCollection();
    }
    ASSERT_EQ(readPvd(pvd).size(), 2u);
    fs::remove(tc.path()/"VTK"/(tc.name() + "_0.vtp"));

    sph::CaseVtkExport latest(tc.path(), tc.name(), {});
    latest.write({1, "1"});
    latest.writeCollection();

    const auto entries = readPvd(pvd);
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].file, tc.name() + "_1.vtp");
}

TEST(CaseVtkExport, rejectsACorruptCollection)
{
    sph::test::TemporaryCase tc("sphVtkIO-corrupt");
    writeTime(tc.path(), "0", makeCloud(30));
    sph::test::writeText(tc.path()/"VTK"/(tc.name() + ".pvd"), "not xml\n");

    const std::string message =
        errorOf([&] { sph::CaseVtkExport(tc.path(), tc.name(), {}); });
    EXPECT_NE(message.find(tc.name() + ".pvd"), std::string::npos) << message;
}


TEST(PeriodicCopies, fullCircleRotatesPositionsAndEveryVectorField)
{
    sph::test::TemporaryCase tc("sphVtkIO-fullCircle");
    const auto cloud = makeCloud(40);
    writeTime(tc.path(), "0", cloud);
    const sph::Vector3 axis(0.3, -0.2, 1.0);
    const sph::Vector3 centre(0.5, -1.5, 2.0);
    const double angle = 45;
    writeSphProperties(tc.path(), rotationalPeriodic("0.3 -0.2 1", "0.5 -1.5 2", angle));

    sph::CaseVtkExport::Options opts;
    opts.copies = sph::CaseVtkExport::Copies::fullCircle;
    sph::CaseVtkExport vtk(tc.path(), tc.name(), opts);
    const auto written = vtk.write({0, "0"});

    const int sectors = 8;
    EXPECT_EQ(written.copies, sectors - 1);
    EXPECT_EQ(written.points, nParticles*sectors);
    const auto poly = readVtp(written.file);
    ASSERT_EQ(poly->GetNumberOfPoints(), vtkIdType(nParticles*sectors));
    ASSERT_EQ(poly->GetNumberOfVerts(), vtkIdType(nParticles*sectors));

    vtkPointData* pd = poly->GetPointData();
    auto* isCopy = vtkUnsignedCharArray::SafeDownCast(pd->GetArray("periodicCopy"));
    auto* copyIndex = vtkIntArray::SafeDownCast(pd->GetArray("copyIndex"));
    ASSERT_NE(isCopy, nullptr);
    ASSERT_NE(copyIndex, nullptr);
    vtkDataArray* U = pd->GetArray("U");
    vtkDataArray* F = pd->GetArray("F");
    vtkDataArray* rho = pd->GetArray("rho");
    auto* origId = vtkIntArray::SafeDownCast(pd->GetArray("origId"));

    const double tol = 1e-12;
    for (int k = 0; k < sectors; ++k)
    {
        for (std::size_t i = 0; i < nParticles; ++i)
        {
            const vtkIdType id = vtkIdType(k*nParticles + i);
            const double a = k*angle;
            EXPECT_EQ(isCopy->GetValue(id), k > 0 ? 1 : 0);
            EXPECT_EQ(copyIndex->GetValue(id), k);
            EXPECT_LT((pointOf(poly, id)
                     - (centre + rodrigues(cloud.positions[i] - centre, axis, a))).norm(), tol)
                << "copy " << k << " particle " << i;
            EXPECT_LT((tupleOf(U, id) - rodrigues(cloud.U[i], axis, a)).norm(), tol);
            EXPECT_LT((tupleOf(F, id) - rodrigues(cloud.vectorField("F")[i], axis, a)).norm(), tol);
            EXPECT_EQ(rho->GetTuple1(id), cloud.rho[i]);
            EXPECT_EQ(origId->GetValue(id), cloud.origId[i]);
        }
    }
}

TEST(PeriodicCopies, computedParticlesAreWrittenUnchanged)
{
    sph::test::TemporaryCase tc("sphVtkIO-unchanged");
    const auto cloud = makeCloud(41);
    writeTime(tc.path(), "0", cloud);
    writeSphProperties(tc.path(), rotationalPeriodic("0 0 1", "0 0 0", 9));

    sph::CaseVtkExport::Options opts;
    opts.copies = sph::CaseVtkExport::Copies::fullCircle;
    sph::CaseVtkExport vtk(tc.path(), tc.name(), opts);
    const auto poly = readVtp(vtk.write({0, "0"}).file);

    ASSERT_EQ(poly->GetNumberOfPoints(), vtkIdType(nParticles*40));
    for (std::size_t i = 0; i < nParticles; ++i)
    {
        EXPECT_EQ(pointOf(poly, vtkIdType(i)), cloud.positions[i]);
        EXPECT_EQ(tupleOf(poly->GetPointData()->GetArray("U"), vtkIdType(i)), cloud.U[i]);
    }
}

TEST(PeriodicCopies, fillAngleTakesTheSectorsThatCoverIt)
{
    sph::test::TemporaryCase tc("sphVtkIO-fill");
    writeTime(tc.path(), "0", makeCloud(42));
    writeSphProperties(tc.path(), rotationalPeriodic("0 0 1", "0 0 0", 9));

    for (const auto& [fill, sectors] : std::vector<std::pair<double, int>>{
             {90, 10}, {100, 12}, {9, 1}, {5, 1}, {360, 40}})
    {
        sph::CaseVtkExport::Options opts;
        opts.copies = sph::CaseVtkExport::Copies::fillAngle;
        opts.fillAngle = fill;
        sph::CaseVtkExport vtk(tc.path(), tc.name(), opts);
        const auto written = vtk.write({0, "0"});
        EXPECT_EQ(written.points, nParticles*sectors) << "fill " << fill;
        EXPECT_EQ(readVtp(written.file)->GetNumberOfPoints(), vtkIdType(nParticles*sectors));
    }
}

TEST(PeriodicCopies, fullCircleNeedsAnAngleThatDivides360)
{
    sph::test::TemporaryCase tc("sphVtkIO-divides");
    writeTime(tc.path(), "0", makeCloud(43));
    writeSphProperties(tc.path(), rotationalPeriodic("0 0 1", "0 0 0", 7));

    sph::CaseVtkExport::Options opts;
    opts.copies = sph::CaseVtkExport::Copies::fullCircle;
    const std::string message =
        errorOf([&] { sph::CaseVtkExport(tc.path(), tc.name(), opts); });

    EXPECT_NE(message.find("sphProperties"), std::string::npos) << message;
    EXPECT_NE(message.find("rotationAngle"), std::string::npos) << message;
    EXPECT_NE(message.find("360"), std::string::npos) << message;
}

TEST(PeriodicCopies, needARotationalPeriodicEntry)
{
    sph::test::TemporaryCase tc("sphVtkIO-translational");
    writeTime(tc.path(), "0", makeCloud(44));
    sph::CaseVtkExport::Options opts;
    opts.copies = sph::CaseVtkExport::Copies::fullCircle;

    writeSphProperties(tc.path(),
        "periodic { sides { transformType translational; separationVector (1 0 0); } }\n");
    const std::string translational =
        errorOf([&] { sph::CaseVtkExport(tc.path(), tc.name(), opts); });
    EXPECT_NE(translational.find("sphProperties"), std::string::npos) << translational;
    EXPECT_NE(translational.find("rotational"), std::string::npos) << translational;

    writeSphProperties(tc.path(), "motion { omega 10; }\n");
    const std::string missing =
        errorOf([&] { sph::CaseVtkExport(tc.path(), tc.name(), opts); });
    EXPECT_NE(missing.find("sphProperties"), std::string::npos) << missing;
    EXPECT_NE(missing.find("periodic"), std::string::npos) << missing;

    fs::remove(tc.path()/"constant"/"sphProperties");
    const std::string noFile =
        errorOf([&] { sph::CaseVtkExport(tc.path(), tc.name(), opts); });
    EXPECT_NE(noFile.find("sphProperties"), std::string::npos) << noFile;
}

TEST(PeriodicCopies, noCopiesWithoutTheOptionEvenInASectorCase)
{
    sph::test::TemporaryCase tc("sphVtkIO-noCopies");
    writeTime(tc.path(), "0", makeCloud(45));
    writeSphProperties(tc.path(), rotationalPeriodic("0 0 1", "0 0 0", 9));

    sph::CaseVtkExport vtk(tc.path(), tc.name(), {});
    const auto poly = readVtp(vtk.write({0, "0"}).file);
    EXPECT_EQ(poly->GetNumberOfPoints(), vtkIdType(nParticles));
    EXPECT_EQ(poly->GetPointData()->GetArray("copyIndex"), nullptr);
}

TEST(CaseVtkExport, timesWithoutFoldersAndRemovedFoldersMoveNoName)
{
    // A solve's export: a time between two written ones has no folder, and
    // purgeWrite removes folders behind the run; the times listed keep
    // their names and the new ones take the next.
    sph::test::TemporaryCase tc("sphVtkIO-solve");
    writeTime(tc.path(), "0", makeCloud(50));
    const auto pvd = tc.path()/"VTK"/(tc.name() + ".pvd");

    sph::CaseVtkExport vtk(tc.path(), tc.name(), {});
    EXPECT_EQ(vtk.write(makeCloud(51), {0.5, "0.5"}).file.filename(), tc.name() + "_1.vtp");
    writeTime(tc.path(), "1", makeCloud(52));
    EXPECT_EQ(vtk.write({1, "1"}).file.filename(), tc.name() + "_2.vtp");
    vtk.writeCollection();
    fs::remove_all(tc.path()/"1");
    writeTime(tc.path(), "2", makeCloud(53));
    EXPECT_EQ(vtk.write({2, "2"}).file.filename(), tc.name() + "_3.vtp");
    vtk.writeCollection();

    const auto entries = readPvd(pvd);
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_EQ(entries[0].time, 0.5);
    expectSameFields(makeCloud(51), readVtp(tc.path()/"VTK"/entries[0].file));
    EXPECT_EQ(entries[2].file, tc.name() + "_3.vtp");

    // A later export of the folders left keeps to those names.
    sph::CaseVtkExport again(tc.path(), tc.name(), {});
    EXPECT_EQ(again.write({0, "0"}).file.filename(), tc.name() + "_0.vtp");
    EXPECT_EQ(again.write({2, "2"}).file.filename(), tc.name() + "_3.vtp");
}
