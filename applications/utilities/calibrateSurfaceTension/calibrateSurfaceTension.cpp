/*---------------------------------------------------------------------------*\
Application
    calibrateSurfaceTension

Description
    Calibrates the dimensionless surface-tension coefficient c = C_A l0^2
    (SurfaceTension_Kanaya.hpp) on the l = 2 oscillation of a free droplet
    in zero gravity, with the case's own kernel, corrector and liquid: the
    secant search of libsrc/calibration/DropletOscillation.hpp, one line
    per try (coefficient, measured period, Rayleigh's, error, decay rate
    against Lamb's 5 nu/R^2, run time), then writes

        constant/surfaceTensionCalibration    surfaceTensionCoefficient c;

    which constant/transportProperties includes
    (`#include "surfaceTensionCalibration"`).

    With -measure it runs once with the coefficient the case gives (or
    -coefficient), prints the same line and writes nothing; -check TOL
    then exits with status 1 when |period error| > TOL. This is how the
    calibration is checked at other radii and spacings.

    -realisations N runs every try N times from set-ups displaced at
    random by up to -jitter l0 (default 0.05) and takes the mean period;
    each realisation gets a line of its own and the try its standard
    error, since a single run's period scatters by about 5 %. -displaced
    starts a single run from the displaced set-up of seed 1 instead of the
    exact lattice, whose period hangs on round-off (the ctest's check).

    The droplet starts as a ball with the l = 2 potential flow (strain
    rate eps omega_Rayleigh); -start shape starts it as the stretched
    ellipsoid at rest instead, whose stair-step surface first relaxes and
    damps the first swing (docs/method.md, "8. Surface tension: the
    pairwise attraction", "The calibration droplet").

    The droplet is not a case of its own: it is set up in memory (the
    ellipsoid region of particleSetup), so the case's 0/ and time folders
    are untouched.

Usage
    \verbatim
    calibrateSurfaceTension [-case DIR] [-radius 10.5] [-particleSpacing L0]
        [-elongation 0.1] [-start velocity|shape] [-periods 3] [-coefficient C0] [-tolerance 0.005]
        [-maxIterations 8] [-realisations 1] [-displaced] [-jitter 0.05]
        [-measure [-check TOL]]
    \endverbatim
    Reads system/sphSchemes, system/sphSolution, constant/transportProperties
    (rho0, nu or mu, sigma > 0; surfaceTensionCoefficient as the first guess,
    else the continuum estimate 1.232) and constant/sphProperties
    (particleSpacing, unless -particleSpacing). -radius is the nominal
    radius in particle spacings.
\*---------------------------------------------------------------------------*/

#include "calibration/DropletOscillation.hpp"
#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/forces/SurfaceTensionSettings.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

using sph::formatFixed;

void printHeader()
{
    std::cout << "    try  coefficient   particles   R/l0   period [s]     Rayleigh [s]   error"
                 "      decay [1/s]  Lamb [1/s]  run time [s]\n";
}

std::string signedPercent(sph::scalar e)
{
    return (e >= 0 ? "+" : "") + formatFixed(100*e, 2) + " %";
}

//- The try's line (the mean over its realisations); with several, one
//  line per realisation below it and the standard error.
void printTry(int k, const sph::DropletEnsemble& e, sph::scalar l0)
{
    const sph::DropletRun& r = e.first();
    std::ostringstream os;
    os.precision(5);
    os << "    " << k << "    " << formatFixed(e.coefficient, 5) << "      " << r.particles
       << "        " << formatFixed(r.R/l0, 2) << "   " << std::scientific
       << e.meanPeriod() << "    " << r.rayleighPeriod << "    " << std::fixed
       << signedPercent(e.periodError()) << "   "
       << std::scientific << e.meanDampingRate() << "  " << r.lambRate << "  "
       << std::fixed << formatFixed(e.runTime(), 1) << "\n";
    if (e.runs.size() > 1)
    {
        for (std::size_t i = 0; i < e.runs.size(); ++i)
        {
            const sph::DropletRun& ri = e.runs[i];
            os << "         realisation " << i + 1 << ": period " << std::scientific
               << ri.oscillation.period << std::fixed << " (" << signedPercent(ri.periodError())
               << "), decay " << std::scientific << ri.oscillation.dampingRate << std::fixed
               << ", " << formatFixed(ri.runTime, 1) << " s\n";
        }
        os << "         mean of " << e.runs.size() << ": " << signedPercent(e.periodError())
           << " +- " << formatFixed(100*e.periodStdError()/r.rayleighPeriod, 2)
           << " % (standard error)\n";
    }
    std::cout << os.str() << std::flush;
}

//- The period against Rayleigh's, the decay against Lamb's and the
//  settings they were measured with.
void printResult(const sph::DropletEnsemble& e)
{
    const sph::DropletRun& r = e.first();
    std::cout << "Period " << e.meanPeriod() << " s, Rayleigh " << r.rayleighPeriod
              << " s: error " << formatFixed(100*e.periodError(), 2) << " %\n"
              << "Amplitude decay rate " << e.meanDampingRate() << " 1/s, Lamb 5 nu/R^2 = "
              << r.lambRate << " 1/s\n"
              << "Solver settings: " << r.solverSettings << "\n";
}

