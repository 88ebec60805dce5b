// ligamentCount: the ligaments in the analysis window, the drops and their
// sizes, of the liquid flying off a rotating disk (the rules are in
// post/ligaments/LigamentCount.hpp, the entries too). Writes, with t0 the
// first time it runs at,
//     postProcessing/<name>/<t0>/ligamentCount.dat
//         Time tOverT ligamentsInWindow ligamentsInSector drops meanDiameter
//         sauterDiameter
// and per time postProcessing/<name>/<t>/{drops,ligaments,dropSizeHistogram}.dat;
// with writeFields yes, the particle fields structure and structureType
// go into each written time's cloud folder (ParaView colours by them).

#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "post/ligaments/LigamentCount.hpp"
#include "sph/case/CaseConstants.hpp"

#include <chrono>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

class LigamentCount final : public FunctionObject
{
public:
    static constexpr const char* typeName = "ligamentCount";

    LigamentCount(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        settings_(readSettings(dict)),
        counter_(settings_),
        period_(60/settings_.rpm),
        dat_(caseDir(), name, context.startTime, "ligamentCount.dat",
             {"Time", "tOverT", "ligamentsInWindow", "ligamentsInSector", "drops",
              "meanDiameter", "sauterDiameter"}, 8, PostProcessingFile::Writing::rowByRow)
    {
        const LigamentCountSettings& s = settings_;
        const std::string sector = s.periodic
            ? "sector of " + formatFixed(s.sectorAngle, 4) + " deg, linked across its periodic sides"
            : std::string("no rotational periodicity (full circle)");
        std::cout << "Ligament count: l0 = " << s.l0 << " m, " << sector << "\n"
                  << "    linking length " << s.linkingLength << " l0, cut "
                  << s.cutDistance << " l0 beyond the rim, ligaments longer than "
                  << s.minLength << " l0, drops of >= " << s.minDropParticles << " particles\n"
                  << "    window " << s.windowAngle << " deg from " << s.windowStart
                  << " deg, T = 60/rpm = " << period_ << " s\n\n";

        dat_.comment(sector + "; window " + formatFixed(s.windowAngle, 3) + " deg from "
                     + formatFixed(s.windowStart, 3) + " deg (periodic copies counted);"
                     " T = 60/rpm, rpm = " + formatFixed(s.rpm, 3));
        dat_.comment("linking length " + formatFixed(s.linkingLength, 3) + " l0, cut "
                     + formatFixed(s.cutDistance, 3) + " l0 beyond the rim, ligament tip > "
                     + formatFixed(s.minLength, 3) + " l0 beyond the cut, drops >= "
                     + std::to_string(s.minDropParticles) + " particles; l0 = "
                     + formatFixed(s.l0*1e6, 3) + " um");
        dat_.comment("diameters [m]: mean d10 and Sauter d32 of the drops (nan: no drop)");
    }

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool written) override
    {
        const auto start = std::chrono::steady_clock::now();
        const StructureCount& r = counter_.analyse(cloud);

        // The time's own tables first: a time that fails leaves no row.
        writeTimeTables(t.name, r);
        dat_.row({t.value, t.value/period_, double(r.ligamentsInWindow),
                  double(r.ligaments.size()), double(r.drops.size()),
                  r.meanDiameter, r.sauterDiameter});
        const bool writeFields = settings_.writeFields && written;
        if (writeFields)
        {
            const fs::path cloudDir = cloudPath(caseDir(), t.name, context().cloudName);
            const std::string location = t.name + "/lagrangian/" + context().cloudName;
            writeLabelField(r.structure, cloudDir, "structure", location, context().fieldFormat);
            writeLabelField(r.structureType, cloudDir, "structureType", location,
                            context().fieldFormat);
        }
        const double seconds = std::chrono::duration<double>(
            std::chrono::steady_clock::now() - start).count();

        std::cout << name() << ": t/T = " << formatFixed(t.value/period_, 4)
                  << "\n    ligaments: " << r.ligaments.size() << " in the sector, "
                  << r.ligamentsInWindow << " in the window"
                  << "\n    drops: " << r.drops.size();
        if (!r.drops.empty())
        {
            std::cout << ", d10 = " << formatFixed(r.meanDiameter*1e6, 1)
                      << " um, d32 = " << formatFixed(r.sauterDiameter*1e6, 1) << " um";
        }
        std::cout << "\n    liquid particles: " << r.liquidParticles << " (film "
                  << r.filmParticles << ", stray " << r.strayParticles << " in "
                  << r.strayStructures << " structures); rim R = "
                  << formatFixed(r.rimRadius*1e3, 3) << " mm, cut R_cut = "
                  << formatFixed(r.cutRadius*1e3, 3) << " mm"
                  << "\n    " << cloud.size() << " particles in " << formatFixed(seconds, 3)
                  << " s (clustering " << formatFixed(counter_.clusteringSeconds(), 3) << " s)"
                  << (writeFields ? "; wrote structure, structureType" : "") << "\n";
    }

