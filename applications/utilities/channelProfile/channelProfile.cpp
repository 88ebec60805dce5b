/*---------------------------------------------------------------------------*\
Application
    channelProfile

Description
    The fluid velocity along the flow (x) across the gap of a channel for
    each selected time, binned in y between the walls, against the start-up
    series solutions of Morris, Fox and Zhu (1997): Poiseuille flow driven
    by a body force F, or Couette flow under an upper plate moving at U0
    (see libsrc/post/channel/StartupFlow.hpp). The error is the L2 (rms)
    difference over the bins relative to the peak reference velocity at that
    time. Time 0 is skipped: both flows start from rest.

    Writes
        postProcessing/channelProfile/<t0>/channelProfile.dat
            Time peakRef peakSph L2 relativeL2 maxAbs
        postProcessing/channelProfile/<time>/profile.dat
            y u uRef count      (one per time, y from the lower wall)
    and prints the error per time. With -check the exit status is 1 when
    the relative L2 error of the latest selected time exceeds
    maxRelativeL2.

Usage
    \verbatim
    channelProfile [-case DIR] [-time RANGES | -latestTime] [-check]
    \endverbatim

    system/channelProfileDict:
    \verbatim
    type            poiseuille;     // poiseuille | couette
    walls           (0 0.001);      // y of the lower and upper wall surfaces [m]
    bodyForce       1e-4;           // poiseuille: F [m/s^2] along x
                                    //   (optional: default the x of constant/g)
    plateVelocity   1.25e-5;        // couette: U0 of the upper plate [m/s]
    nTerms          200;            // optional: series terms (default 200)
    binWidth        1;              // optional: in l0 (default 1)
    maxRelativeL2   0.03;           // optional: the -check limit
    \endverbatim
    nu is read from constant/transportProperties (nu, or mu/rho0).
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "post/channel/GapProfile.hpp"
#include "post/channel/StartupFlow.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

struct Settings
{
    std::optional<sph::StartupFlow> flow;
    sph::scalar yLower = 0;
    sph::scalar yUpper = 0;
    sph::scalar binWidth = 0;       // [m]
    sph::scalar maxRelativeL2 = 0.03;
    std::string description;
};

Settings readSettings(const sph::Application& app)
{
    const sph::CaseConstants constants = sph::readCaseConstants(app.casePath());
    const auto dict = sph::Dictionary::fromFile(app.casePath()/"system"/"channelProfileDict");
    Settings s;

    const std::vector<double> walls = dict.get<std::vector<double>>("walls");
    if (walls.size() != 2 || !(walls[1] > walls[0]))
    {
        dict.fail("walls", "expected (yLower yUpper) with yLower < yUpper");
    }
    s.yLower = walls[0];
    s.yUpper = walls[1];
    const sph::scalar L = s.yUpper - s.yLower;
    const int nTerms = dict.getOrDefault<int>("nTerms", 200);
    if (nTerms < 1) dict.fail("nTerms", "must be >= 1");
    s.binWidth = dict.getOrDefault<double>("binWidth", 1)*constants.l0;
    if (!(s.binWidth > 0)) dict.fail("binWidth", "must be > 0");
    s.maxRelativeL2 = dict.getOrDefault<double>("maxRelativeL2", 0.03);
    if (!(constants.nu > 0))
    {
        throw sph::Error("constant/transportProperties gives neither"
                         " nu nor mu > 0: the start-up solution needs the viscosity");
    }

    std::ostringstream desc;
    const std::string type = dict.getWord("type", {"poiseuille", "couette"});
    if (type == "poiseuille")
    {
        const sph::scalar F = dict.getOrDefault<double>("bodyForce", constants.g.x());
        if (F == 0) dict.fail("bodyForce", "the driving body force is zero");
        s.flow = sph::StartupFlow::poiseuille(F, L, constants.nu, nTerms);
        desc << "Poiseuille start-up, F = " << F << " m/s^2";
    }
    else
    {
        const sph::scalar U0 = dict.get<double>("plateVelocity");
        if (U0 == 0) dict.fail("plateVelocity", "the plate does not move");
        s.flow = sph::StartupFlow::couette(U0, L, constants.nu, nTerms);
        desc << "Couette start-up, U0 = " << U0 << " m/s";
    }
    desc << ", L = " << L << " m (walls at y = " << s.yLower << ", " << s.yUpper
         << "), nu = " << constants.nu << " m^2/s, " << nTerms << " series terms,"
         << " bins " << s.binWidth << " m; Morris, Fox & Zhu (1997)";
    s.description = desc.str();
    sph::reportUnused(dict);
    return s;
}

void run(sph::Application& app)
{
    const Settings s = readSettings(app);
    const std::string cloudName = app.cloudName();
    std::vector<sph::TimeInstant> times;
    for (const sph::TimeInstant& t : app.selectedTimes())
    {
        if (t.value > 0) times.push_back(t);
    }
    if (times.empty())
    {
        throw sph::Error("no time after 0 selected (both flows start"
                         " from rest: there is nothing to compare at t = 0)");
    }

    std::cout << s.description << "\n"
              << "    steady peak velocity " << s.flow->steadyPeak() << " m/s, slowest"
              << " mode decays in L^2/(pi^2 nu) = " << s.flow->decayTime() << " s\n\n"
              << "        Time       peakRef       peakSph    L2/peakRef\n";

    sph::PostProcessingFile dat(app.casePath(), "channelProfile", times.front().name,
                                "channelProfile.dat",
                                {"Time", "peakRef", "peakSph", "L2", "relativeL2", "maxAbs"});
    dat.comment(s.description);
    dat.comment("L2: rms over the bins of u - uRef; relativeL2 = L2/peakRef");

    double lastError = 0;
    for (const sph::TimeInstant& t : times)
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(app.casePath(), t.name, cloudName));
        const sph::GapProfile p =
            sph::binGapProfile(cloud, s.yLower, s.yUpper, s.binWidth, &*s.flow, t.value);
        const sph::ProfileError e = sph::profileError(p);

        sph::PostProcessingFile prof(app.casePath(), "channelProfile", t.name,
                                     "profile.dat", {"y", "u", "uRef", "count"});
        prof.comment(s.description);
        prof.comment("Time = " + t.name + "; y from the lower wall, mean of the bin's"
                     " fluid particles");
        for (std::size_t b = 0; b < p.u.size(); ++b)
        {
            if (p.count[b] == 0) continue;
            prof.row({p.yMean[b] - s.yLower, p.u[b], p.uRef[b], double(p.count[b])});
        }
        prof.close();

        dat.row({t.value, e.peakRef, e.peakSph, e.l2, e.relativeL2, e.maxAbs});
        char line[160];
        std::snprintf(line, sizeof(line), "%12s  %12.5g  %12.5g  %10.2f %%",
                      t.name.c_str(), e.peakRef, e.peakSph, 100*e.relativeL2);
        std::cout << line << "\n";
        lastError = e.relativeL2;
    }
    dat.close();
    std::cout << "\nwriting " << fs::relative(dat.path(), app.casePath()).string()
              << " and postProcessing/channelProfile/<time>/profile.dat\n";

    if (app.found("check"))
    {
        if (!(lastError <= s.maxRelativeL2))
        {
            throw sph::Error("-check: L2 error " + sph::formatFixed(100*lastError, 2)
                             + " % of the peak velocity at time " + times.back().name
                             + " exceeds " + sph::formatFixed(100*s.maxRelativeL2, 2) + " %");
        }
        std::cout << "check passed: L2 error at time " << times.back().name << " "
                  << sph::formatFixed(100*lastError, 2) << " % <= " << sph::formatFixed(100*s.maxRelativeL2, 2)
                  << " % of the peak velocity\n";
    }
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("channelProfile",
        "Velocity profile across a channel against the start-up Poiseuille or"
        " Couette series solution: postProcessing/channelProfile/");
    app.addTimeOptions();
    app.addCloudOption();
    app.options().add_options()
        ("check", "exit with status 1 if the L2 error of the latest selected time"
            " exceeds maxRelativeL2");
    return app.run(argc, argv, run);
}