void writeCalibration
(
    const fs::path& file,
    const sph::DropletEnsemble& e,
    const sph::DropletSettings& d,
    std::size_t tries
)
{
    const sph::DropletRun& r = e.first();
    std::ofstream os(file);
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  sphFoam: incompressible SPH, OpenFOAM-style\n"
          "\\*---------------------------------------------------------------------------*/\n"
          "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
          "    class       dictionary;\n    location    \"constant\";\n"
          "    object      surfaceTensionCalibration;\n}\n"
          "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
          "// Written by calibrateSurfaceTension: the l = 2 oscillation of a free droplet,\n";
    os.precision(6);
    os << "// " << r.particles << " particles (R = " << formatFixed(r.R/d.l0, 2) << " l0), l0 = "
       << d.l0 << " m, elongation " << d.elongation
       << (d.start == sph::DropletSettings::Start::velocity ? " (round start, l = 2 flow)" : "")
       << ", rho0 = " << r.rho0 << ", nu = "
       << r.nu << ", sigma = " << r.sigma << ";\n"
       << "// period " << e.meanPeriod() << " s against Rayleigh's " << r.rayleighPeriod
       << " s (" << signedPercent(e.periodError()) << ")";
    if (e.runs.size() > 1)
    {
        os << ", the mean of " << e.runs.size() << " realisations (jitter " << d.jitter
           << " l0; standard error " << formatFixed(100*e.periodStdError()/r.rayleighPeriod, 2)
           << " %)";
    }
    else if (d.displaced)
    {
        os << ", from a set-up displaced by up to " << d.jitter << " l0 (seed 1)";
    }
    os << " after " << tries << " tries, surfaceTensionModel "
       << sph::SurfaceTensionSettings::readModel(d.transportProperties)
       << ".\n"
       << "// Solver settings: " << r.solverSettings << "; the coefficient belongs to them.\n"
       << "// c = C_A l0^2; continuum estimate 120/(31 pi) = "
       << formatFixed(sph::SurfaceTensionSettings::continuumCoefficient(), 4)
       << " (SurfaceTension_Kanaya.hpp).\n\n";
    os.precision(6);
    os << "surfaceTensionCoefficient " << e.coefficient << ";\n\n"
       << "// ************************************************************************* //\n";
    if (!os) throw sph::Error("cannot write " + file.string());
}

