/*---------------------------------------------------------------------------*\
Application
    ligamentCount

Description
    Ligaments and drops of the liquid flying off a rotating disk, for each
    selected time: the ligaments in the analysis window (the paper's
    Fig. 3), the drops and their sizes. The rules (attached structures,
    the cut radius, the window and its periodic copies, the drop
    diameters) are in libsrc/post/ligaments/LigamentCount.hpp.

    Writes, with t0 the first selected time,
        postProcessing/ligamentCount/<t0>/ligamentCount.dat
            Time tOverT ligamentsInWindow ligamentsInSector drops
            meanDiameter sauterDiameter
    and for each time t
        postProcessing/ligamentCount/<t>/drops.dat         one row per drop
        postProcessing/ligamentCount/<t>/ligaments.dat     one row per ligament
        postProcessing/ligamentCount/<t>/dropSizeHistogram.dat
    With writeFields yes, the particle fields `structure` and
    `structureType` go into each time's cloud folder, so vtkExport and
    ParaView's OpenFOAM reader colour the particles by structure.

Usage
    \verbatim
    ligamentCount [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
    \endverbatim

    system/ligamentCountDict (see LigamentCount.hpp for every entry):
    \verbatim
    rpm             2500;
    windowAngle     36;         // [deg]
    writeFields     yes;
    \endverbatim
    l0 is the particleSpacing of constant/sphProperties, the sector its
    `periodic` rotation; the fields' format is controlDict's writeFormat.
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"
#include "post/ligaments/LigamentCount.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

sph::LigamentCountSettings readSettings(const sph::Application& app)
{
    const fs::path caseDir = app.casePath();
    const sph::CaseConstants constants = sph::readCaseConstants(caseDir);
    const fs::path dictFile = caseDir/"system"/"ligamentCountDict";
    if (!fs::exists(dictFile))
    {
        throw sph::Error("ligamentCount needs " + dictFile.string()
                         + " (at least: rpm, the disk speed)");
    }
    const sph::Dictionary dict = sph::Dictionary::fromFile(dictFile);
    const sph::Dictionary sphProperties =
        sph::Dictionary::fromFile(caseDir/"constant"/"sphProperties");
    const sph::LigamentCountSettings s =
        sph::LigamentCountSettings::read(dict, sphProperties, constants.l0);
    sph::reportUnused(dict);
    return s;
}

sph::WriteOptions writeOptions(const fs::path& caseDir)
{
    const fs::path controlDict = caseDir/"system"/"controlDict";
    if (!fs::exists(controlDict)) return sph::WriteOptions();
    return sph::WriteOptions::fromControlDict(sph::Dictionary::fromFile(controlDict));
}

void writeTimeTables(const fs::path& caseDir, const std::string& timeName,
                     const sph::StructureCount& r, const sph::LigamentCountSettings& s)
{
    sph::PostProcessingFile drops(caseDir, "ligamentCount", timeName, "drops.dat",
        {"drop", "particles", "diameter", "x", "y", "z", "radius", "angle"});
    drops.comment("drops: structures with no particle on the disk (r <= R) and at least "
                  + std::to_string(s.minDropParticles) + " particles;"
                  " diameter (6 N l0^3/pi)^(1/3) [m]; centroid [m], its radius [m]"
                  " and angle [deg]");
    for (std::size_t d = 0; d < r.drops.size(); ++d)
    {
        const sph::Drop& drop = r.drops[d];
        drops.row({double(r.ligaments.size() + d + 1), double(drop.particles), drop.diameter,
                   drop.centroid.x(), drop.centroid.y(), drop.centroid.z(),
                   drop.radius, drop.angle});
    }
    drops.close();

    sph::PostProcessingFile ligaments(caseDir, "ligamentCount", timeName, "ligaments.dat",
        {"ligament", "particles", "rootAngle", "protrusion"});
    ligaments.comment("ligaments: attached clusters beyond R_cut = "
                      + sph::formatFixed(r.cutRadius*1e3, 3) + " mm; root angle [deg];"
                      " protrusion = tip radius - R [m], R = "
                      + sph::formatFixed(r.rimRadius*1e3, 3) + " mm");
    for (std::size_t L = 0; L < r.ligaments.size(); ++L)
    {
        const sph::Ligament& lig = r.ligaments[L];
        ligaments.row({double(L + 1), double(lig.particles), lig.rootAngle, lig.protrusion});
    }
    ligaments.close();

    sph::PostProcessingFile histogram(caseDir, "ligamentCount", timeName,
        "dropSizeHistogram.dat", {"dLow", "dHigh", "dMid", "drops"});
    histogram.comment("drop equivalent diameters [m]; "
                      + std::to_string(r.histogram.beyond) + " drops larger than "
                      + sph::formatFixed(s.histogramMaxDiameter, 2) + " l0 not binned");
    for (std::size_t k = 0; k < r.histogram.counts.size(); ++k)
    {
        const double lo = r.histogram.edges[k], hi = r.histogram.edges[k + 1];
        histogram.row({lo, hi, 0.5*(lo + hi), double(r.histogram.counts[k])});
    }
    histogram.close();
}

void run(sph::Application& app)
{
    const sph::LigamentCountSettings s = readSettings(app);
    const auto times = app.selectedTimes();
    const std::string cloudName = app.cloudName();
    const sph::WriteOptions fieldFormat = writeOptions(app.casePath());
    const double period = 60/s.rpm;
    sph::LigamentCounter counter(s);

    std::ostringstream sector;
    sector << (s.periodic ? "sector of " + sph::formatFixed(s.sectorAngle, 4)
                            + " deg, linked across its periodic sides"
                          : std::string("no rotational periodicity (full circle)"));
    std::cout << "Ligament count: l0 = " << s.l0 << " m, " << sector.str() << "\n"
              << "    linking length " << s.linkingLength << " l0, cut "
              << s.cutDistance << " l0 beyond the rim, ligaments longer than "
              << s.minLength << " l0, drops of >= " << s.minDropParticles << " particles\n"
              << "    window " << s.windowAngle << " deg from " << s.windowStart
              << " deg, T = 60/rpm = " << period << " s\n\n";

    sph::PostProcessingFile dat(app.casePath(), "ligamentCount", times.front().name,
        "ligamentCount.dat",
        {"Time", "tOverT", "ligamentsInWindow", "ligamentsInSector", "drops",
         "meanDiameter", "sauterDiameter"});
    dat.comment(sector.str() + "; window " + sph::formatFixed(s.windowAngle, 3)
                + " deg from " + sph::formatFixed(s.windowStart, 3) + " deg (periodic"
                " copies counted); T = 60/rpm, rpm = " + sph::formatFixed(s.rpm, 3));
    dat.comment("linking length " + sph::formatFixed(s.linkingLength, 3) + " l0, cut "
                + sph::formatFixed(s.cutDistance, 3) + " l0 beyond the rim, ligament tip > "
                + sph::formatFixed(s.minLength, 3) + " l0 beyond the cut, drops >= "
                + std::to_string(s.minDropParticles) + " particles; l0 = "
                + sph::formatFixed(s.l0*1e6, 3) + " um");
    dat.comment("diameters [m]: mean d10 and Sauter d32 of the drops (nan: no drop)");

    for (const sph::TimeInstant& t : times)
    {
        const auto start = std::chrono::steady_clock::now();
        const fs::path cloudDir = sph::cloudPath(app.casePath(), t.name, cloudName);
        const sph::ParticleCloud cloud = sph::readCloudFields(cloudDir);
        const double readSeconds = std::chrono::duration<double>(
            std::chrono::steady_clock::now() - start).count();
        const sph::StructureCount& r = counter.analyse(cloud);

        dat.row({t.value, t.value/period, double(r.ligamentsInWindow),
                 double(r.ligaments.size()), double(r.drops.size()),
                 r.meanDiameter, r.sauterDiameter});
        writeTimeTables(app.casePath(), t.name, r, s);
        if (s.writeFields)
        {
            const std::string location = t.name + "/lagrangian/" + cloudName;
            sph::writeLabelField(r.structure, cloudDir, "structure", location, fieldFormat);
            sph::writeLabelField(r.structureType, cloudDir, "structureType", location,
                                 fieldFormat);
        }
        const double seconds = std::chrono::duration<double>(
            std::chrono::steady_clock::now() - start).count();

        std::cout << "Time = " << t.name << "    t/T = " << sph::formatFixed(t.value/period, 4)
                  << "\n    ligaments: " << r.ligaments.size() << " in the sector, "
                  << r.ligamentsInWindow << " in the window"
                  << "\n    drops: " << r.drops.size();
        if (!r.drops.empty())
        {
            std::cout << ", d10 = " << sph::formatFixed(r.meanDiameter*1e6, 1)
                      << " um, d32 = " << sph::formatFixed(r.sauterDiameter*1e6, 1) << " um";
        }
        std::cout << "\n    liquid particles: " << r.liquidParticles << " (film "
                  << r.filmParticles << ", stray " << r.strayParticles << " in "
                  << r.strayStructures << " structures); rim R = "
                  << sph::formatFixed(r.rimRadius*1e3, 3) << " mm, cut R_cut = "
                  << sph::formatFixed(r.cutRadius*1e3, 3) << " mm"
                  << "\n    " << cloud.size() << " particles in "
                  << sph::formatFixed(seconds, 3) << " s (read "
                  << sph::formatFixed(readSeconds, 3) << " s, clustering "
                  << sph::formatFixed(counter.clusteringSeconds(), 3) << " s)"
                  << (s.writeFields ? "; wrote structure, structureType" : "") << "\n";
    }
    dat.close();
    std::cout << "\nwriting " << fs::relative(dat.path(), app.casePath()).string() << "\n";
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("ligamentCount",
        "Ligaments and drops of the liquid off a rotating disk:"
        " postProcessing/ligamentCount/<t0>/ligamentCount.dat and per-time drop sizes");
    app.addTimeOptions();
    app.addCloudOption();
    return app.run(argc, argv, run);
}
