/*---------------------------------------------------------------------------*\
Application
    hydrostaticCheck

Description
    How far the liquid of a tank is from rest, for each selected time: the
    largest fluid speed against sqrt(g H), the density error (the largest
    compression anywhere and the largest |rho - rho0|/rho0 of the particles
    with a full kernel support, deeper than surfaceLayer below the surface)
    and the flatness of the free surface (the spread of the columns'
    surface heights, in l0); see libsrc/post/hydrostatic/HydrostaticState.hpp.

    Writes postProcessing/hydrostaticCheck/<t0>/hydrostaticCheck.dat
        Time fluidParticles depth maxSpeed speedRatio maxCompression
        maxDensityError meanDensityError flatness
    and prints the same. With -check the exit status is 1 when any
    selected time exceeds any of the limits (-latestTime: the latest one;
    -time 0.1: every time from 0.1 on, e.g. after a gravity ramp).

Usage
    \verbatim
    hydrostaticCheck [-case DIR] [-time RANGES | -latestTime] [-noZero] [-check]
    \endverbatim

    system/hydrostaticCheckDict (optional, every entry optional):
    \verbatim
    columnWidth         2;      // surface columns, in l0
    surfaceLayer        3;      // the surface particles' layer, in l0
    maxSpeedRatio       0.01;   // -check limits: max speed/sqrt(g H),
    maxDensityError     0.01;   //   max |rho - rho0|/rho0,
    maxFlatness         0.5;    //   surface spread in l0
    \endverbatim
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "post/hydrostatic/HydrostaticState.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

struct Settings
{
    sph::CaseConstants constants;
    sph::scalar columnWidth = 2;
    sph::scalar surfaceLayer = 3;
    sph::scalar maxSpeedRatio = 0.01;
    sph::scalar maxDensityError = 0.01;
    sph::scalar maxFlatness = 0.5;
};

Settings readSettings(const sph::Application& app)
{
    Settings s;
    s.constants = sph::readCaseConstants(app.casePath());
    const fs::path file = app.casePath()/"system"/"hydrostaticCheckDict";
    if (fs::exists(file))
    {
        const auto dict = sph::Dictionary::fromFile(file);
        s.columnWidth = dict.getOrDefault<double>("columnWidth", s.columnWidth);
        s.surfaceLayer = dict.getOrDefault<double>("surfaceLayer", s.surfaceLayer);
        s.maxSpeedRatio = dict.getOrDefault<double>("maxSpeedRatio", s.maxSpeedRatio);
        s.maxDensityError = dict.getOrDefault<double>("maxDensityError", s.maxDensityError);
        s.maxFlatness = dict.getOrDefault<double>("maxFlatness", s.maxFlatness);
        sph::reportUnused(dict);
    }
    return s;
}

void run(sph::Application& app)
{
    const Settings s = readSettings(app);
    const std::string cloudName = app.cloudName();
    const auto times = app.selectedTimes();

    sph::PostProcessingFile dat(app.casePath(), "hydrostaticCheck", times.front().name,
        "hydrostaticCheck.dat",
        {"Time", "fluidParticles", "depth", "maxSpeed", "speedRatio",
         "maxCompression", "maxDensityError", "meanDensityError", "flatness"});
    std::ostringstream settings;
    settings << "rho0 = " << s.constants.rho0 << " kg/m^3, l0 = " << s.constants.l0
             << " m, |g| = " << s.constants.g.norm() << " m/s^2; speedRatio = maxSpeed/"
             << "sqrt(g depth); flatness: spread of the surface heights of columns "
             << s.columnWidth << " l0 wide, in l0; density error: max compression"
             << " and |rho - rho0|/rho0 deeper than " << s.surfaceLayer << " l0";
    dat.comment(settings.str());
    std::cout << settings.str() << "\n\n"
              << "        Time   particles  depth [m]  speed/sqrt(gH)"
              << "  max drho/rho0  mean drho/rho0  flatness [l0]\n";

    // The worst of each quantity over the selected times, and where.
    sph::HydrostaticState worst;
    std::string worstSpeedTime, worstDensityTime, worstFlatnessTime;
    for (const sph::TimeInstant& t : times)
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(app.casePath(), t.name, cloudName));
        const sph::HydrostaticState last =
            sph::hydrostaticState(cloud, s.constants.rho0, s.constants.l0,
                                  s.constants.g, s.columnWidth, s.surfaceLayer);
        // A NaN counts as the worst and stays.
        auto worse = [](double a, double b) { return b == b && !(a <= b); };
        if (worstSpeedTime.empty() || worse(last.speedRatio, worst.speedRatio))
        {
            worst.speedRatio = last.speedRatio;
            worstSpeedTime = t.name;
        }
        if (worstDensityTime.empty() || worse(last.maxDensityError, worst.maxDensityError))
        {
            worst.maxDensityError = last.maxDensityError;
            worstDensityTime = t.name;
        }
        if (worstFlatnessTime.empty() || worse(last.flatness, worst.flatness))
        {
            worst.flatness = last.flatness;
            worstFlatnessTime = t.name;
        }
        dat.row({t.value, double(last.fluidParticles), last.depth, last.maxSpeed,
                 last.speedRatio, last.maxCompression, last.maxDensityError,
                 last.meanDensityError,
                 last.flatness});
        char line[200];
        std::snprintf(line, sizeof(line), "%12s  %10zu  %9.5f  %14.3e  %13.3e  %14.3e  %13.3f",
                      t.name.c_str(), last.fluidParticles, last.depth, last.speedRatio,
                      last.maxDensityError, last.meanDensityError, last.flatness);
        std::cout << line << "\n";
    }
    dat.close();
    std::cout << "\nwriting " << fs::relative(dat.path(), app.casePath()).string() << "\n";

    if (app.found("check"))
    {
        const std::string range = times.size() == 1
            ? "at time " + times.front().name
            : "over times " + times.front().name + " to " + times.back().name;
        std::ostringstream failed;
        if (!(worst.speedRatio <= s.maxSpeedRatio))
        {
            failed << " speed/sqrt(gH) " << worst.speedRatio << " > " << s.maxSpeedRatio
                   << " at " << worstSpeedTime << ";";
        }
        if (!(worst.maxDensityError <= s.maxDensityError))
        {
            failed << " max density error " << worst.maxDensityError << " > "
                   << s.maxDensityError << " at " << worstDensityTime << ";";
        }
        if (!(worst.flatness <= s.maxFlatness))
        {
            failed << " surface spread " << worst.flatness << " l0 > " << s.maxFlatness
                   << " l0 at " << worstFlatnessTime << ";";
        }
        if (!failed.str().empty())
        {
            throw sph::Error("-check " + range + ":" + failed.str());
        }
        std::cout << "check passed " << range << " (" << times.size() << " times): worst"
                  << " speed/sqrt(gH) " << worst.speedRatio << " <= " << s.maxSpeedRatio
                  << ", max density error " << worst.maxDensityError << " <= "
                  << s.maxDensityError << ", surface spread " << worst.flatness << " l0 <= "
                  << s.maxFlatness << " l0\n";
    }
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("hydrostaticCheck",
        "Speed, density error and free-surface flatness of a liquid at rest:"
        " postProcessing/hydrostaticCheck/<t0>/hydrostaticCheck.dat");
    app.addTimeOptions();
    app.addCloudOption();
    app.options().add_options()
        ("check", "exit with status 1 if any selected time exceeds the limits");
    return app.run(argc, argv, run);
}
