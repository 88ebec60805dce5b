/*---------------------------------------------------------------------------*\
Description
    The export of a case's particle cloud to VTK, time by time, as
    OpenFOAM's foamToVTK does for a mesh:
        VTK/<case>_<index>.vtp   one per time (see CloudVtp)
        VTK/<case>.pvd           the series, with physical times

    index is the position of the time among the case's time folders and
    the times the .pvd already lists, so the files of a partial export
    (-latestTime, -time) keep the names a full export gives them, the .pvd
    merges with what an earlier export wrote, and during a solve neither a
    time without a folder nor a folder purgeWrite removes moves the names
    of the others.

    Periodic copies come from constant/sphProperties (see SectorRotation):
    the full circle, or a chosen angle.

Usage
    \verbatim
    sph::CaseVtkExport::Options opts;
    opts.fields = {"U", "rho"};
    opts.copies = sph::CaseVtkExport::Copies::fullCircle;
    sph::CaseVtkExport vtk(casePath, caseName, opts);
    for (const auto& t : times) { const auto w = vtk.write(t); ... }
    vtk.writeCollection();
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/time/TimeName.hpp"
#include "vtkIO/CloudVtp.hpp"
#include "vtkIO/PvdCollection.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

class CaseVtkExport
{
public:
    enum class Copies { none, fullCircle, fillAngle };

    struct Options
    {
        std::string cloud = "particles";
        std::vector<std::string> fields;     // empty: every field
        bool ascii = false;
        Copies copies = Copies::none;
        double fillAngle = 360;              // [deg], for Copies::fillAngle
        std::filesystem::path directory = "VTK";    // relative to the case
    };

    //- What one write() produced.
    struct Written
    {
        std::filesystem::path file;
        std::size_t particles;
        std::size_t points;
        int copies;
    };

    //- Reads the .pvd already written and, if copies are asked for, the
    //  case's periodic rotation (sph::Error/IOError if it has none, or if the
    //  sector angle does not divide the full circle).
    CaseVtkExport(const std::filesystem::path& caseDir,
                  const std::string& caseName,
                  const Options& opts);

    //- <case>/VTK (Options::directory)
    const std::filesystem::path& directory() const { return vtkDir_; }
    //- <case>/VTK/<case>.pvd
    std::filesystem::path collectionFile() const;

    //- Export the cloud of one time folder of the case.
    Written write(const TimeInstant& time);

    //- Export a cloud at time (whose folder need not exist).
    Written write(const ParticleCloud& cloud, const TimeInstant& time);

    //- Write the .pvd: the earlier entries merged with those written here.
    void writeCollection();

private:
    std::filesystem::path caseDir_;
    std::string caseName_;
    Options opts_;
    std::filesystem::path vtkDir_;
    VtpWriteOptions vtpOptions_;
    PvdCollection collection_;

    //- The time's index (see above); the folders are listed again at each
    //  call since a solve writes them as it goes.
    std::size_t indexOf(const TimeInstant& time) const;
};

} // namespace sph
