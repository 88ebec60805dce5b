/*---------------------------------------------------------------------------*\
Application
    sessileDrop

Description
    The shape of a drop on a flat wall for each selected time (see
    libsrc/post/droplet/SessileDrop.hpp): its height above the wall, the
    radius of the wetted area, their ratio, the contact angle of the
    spherical cap they span, 2 atan(height/radius), and the share of the
    liquid in the first layer on the wall (1: a film one particle thick).
    The header and the output compare with Young-Dupre's angle from the
    lattice sums of the attraction (SurfaceTension_Kanaya.hpp, "Wetting").
    Writes
        postProcessing/sessileDrop/<t0>/sessileDrop.dat
            Time height radius heightToRadius contactAngle firstLayer
    lengths in m, the angle in degrees.

Usage
    \verbatim
    sessileDrop [-case DIR] [-time RANGES | -latestTime] [-noZero]
    \endverbatim
    system/sessileDropDict:
    \verbatim
    wallPoint       (0 0 0);    // a point of the wall's surface [m]
    wallNormal      (0 0 1);    // into the liquid
    \endverbatim
    Reads constant/sphProperties (particleSpacing), constant/
    transportProperties (the surface tension settings, as sphFoam) and
    system/sphSchemes.
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/io/FieldIO.hpp"
#include "post/droplet/SessileDrop.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"
#include "sph/forces/SurfaceTensionSettings.hpp"
#include "sph/kernels/Kernel.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{

double degrees(double radians) { return 180/sph::pi*radians; }

std::string angleText(double radians) { return sph::formatFixed(degrees(radians), 1) + " degrees"; }

void run(sph::Application& app)
{
    const sph::CaseConstants c = sph::readCaseConstants(app.casePath());
    const auto dict = sph::Dictionary::fromFile(app.casePath()/"system"/"sessileDropDict");
    const sph::Vector3 wallPoint = dict.get<sph::Vector3>("wallPoint");
    const sph::Vector3 wallNormal = dict.get<sph::Vector3>("wallNormal");
    if (!(wallNormal.norm() > 0))
    {
        dict.fail("wallNormal", "the wall normal must not be zero");
    }
    const auto transport =
        sph::Dictionary::fromFile(app.casePath()/"constant"/"transportProperties");
    const auto schemes = sph::Dictionary::fromFile(app.casePath()/"system"/"sphSchemes");
    const sph::SurfaceTensionSettings s =
        sph::SurfaceTensionSettings::read(transport, schemes, sph::selectKernel(schemes, c.l0), c.l0);
    if (!s.enabled())
    {
        transport.fail("sigma", "a drop on a wall needs the surface tension sigma > 0");
    }
    const double cosine = s.youngDupreCosine();
    const std::string young = cosine >= 1
        ? "complete wetting (Young-Dupre cos theta = " + sph::formatFixed(cosine, 3) + ")"
        : "Young-Dupre contact angle "
          + angleText(std::acos(std::max(cosine, -1.0))) + " (cos theta = "
          + sph::formatFixed(cosine, 3) + ")";

    const auto times = app.selectedTimes();
    sph::PostProcessingFile dat(app.casePath(), "sessileDrop", times.front().name, "sessileDrop.dat",
                                {"Time", "height", "radius", "heightToRadius", "contactAngle",
                                 "firstLayer"});
    std::ostringstream head;
    head << "wettingFactor " << s.wetting << ", surfaceTensionModel "
         << s.model
         << ", c = " << s.coefficient << ": " << young;
    dat.comment(head.str());
    dat.comment("height, radius [m] (each includes l0/2); contactAngle 2 atan(height/radius)"
                " [degrees], 180 without contact; firstLayer: share of the liquid within l0"
                " of the wall");
    sph::SessileDrop last;
    for (const sph::TimeInstant& ti : times)
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(app.casePath(), ti.name, app.cloudName()));
        last = sph::sessileDrop(cloud, c.l0, wallPoint, wallNormal);
        dat.row({ti.value, last.height, last.radius,
                 last.radius > 0 ? last.height/last.radius : 0.0,
                 degrees(last.contactAngle()), last.firstLayer});
    }
    dat.close();

    std::cout << head.str() << "\n"
              << "At t = " << times.back().name << ": " << last.particles
              << " fluid particles, height " << sph::formatFixed(last.height/c.l0, 2)
              << " l0, wetted radius " << sph::formatFixed(last.radius/c.l0, 2) << " l0, "
              << (last.radius > 0 ? "contact angle " + angleText(last.contactAngle())
                                  : std::string("no contact with the wall"))
              << ", " << sph::formatFixed(100*last.firstLayer, 1)
              << " % of the liquid in the first layer\n"
              << "\nwriting " << fs::relative(dat.path(), app.casePath()).string() << "\n";
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("sessileDrop",
        "Height, wetted radius, contact angle and first-layer share of a drop on a flat wall,"
        " against Young-Dupre: postProcessing/sessileDrop/<t0>/sessileDrop.dat");
    app.addTimeOptions();
    app.addCloudOption();
    return app.run(argc, argv, run);
}
