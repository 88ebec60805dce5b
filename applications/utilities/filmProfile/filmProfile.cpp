/*---------------------------------------------------------------------------*\
Application
    filmProfile

Description
    The liquid film on a spinning disk for each selected time: thickness
    and mean radial and circumferential velocity in radial bins, against
    the inviscid estimate of the film fed by the inflow and the viscous
    (Nusselt) film (libsrc/post/film/FilmProfile.hpp). The inflow (r0, u0,
    h0, rpm, axis) is read from constant/sphProperties' `inflow`, the sector
    angle from its rotational `periodic` side. Writes
        postProcessing/filmProfile/<time>/filmProfile.dat
    and prints the comparison. With -check the exit status is 1 when a
    bin's velocity differs from the inviscid one by more than
    maxVelocityError, or the mean thickness from the inviscid mean by more
    than maxThicknessError.

Usage
    \verbatim
    filmProfile [-case DIR] [-time RANGES | -latestTime] [-noZero] [-check]
    \endverbatim

    system/filmProfileDict:
    \verbatim
    radialRange         (0.0312 0.035); // [m] the bins' span
    binWidth            4;              // [l0]
    heightRange         (0 0.002);      // [m] above the disk plane
    maxVelocityError    0.03;           // optional: the -check limits
    maxThicknessError   0.1;
    \endverbatim
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/readEntries.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "post/film/FilmProfile.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cmath>
#include <iostream>
#include <tuple>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

struct Settings
{
    sph::FilmSettings film;
    sph::scalar maxVelocityError = 0.03;
    sph::scalar maxThicknessError = 0.1;
};

Settings readSettings(const sph::Application& app)
{
    const sph::CaseConstants constants = sph::readCaseConstants(app.casePath());
    const sph::Dictionary sphProperties =
        sph::Dictionary::fromFile(app.casePath()/"constant"/"sphProperties");
    const sph::Dictionary dict =
        sph::Dictionary::fromFile(app.casePath()/"system"/"filmProfileDict");

    Settings s;
    sph::FilmSettings& f = s.film;
    f.l0 = constants.l0;
    f.nu = constants.nu;
    if (!constants.sector)
    {
        sphProperties.fail("periodic", "filmProfile needs a rotational periodic side (the sector)");
    }
    f.sectorAngle = constants.sector->angle;

    const sph::Dictionary& inflow = sphProperties.subDict("inflow");
    f.centre = inflow.getOrDefault<sph::Vector3>("centre", sph::Vector3::Zero());
    f.axis = sph::readDirection(inflow, "axis");
    if (inflow.found("referenceDirection"))
    {
        const sph::Vector3 ref = sph::readDirection(inflow, "referenceDirection");
        f.reference = (ref - ref.dot(f.axis)*f.axis).normalized();
    }
    else
    {
        // Any direction normal to the axis: only radii and speeds are used.
        const sph::Vector3 trial =
            std::abs(f.axis.x()) < 0.9 ? sph::Vector3::UnitX() : sph::Vector3::UnitY();
        f.reference = (trial - trial.dot(f.axis)*f.axis).normalized();
    }
    f.r0 = sph::readRange(inflow, "radialRange").second;
    const auto [zLo, zHi] = sph::readRange(inflow, "axialRange");
    f.h0 = zHi - zLo;
    f.u0 = sph::readPositive(inflow, "radialVelocity");
    f.omega = sph::readPositive(inflow, "rpm")*2*sph::pi/60;

    std::tie(f.rMin, f.rMax) = sph::readRange(dict, "radialRange");
    f.binWidth = dict.getOrDefault<double>("binWidth", 4)*f.l0;
    if (!(f.binWidth > 0)) dict.fail("binWidth", "expected a bin width > 0 (in l0)");
    std::tie(f.zMin, f.zMax) = sph::readRange(dict, "heightRange");
    s.maxVelocityError = dict.getOrDefault<double>("maxVelocityError", 0.03);
    s.maxThicknessError = dict.getOrDefault<double>("maxThicknessError", 0.1);
    sph::reportUnused(dict);
    return s;
}

void run(sph::Application& app)
{
    const Settings s = readSettings(app);
    const sph::FilmSettings& f = s.film;
    const std::string cloudName = app.cloudName();

    std::cout << "Film on the disk: inflow at r0 = " << f.r0 << " m, u0 = " << f.u0
              << " m/s, h0 = " << f.h0 << " m, Omega = " << f.omega << " rad/s; sector "
              << f.sectorAngle*180/sph::pi << " deg; bins of " << f.binWidth << " m in ["
              << f.rMin << ", " << f.rMax << ")\n";

    bool failed = false;
    for (const sph::TimeInstant& t : app.selectedTimes())
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(app.casePath(), t.name, cloudName));
        const std::vector<sph::FilmBin> bins = sph::filmProfile(cloud, f);

        sph::PostProcessingFile dat(app.casePath(), "filmProfile", t.name, "filmProfile.dat",
            {"r", "particles", "h", "hInviscid", "hNusselt", "ur", "urInviscid", "ut",
             "utInviscid"});
        dat.comment("film of the fluid particles " + sph::formatFixed(f.zMin*1e3, 3) + " to "
                    + sph::formatFixed(f.zMax*1e3, 3) + " mm above the disk plane; h = N l0^3/"
                    "bin area; inviscid: angular momentum and speed kept from r0");
        std::cout << "\nTime = " << t.name << "\n     r [mm]  particles   h [um]  inviscid"
                     "  Nusselt   u_r [m/s] inviscid   u_theta inviscid\n";
        for (const sph::FilmBin& b : bins)
        {
            dat.row({b.r, double(b.particles), b.thickness, b.thicknessInviscid,
                     b.thicknessNusselt, b.ur, b.urInviscid, b.ut, b.utInviscid});
            std::cout << "    " << sph::formatFixed(b.r*1e3, 2) << "  " << b.particles
                      << "      " << sph::formatFixed(b.thickness*1e6, 1) << "    "
                      << sph::formatFixed(b.thicknessInviscid*1e6, 1) << "    "
                      << sph::formatFixed(b.thicknessNusselt*1e6, 1) << "      "
                      << sph::formatFixed(b.ur, 3) << "    " << sph::formatFixed(b.urInviscid, 3)
                      << "      " << sph::formatFixed(b.ut, 3) << "  "
                      << sph::formatFixed(b.utInviscid, 3) << "\n";
        }
        dat.close();

        const sph::FilmComparison c = sph::compareFilm(bins);
        const sph::scalar thicknessError =
            c.meanThicknessInviscid > 0
          ? std::abs(c.meanThickness - c.meanThicknessInviscid)/c.meanThicknessInviscid
          : 0;
        std::cout << "mean thickness " << sph::formatFixed(c.meanThickness*1e6, 1)
                  << " um (inviscid " << sph::formatFixed(c.meanThicknessInviscid*1e6, 1)
                  << " um, " << sph::formatFixed(100*thicknessError, 1)
                  << " % off); max velocity error u_r " << sph::formatFixed(100*c.maxUrError, 2)
                  << " %, u_theta " << sph::formatFixed(100*c.maxUtError, 2) << " %\n"
                  << "writing " << fs::relative(dat.path(), app.casePath()).string() << "\n";
        if (thicknessError > s.maxThicknessError
         || std::max(c.maxUrError, c.maxUtError) > s.maxVelocityError
         || !(c.meanThickness > 0))
        {
            failed = true;
        }
    }

    if (app.found("check"))
    {
        if (failed)
        {
            throw sph::Error("-check: the film differs from the inviscid estimate by more than"
                             " maxVelocityError " + sph::formatFixed(100*s.maxVelocityError, 1)
                           + " % or maxThicknessError "
                           + sph::formatFixed(100*s.maxThicknessError, 1) + " % at some time");
        }
        std::cout << "check passed\n";
    }
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("filmProfile",
        "Thickness and velocity of the film on a spinning disk against the inviscid"
        " estimate: postProcessing/filmProfile/<time>/filmProfile.dat");
    app.addTimeOptions();
    app.addCloudOption();
    app.options().add_options()
        ("check", "exit with status 1 if the film differs from the inviscid estimate by"
            " more than the limits of system/filmProfileDict");
    return app.run(argc, argv, run);
}
