#include "vtkIO/VtpWriter.hpp"

#include "core/error/error.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <type_traits>

using namespace sph;

extern "C" std::size_t sphWriteVtp
(
    const ParticleCloud& cloud,
    const std::filesystem::path& file,
    const std::vector<std::string>& fields,
    const std::vector<SectorRotation::Copy>& motions,
    bool markCopies,
    bool ascii
)
{
    const vtkIdType n = vtkIdType(cloud.size());
    const vtkIdType total = n*vtkIdType(motions.size());

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(total);
    for (std::size_t k = 0; k < motions.size(); ++k)
    {
        for (vtkIdType i = 0; i < n; ++i)
        {
            const Vector3 x = motions[k].point(cloud.positions[i]);
            points->SetPoint(vtkIdType(k)*n + i, x.data());
        }
    }

    vtkNew<vtkCellArray> vertices;
    vertices->AllocateExact(total, total);
    for (vtkIdType id = 0; id < total; ++id)
    {
        vertices->InsertNextCell(1, &id);
    }

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(vertices);
    vtkPointData* pointData = poly->GetPointData();

    cloud.forEachField([&](const std::string& name, const auto& values)
    {
        if (std::find(fields.begin(), fields.end(), name) == fields.end()) return;

        using Value = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<Value, Vector3>)
        {
            vtkNew<vtkDoubleArray> array;
            array->SetName(name.c_str());
            array->SetNumberOfComponents(3);
            array->SetNumberOfTuples(total);
            for (std::size_t k = 0; k < motions.size(); ++k)
            {
                for (vtkIdType i = 0; i < n; ++i)
                {
                    const Vector3 v = motions[k].vector(values[i]);
                    array->SetTypedTuple(vtkIdType(k)*n + i, v.data());
                }
            }
            pointData->AddArray(array);
        }
        else if constexpr (std::is_same_v<Value, scalar>)
        {
            vtkNew<vtkDoubleArray> array;
            array->SetName(name.c_str());
            array->SetNumberOfTuples(total);
            for (vtkIdType id = 0; id < total; ++id)
            {
                array->SetValue(id, values[id % n]);
            }
            pointData->AddArray(array);
        }
        else
        {
            // label and ParticleKind fields
            vtkNew<vtkIntArray> array;
            array->SetName(name.c_str());
            array->SetNumberOfTuples(total);
            for (vtkIdType id = 0; id < total; ++id)
            {
                array->SetValue(id, int(values[id % n]));
            }
            pointData->AddArray(array);
        }
    });

    if (markCopies)
    {
        vtkNew<vtkUnsignedCharArray> isCopy;
        isCopy->SetName("periodicCopy");
        isCopy->SetNumberOfTuples(total);
        vtkNew<vtkIntArray> copyIndex;
        copyIndex->SetName("copyIndex");
        copyIndex->SetNumberOfTuples(total);
        for (vtkIdType id = 0; id < total; ++id)
        {
            const int k = int(id/n);
            isCopy->SetValue(id, k > 0 ? 1 : 0);
            copyIndex->SetValue(id, k);
        }
        pointData->AddArray(isCopy);
        pointData->AddArray(copyIndex);
    }

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.string().c_str());
    writer->SetInputData(poly);
    writer->SetHeaderTypeToUInt64();
    if (ascii)
    {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone();
    }
    else
    {
        // Inline binary (base64 inside each DataArray), not an appended
        // section: with the expat of Debian 12's security updates (reparse
        // deferral, expat >= 2.6 behaviour) the readers of VTK 9.2 and
        // ParaView 5.11 reject any AppendedData section, raw or base64
        // ("not well-formed", "junk after document element").
        writer->SetDataModeToBinary();
        writer->SetCompressorTypeToZLib();
    }
    if (writer->Write() != 1)
    {
        throw Error("vtkXMLPolyDataWriter could not write " + file.string());
    }
    return std::size_t(total);
}
