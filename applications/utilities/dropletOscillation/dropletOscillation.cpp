/*---------------------------------------------------------------------------*\
Application
    dropletOscillation

Description
    The shape of a free droplet (the fluid particles) for each selected
    time and the analysis of its l = 2 oscillation about the x axis (see
    libsrc/post/droplet/DropletShape.hpp): extents along x, y, z (largest
    minus smallest coordinate plus l0) and the deformation
    D = I_xx - (I_yy + I_zz)/2 of the second moments. The period (from the
    extrema of D) and the amplitude decay rate are compared with
    Rayleigh's 2 pi/omega, omega^2 = 8 gamma/(rho0 R^3), and Lamb's
    5 nu/R^2, R being the radius of the ball of the particles' volume,
    (3 N l0^3/(4 pi))^(1/3). Writes
        postProcessing/dropletOscillation/<t0>/dropletOscillation.dat
            Time extentX extentY extentZ deformation
    with the theory and the measured values in its header comments, and
    prints the same.

Usage
    \verbatim
    dropletOscillation [-case DIR] [-time RANGES | -latestTime] [-noZero]
    \endverbatim
    Reads constant/transportProperties (rho0, nu or mu, sigma) and
    constant/sphProperties (particleSpacing).
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "post/droplet/DropletShape.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <vector>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

std::string sci(double v) { return sph::formatScientific(v, 5); }

//- Where the period comes from (DropletShape.hpp).
std::string source(const sph::Oscillation& o)
{
    const std::string n = std::to_string(o.extrema) + " extrema";
    return o.fitted ? "damped cosine fitted from t = " + sci(o.fitFrom) + " s, " + n
                    : "from " + n + " of D";
}

void run(sph::Application& app)
{
    const sph::CaseConstants c = sph::readCaseConstants(app.casePath());
    const auto transport =
        sph::Dictionary::fromFile(app.casePath()/"constant"/"transportProperties");
    const double sigma = transport.getOrDefault<double>("sigma", 0);
    if (!(sigma > 0))
    {
        transport.fail("sigma", "the droplet's theory needs the surface tension sigma > 0");
    }
    const auto times = app.selectedTimes();
    const std::string cloudName = app.cloudName();

    std::vector<sph::scalar> t, D;
    std::vector<sph::Vector3> extent;
    std::size_t particles = 0;
    for (const sph::TimeInstant& ti : times)
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(app.casePath(), ti.name, cloudName));
        const sph::DropletShape s = sph::dropletShape(cloud, c.l0);
        particles = s.particles;
        t.push_back(ti.value);
        D.push_back(s.deformation());
        extent.push_back(s.extent);
    }

    const sph::scalar R = std::cbrt(3*sph::scalar(particles)/(4*sph::pi))*c.l0;
    const sph::scalar Tr = sph::rayleighPeriod(sigma, c.rho0, R);
    const sph::scalar lamb = sph::lambDampingRate(c.nu, R);
    // The swing an extremum needs: a tenth of the initial deformation, or
    // of half the largest excursion from it for a drop started round with
    // a velocity (axisymmetricStrain), whose initial D is the ball's own.
    sph::scalar reference = std::abs(D.front());
    for (const sph::scalar d : D) reference = std::max(reference, 0.5*std::abs(d - D.front()));
    const sph::Oscillation o = sph::analyseOscillation(t, D, sph::minimumSwingFraction*reference);

    sph::PostProcessingFile dat(app.casePath(), "dropletOscillation", times.front().name,
                                "dropletOscillation.dat",
                                {"Time", "extentX", "extentY", "extentZ", "deformation"});
    std::ostringstream theory;
    theory << particles << " fluid particles, R = " << R << " m (" << sph::formatFixed(R/c.l0, 2)
           << " l0), rho0 = " << c.rho0 << ", nu = " << c.nu << ", sigma = " << sigma;
    dat.comment(theory.str());
    dat.comment("Rayleigh period " + sci(Tr) + " s; Lamb decay rate 5 nu/R^2 = " + sci(lamb) + " 1/s");
    if (o.valid())
    {
        dat.comment("measured period " + sci(o.period) + " s (error "
                    + sph::formatFixed(100*(o.period/Tr - 1), 2) + " %), decay rate "
                    + sci(o.dampingRate) + " 1/s, " + source(o));
    }
    dat.comment("extent: max - min + l0 [m]; deformation D = Ixx - (Iyy + Izz)/2 [m^2]");
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        dat.row({t[i], extent[i].x(), extent[i].y(), extent[i].z(), D[i]});
    }
    dat.close();

    std::cout << theory.str() << "\n"
              << "Rayleigh period     " << sci(Tr) << " s\n";
    if (o.valid())
    {
        std::cout << "Measured period     " << sci(o.period) << " s (error "
                  << sph::formatFixed(100*(o.period/Tr - 1), 2) << " %, " << source(o) << ")\n"
                  << "Amplitude decay     " << sci(o.dampingRate) << " 1/s (Lamb 5 nu/R^2 = "
                  << sci(lamb) << " 1/s)\n";
    }
    else
    {
        std::cout << "No oscillation: fewer than three extrema of D (swings of more than a tenth"
                     " of the initial deformation, or of half the largest excursion from it) in"
                     " the selected times\n";
    }
    std::cout << "\nwriting " << fs::relative(dat.path(), app.casePath()).string() << "\n";
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("dropletOscillation",
        "Extent and l = 2 oscillation of a free droplet against Rayleigh and Lamb:"
        " postProcessing/dropletOscillation/<t0>/dropletOscillation.dat");
    app.addTimeOptions();
    app.addCloudOption();
    return app.run(argc, argv, run);
}
