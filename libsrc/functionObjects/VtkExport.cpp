// vtkExport: the particle cloud as VTK files for ParaView, as OpenFOAM's
// foamToVTK (vtkIO/CaseVtkExport.hpp): per time VTK/<case>_<index>.vtp
// and the series VTK/<case>.pvd, rewritten (a temporary file renamed) at
// every time, so that ParaView opens it while a solve goes on and a run
// that stops leaves a valid one. An object named other than vtkExport
// writes into VTK/<name>/, so two exports of a case keep apart.
// At a written time, fields that objects before it in `functions` added to
// the time folder (ligamentCount's structure) are read back from it; at
// other times the particles in memory are exported.
//
//     fields          (U rho);    // default: every field
//     periodicCopies  yes;        // the rotated copies that fill the full circle
//     fillAngle       36;         // [deg] instead: those that fill this angle
//     format          binary;     // binary (ZLib compressed) | ascii (for debugging)

#include "core/io/FieldIO.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "vtkIO/CaseVtkExport.hpp"

#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

class VtkExport final : public FunctionObject
{
public:
    static constexpr const char* typeName = "vtkExport";

    VtkExport(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        vtk_(caseDir(), caseDir().filename().string(), readOptions(dict))
    {}

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool written) override
    {
        const fs::path cloudDir = cloudPath(caseDir(), t.name, context().cloudName);
        const CaseVtkExport::Written w = written && folderHasMore(cloud, cloudDir)
                                       ? vtk_.write(t) : vtk_.write(cloud, t);
        vtk_.writeCollection();

        std::cout << name() << ": " << w.particles << " particles";
        if (w.copies > 0)
        {
            std::cout << " + " << w.copies << " periodic copies = " << w.points << " points";
        }
        std::cout << "\n    writing " << fs::relative(w.file, caseDir()).string() << " and "
                  << fs::relative(vtk_.collectionFile(), caseDir()).string() << "\n";
    }

private:
    CaseVtkExport vtk_;

    CaseVtkExport::Options readOptions(const Dictionary& dict) const
    {
        CaseVtkExport::Options opts;
        opts.cloud = context().cloudName;
        opts.directory = name() == typeName ? fs::path("VTK") : fs::path("VTK")/name();
        if (dict.found("fields"))
        {
            opts.fields = dict.get<std::vector<std::string>>("fields");
            if (opts.fields.empty())
            {
                dict.fail("fields", "expected a list of field names such as (U rho), found ()");
            }
        }
        opts.ascii = dict.getWord("format", {"binary", "ascii"}, "binary") == "ascii";
        if (dict.getOrDefault<bool>("periodicCopies", false))
        {
            opts.copies = CaseVtkExport::Copies::fullCircle;
        }
        if (dict.found("fillAngle"))
        {
            opts.copies = CaseVtkExport::Copies::fillAngle;
            opts.fillAngle = dict.get<double>("fillAngle");
            if (!(opts.fillAngle > 0 && opts.fillAngle <= 360))
            {
                std::ostringstream msg;
                msg << "expected an angle in (0, 360] degrees, found " << opts.fillAngle;
                dict.fail("fillAngle", msg.str());
            }
        }
        return opts;
    }

    // Whether the folder holds a field the cloud has not: one an object
    // before this one wrote into it.
    static bool folderHasMore(const ParticleCloud& cloud, const fs::path& cloudDir)
    {
        for (const fs::directory_entry& entry : fs::directory_iterator(cloudDir))
        {
            const std::string file = entry.path().filename().string();
            if (file.front() != '.' && !cloud.hasField(file)) return true;
        }
        return false;
    }
};

const FunctionObject::Selection::Add<VtkExport> addVtkExport;

} // namespace functionObjects
} // namespace sph
