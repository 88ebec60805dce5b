#include "vtkIO/CaseVtkExport.hpp"

#include "core/io/FieldIO.hpp"

#include <algorithm>

namespace sph
{

CaseVtkExport::CaseVtkExport(const std::filesystem::path& caseDir,
                             const std::string& caseName,
                             const Options& opts)
:
    caseDir_(caseDir),
    caseName_(caseName),
    opts_(opts),
    vtkDir_(caseDir/opts.directory)
{
    loadVtpWriter();
    vtpOptions_.fields = opts.fields;
    vtpOptions_.ascii = opts.ascii;
    if (opts.copies != Copies::none)
    {
        const SectorRotation rotation = SectorRotation::fromCase(caseDir);
        const int copies = opts.copies == Copies::fullCircle
            ? rotation.copiesForFullCircle()
            : rotation.copiesToFill(opts.fillAngle);
        vtpOptions_.periodic = PeriodicCopies{rotation, copies};
    }
    collection_ = PvdCollection::read(collectionFile());
}

std::filesystem::path CaseVtkExport::collectionFile() const
{
    return vtkDir_/(caseName_ + ".pvd");
}

std::size_t CaseVtkExport::indexOf(const TimeInstant& time) const
{
    std::vector<double> times{time.value};
    for (const TimeInstant& t : listTimes(caseDir_)) times.push_back(t.value);
    for (const PvdCollection::DataSet& d : collection_.dataSets()) times.push_back(d.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return std::size_t(std::lower_bound(times.begin(), times.end(), time.value) - times.begin());
}

CaseVtkExport::Written CaseVtkExport::write(const TimeInstant& time)
{
    return write(readCloudFields(cloudPath(caseDir_, time.name, opts_.cloud)), time);
}

CaseVtkExport::Written CaseVtkExport::write(const ParticleCloud& cloud, const TimeInstant& time)
{
    std::filesystem::create_directories(vtkDir_);
    const std::string fileName =
        caseName_ + "_" + std::to_string(indexOf(time)) + ".vtp";
    const std::filesystem::path file = vtkDir_/fileName;

    const std::size_t points = writeCloudVtp(cloud, file, vtpOptions_);
    collection_.add(time.value, fileName);

    return Written{file, cloud.size(), points,
                   vtpOptions_.periodic ? vtpOptions_.periodic->copies : 0};
}

void CaseVtkExport::writeCollection()
{
    std::filesystem::create_directories(vtkDir_);
    collection_.write(collectionFile());
}

} // namespace sph