    void end() override
    {
        dat_.close();
        std::cout << "\nwriting " << fs::relative(dat_.path(), caseDir()).string() << "\n";
    }

private:
    LigamentCountSettings settings_;
    LigamentCounter counter_;
    double period_;
    PostProcessingFile dat_;

    LigamentCountSettings readSettings(const Dictionary& dict) const
    {
        const CaseConstants constants = readCaseConstants(caseDir());
        const Dictionary sphProperties =
            Dictionary::fromFile(caseDir()/"constant"/"sphProperties");
        std::optional<scalar> diskRpm;
        if (constants.disk) diskRpm = constants.disk->omega*60/(2*pi);
        return LigamentCountSettings::read(dict, sphProperties, constants.l0, diskRpm);
    }

    void writeTimeTables(const std::string& timeName, const StructureCount& r) const
    {
        const LigamentCountSettings& s = settings_;
        PostProcessingFile drops(caseDir(), name(), timeName, "drops.dat",
            {"drop", "particles", "diameter", "x", "y", "z", "radius", "angle"});
        drops.comment("drops: structures with no particle on the disk (r <= R) and at least "
                      + std::to_string(s.minDropParticles) + " particles;"
                      " diameter (6 N l0^3/pi)^(1/3) [m]; centroid [m], its radius [m]"
                      " and angle [deg]");
        for (std::size_t d = 0; d < r.drops.size(); ++d)
        {
            const Drop& drop = r.drops[d];
            drops.row({double(r.ligaments.size() + d + 1), double(drop.particles), drop.diameter,
                       drop.centroid.x(), drop.centroid.y(), drop.centroid.z(),
                       drop.radius, drop.angle});
        }
        drops.close();

        PostProcessingFile ligaments(caseDir(), name(), timeName, "ligaments.dat",
            {"ligament", "particles", "rootAngle", "protrusion"});
        ligaments.comment("ligaments: attached clusters beyond R_cut = "
                          + formatFixed(r.cutRadius*1e3, 3) + " mm; root angle [deg];"
                          " protrusion = tip radius - R [m], R = "
                          + formatFixed(r.rimRadius*1e3, 3) + " mm");
        for (std::size_t L = 0; L < r.ligaments.size(); ++L)
        {
            const Ligament& lig = r.ligaments[L];
            ligaments.row({double(L + 1), double(lig.particles), lig.rootAngle, lig.protrusion});
        }
        ligaments.close();

        PostProcessingFile histogram(caseDir(), name(), timeName, "dropSizeHistogram.dat",
            {"dLow", "dHigh", "dMid", "drops"});
        histogram.comment("drop equivalent diameters [m]; "
                          + std::to_string(r.histogram.beyond) + " drops larger than "
                          + formatFixed(s.histogramMaxDiameter, 2) + " l0 not binned");
        for (std::size_t k = 0; k < r.histogram.counts.size(); ++k)
        {
            const double lo = r.histogram.edges[k], hi = r.histogram.edges[k + 1];
            histogram.row({lo, hi, 0.5*(lo + hi), double(r.histogram.counts[k])});
        }
        histogram.close();
    }
};

const FunctionObject::Selection::Add<LigamentCount> addLigamentCount;

} // namespace functionObjects
} // namespace sph