void run(sph::Application& app)
{
    const fs::path& caseDir = app.casePath();
    sph::DropletSettings d;
    d.sphSchemes = sph::Dictionary::fromFile(caseDir/"system"/"sphSchemes");
    d.sphSolution = sph::Dictionary::fromFile(caseDir/"system"/"sphSolution");
    const fs::path transportFile = caseDir/"constant"/"transportProperties";
    // The calibration file may not exist yet when it is to be written.
    d.transportProperties = fs::exists(transportFile) ? sph::Dictionary::fromFile(transportFile)
                                                      : sph::Dictionary("transportProperties");
    if (app.found("particleSpacing"))
    {
        d.l0 = app.args()["particleSpacing"].as<double>();
    }
    else
    {
        const auto sphProperties = sph::Dictionary::fromFile(caseDir/"constant"/"sphProperties");
        d.l0 = sphProperties.get<double>("particleSpacing");
    }
    if (!(d.l0 > 0)) throw sph::Error("the particle spacing must be > 0");
    d.radius = app.args()["radius"].as<double>();
    d.elongation = app.args()["elongation"].as<double>();
    d.periods = app.args()["periods"].as<double>();
    const std::string start = app.args()["start"].as<std::string>();
    if (start == "velocity") d.start = sph::DropletSettings::Start::velocity;
    else if (start == "shape") d.start = sph::DropletSettings::Start::shape;
    else throw sph::Error("-start: shape or velocity, not '" + start + "'");
    if (!(d.radius >= 3)) throw sph::Error("-radius: at least 3 particle spacings");
    if (!(d.elongation > 0 && d.elongation < 0.5)) throw sph::Error("-elongation: in (0, 0.5)");
    if (!(d.periods >= 1.5)) throw sph::Error("-periods: at least 1.5 (three extrema)");
    d.realisations = app.args()["realisations"].as<int>();
    d.displaced = app.found("displaced");
    d.jitter = app.args()["jitter"].as<double>();
    if (!(d.realisations >= 1)) throw sph::Error("-realisations: at least 1");
    if (!(d.jitter > 0 && d.jitter <= 0.5)) throw sph::Error("-jitter: in (0, 0.5] spacings");

    sph::scalar c0 = sph::SurfaceTensionSettings::continuumCoefficient();
    if (app.found("coefficient"))
    {
        c0 = app.args()["coefficient"].as<double>();
    }
    else if (d.transportProperties.found("surfaceTensionCoefficient"))
    {
        c0 = d.transportProperties.get<double>("surfaceTensionCoefficient");
    }
    if (!(c0 > 0)) throw sph::Error("the coefficient must be > 0");

    std::cout << "Droplet: nominal radius " << d.radius << " l0, l0 = " << d.l0
              << " m, elongation " << d.elongation << " (start: "
              << (d.start == sph::DropletSettings::Start::shape ? "shape" : "velocity") << "), "
              << d.periods
              << " Rayleigh periods, zero gravity";
    if (d.realisations > 1)
    {
        std::cout << ", " << d.realisations << " realisations per try (jitter " << d.jitter << " l0)";
    }
    else if (d.displaced)
    {
        std::cout << ", set-up displaced by up to " << d.jitter << " l0 (seed 1)";
    }
    std::cout << "\n\n";

    if (app.found("measure"))
    {
        printHeader();
        const sph::DropletEnsemble e = sph::runDroplets(d, c0);
        printTry(1, e, d.l0);
        long steps = 0;
        for (const sph::DropletRun& ri : e.runs) steps += ri.steps;
        std::cout << "\n";
        printResult(e);
        std::cout << "Run time " << formatFixed(e.runTime(), 1) << " s (" << steps << " steps)\n";
        if (app.found("check"))
        {
            const double tol = app.args()["check"].as<double>();
            if (!(std::abs(e.periodError()) <= tol))
            {
                throw sph::Error("-check: |period error| " + formatFixed(100*std::abs(e.periodError()), 2)
                                 + " % exceeds " + formatFixed(100*tol, 2) + " %");
            }
            std::cout << "check passed: |period error| within " << formatFixed(100*tol, 2) << " %\n";
        }
        return;
    }

    const double tolerance = app.args()["tolerance"].as<double>();
    const int maxIterations = app.args()["maxIterations"].as<int>();
    printHeader();
    int k = 0;
    const sph::Calibration cal = sph::calibrateCoefficient
    (
        d, c0, tolerance, maxIterations,
        [&](const sph::DropletEnsemble& e) { printTry(++k, e, d.l0); }
    );
    const sph::DropletEnsemble& e = cal.tries.back();
    double total = 0;
    for (const auto& t : cal.tries) total += t.runTime();
    std::cout << "\n" << (cal.converged ? "Converged" : "Not converged") << " after "
              << cal.tries.size() << " tries: surfaceTensionCoefficient " << e.coefficient
              << " (continuum estimate " << sph::SurfaceTensionSettings::continuumCoefficient() << ")\n";
    printResult(e);
    std::cout << "Run time " << formatFixed(e.runTime(), 1) << " s per try, "
              << formatFixed(total, 1) << " s in all\n";
    if (!cal.converged)
    {
        throw sph::Error("no coefficient within the tolerance after "
                         + std::to_string(maxIterations) + " tries");
    }
    const fs::path out = caseDir/"constant"/"surfaceTensionCalibration";
    writeCalibration(out, e, d, cal.tries.size());
    std::cout << "writing " << fs::relative(out, caseDir).string() << "\n";
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("calibrateSurfaceTension",
        "Calibrate the surface-tension coefficient on a free droplet's l = 2 oscillation:"
        " constant/surfaceTensionCalibration");
    app.options().add_options()
        ("radius", po::value<double>()->default_value(10.5)->value_name("R"),
            "nominal droplet radius in particle spacings")
        ("particleSpacing", po::value<double>()->value_name("L0"),
            "particle spacing [m] (default: constant/sphProperties)")
        ("elongation", po::value<double>()->default_value(0.1)->value_name("EPS"),
            "initial l = 2 deformation: radii R(1 + EPS), R/sqrt(1 + EPS)")
        ("start", po::value<std::string>()->default_value("velocity")->value_name("HOW"),
            "velocity: the ball with the l = 2 flow; shape: the stretched ellipsoid at rest (its stair-step surface first relaxes, damping the first swing)")
        ("periods", po::value<double>()->default_value(3)->value_name("N"),
            "run length in Rayleigh periods")
        ("coefficient", po::value<double>()->value_name("C"),
            "first guess (or, with -measure, the value) of c = C_A l0^2")
        ("tolerance", po::value<double>()->default_value(0.005)->value_name("TOL"),
            "relative period error at which the search stops")
        ("maxIterations", po::value<int>()->default_value(8)->value_name("N"),
            "tries before giving up")
        ("realisations", po::value<int>()->default_value(1)->value_name("N"),
            "runs per try from randomly displaced set-ups, their periods averaged (1: the exact lattice)")
        ("displaced", "with -realisations 1: the run from a displaced set-up (seed 1), not the exact lattice")
        ("jitter", po::value<double>()->default_value(0.05)->value_name("J"),
            "with -realisations > 1 or -displaced: the set-up displacement, up to J l0 per coordinate")
        ("measure", "one run (or -realisations runs) with the case's (or -coefficient's) value; writes nothing")
        ("check", po::value<double>()->value_name("TOL"),
            "with -measure: exit status 1 when |period error| > TOL");
    return app.run(argc, argv, run);
}
