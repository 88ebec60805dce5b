/*---------------------------------------------------------------------------*\
Application
    jetBreakup

Description
    The Rayleigh-Plateau break-up of a liquid jet periodic along its axis
    (the fluid particles), for each selected time: the drops, the neck
    and bulge radius of the radius profile along the axis and the
    amplitude of one mode; then the growth rate of that mode fitted over
    its linear phase against Rayleigh's inviscid dispersion relation, and
    the drop count against the fastest-growing mode's L/lambda_opt. The
    rules are in libsrc/post/jet/JetBreakup.hpp.

    Writes, with t0 the first selected time,
        postProcessing/jetBreakup/<t0>/jetBreakup.dat
            Time drops dropsOverPrediction neckMin neckMax amplitude satellites
        postProcessing/jetBreakup/<t0>/growthRate.dat
            Time theory fit: the amplitude lines of Rayleigh's rate and of
            the fitted one, for the plot
    and prints the break-up time, the drop count and the growth rate
    against theory with their errors.

    -check: exit status 1 unless, at the last selected time, the jet has
    broken up and the count of main drops (satellites left out) is within
    25 % of L/lambda_opt.

Usage
    \verbatim
    jetBreakup [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME] [-check]
    \endverbatim
    system/jetBreakupDict is optional (entries in JetBreakup.hpp); reads
    constant/transportProperties (rho0, sigma) and constant/sphProperties
    (particleSpacing, the periodic pair along the jet).
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"
#include "post/jet/JetBreakup.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

std::string sci(double v) { return sph::formatScientific(v, 4); }

std::vector<sph::Vector3> fluidPositions(const sph::ParticleCloud& cloud)
{
    std::vector<sph::Vector3> p;
    p.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] == sph::ParticleKind::fluid) p.push_back(cloud.positions[i]);
    }
    return p;
}

void run(sph::Application& app)
{
    const fs::path caseDir = app.casePath();
    const sph::CaseConstants c = sph::readCaseConstants(caseDir);
    const auto transport = sph::Dictionary::fromFile(caseDir/"constant"/"transportProperties");
    const double sigma = transport.getOrDefault<double>("sigma", 0);
    if (!(sigma > 0))
    {
        transport.fail("sigma", "the jet's theory needs the surface tension sigma > 0");
    }
    const auto times = app.selectedTimes();
    const std::string cloudName = app.cloudName();

    const fs::path dictFile = caseDir/"system"/"jetBreakupDict";
    const sph::Dictionary dict = fs::exists(dictFile)
        ? sph::Dictionary::fromFile(dictFile)
        : sph::Dictionary::fromString("", "system/jetBreakupDict");
    const sph::Dictionary sphProperties =
        sph::Dictionary::fromFile(caseDir/"constant"/"sphProperties");

    std::vector<double> t, drops, satellites, ratio, neckMin, neckMax, amplitude;
    std::unique_ptr<sph::JetBreakupAnalyser> jet;
    double R = 0, prediction = 0;
    std::size_t breakup = times.size();       // first time without the unbroken jet
    std::vector<std::size_t> lastDrops;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(caseDir, times[i].name, cloudName));
        const std::vector<sph::Vector3> points = fluidPositions(cloud);
        if (!jet)
        {
            sph::JetBreakupSettings s = sph::JetBreakupSettings::read(dict, sphProperties, c.l0);
            s.placeSideA(sphProperties, points);
            sph::reportUnused(dict);
            jet = std::make_unique<sph::JetBreakupAnalyser>(s);
        }
        const sph::JetState& st = jet->analyse(points);
        if (i == 0)
        {
            R = st.meanRadius;
            prediction = jet->settings().length*sph::rayleighFastestKR/(2*sph::pi*R);
        }
        if (!st.intact && breakup == times.size()) breakup = i;
        t.push_back(times[i].value);
        drops.push_back(double(st.mainDrops()));
        satellites.push_back(double(st.satellites));
        ratio.push_back(double(st.mainDrops())/prediction);
        neckMin.push_back(st.neckMin);
        neckMax.push_back(st.neckMax);
        amplitude.push_back(st.amplitude);
        lastDrops = st.dropParticles;
        std::cout << "Time = " << times[i].name << "    drops " << st.mainDrops()
                  << (st.satellites ? " + " + std::to_string(st.satellites) + " satellites" : "")
                  << (st.intact ? " (jet unbroken)" : "") << ", neck "
                  << sph::formatFixed(st.neckMin/c.l0, 2) << " - "
                  << sph::formatFixed(st.neckMax/c.l0, 2) << " l0, amplitude "
                  << sph::formatFixed(st.amplitude, 4) << "\n";
    }

    const sph::JetBreakupSettings& s = jet->settings();
    const double L = s.length;
    const double k = 2*sph::pi*s.waves/L;
    const double scale = std::sqrt(sigma/(c.rho0*R*R*R));
    const double omegaTheory = sph::rayleighGrowthRate(sigma, c.rho0, R, k*R);
    const double omegaFastest = sph::rayleighGrowthRate(sigma, c.rho0, R, sph::rayleighFastestKR);
    const sph::GrowthFit fit = sph::fitGrowthRate(t, amplitude, s.fitLow, s.fitHigh, breakup);
    const double nan = std::numeric_limits<double>::quiet_NaN();

    std::ostringstream setup, theory, measured;
    setup << "jet: " << jet->settings().length << " m periodic along (" << s.axis.transpose()
          << "), R = " << sci(R) << " m (" << sph::formatFixed(R/c.l0, 2)
          << " l0, from the particle volume), l0 = " << c.l0 << " m, rho0 = " << c.rho0
          << ", sigma = " << sigma;
    theory << "Rayleigh (inviscid): lambda_opt = 2 pi R/" << sph::rayleighFastestKR << " = "
           << sci(2*sph::pi*R/sph::rayleighFastestKR) << " m, L/lambda_opt = "
           << sph::formatFixed(prediction, 3) << " drops; omega at kR = "
           << sph::formatFixed(k*R, 4) << " (" << s.waves << " waves): "
           << sci(omegaTheory) << " 1/s = " << sph::formatFixed(omegaTheory/scale, 4)
           << " sqrt(sigma/(rho0 R^3)); fastest " << sci(omegaFastest) << " 1/s";
    if (fit.valid)
    {
        measured << "measured growth rate " << sci(fit.rate) << " 1/s (error "
                 << sph::formatFixed(100*(fit.rate/omegaTheory - 1), 1) << " %) from "
                 << fit.samples << " samples, t = " << fit.tStart << " - " << fit.tEnd
                 << " s, amplitude " << s.fitLow << " - " << s.fitHigh;
    }
    else
    {
        measured << "no growth rate: fewer than 3 samples before break-up with the amplitude"
                    " in " << s.fitLow << " - " << s.fitHigh;
    }

    sph::PostProcessingFile dat(caseDir, "jetBreakup", times.front().name, "jetBreakup.dat",
        {"Time", "drops", "dropsOverPrediction", "neckMin", "neckMax", "amplitude", "satellites"});
    dat.comment(setup.str());
    dat.comment(theory.str());
    dat.comment(measured.str());
    dat.comment("drops: the main drops, finite structures of >= " + std::to_string(s.minDropParticles)
                + " particles (linking length " + sph::formatFixed(s.linkingLength, 2)
                + " l0, across the periodic ends) and of at least a quarter of one fastest-mode"
                  " wavelength's particles; satellites: the smaller ones;"
                  " dropsOverPrediction = drops/(L/lambda_opt)");
    dat.comment("neckMin, neckMax: smallest and largest radius of the profile [m];"
                " amplitude: relative, of the mode of " + std::to_string(s.waves) + " waves");
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        dat.row({t[i], drops[i], ratio[i], neckMin[i], neckMax[i], amplitude[i], satellites[i]});
    }
    dat.close();

    // Lines through the fit's mid point (without a fit, the theory's through
    // the first sample).
    sph::PostProcessingFile growth(caseDir, "jetBreakup", times.front().name, "growthRate.dat",
        {"Time", "theory", "fit"});
    growth.comment(theory.str());
    growth.comment(measured.str());
    growth.comment("amplitude lines: theory a_m exp(omega (t - t_m)), fit a_m exp(rate (t - t_m)),"
                   " t_m the fit's mid time (without a fit: the first sample; fit nan)");
    double tMid = t.front(), aMid = amplitude.front();
    if (fit.valid)
    {
        tMid = 0.5*(fit.tStart + fit.tEnd);
        double sum = 0;
        std::size_t m = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
        {
            if (t[i] >= fit.tStart && t[i] <= fit.tEnd)
            {
                sum += std::log(amplitude[i]) - fit.rate*(t[i] - tMid);
                ++m;
            }
        }
        aMid = std::exp(sum/double(m));
    }
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        growth.row({t[i], aMid*std::exp(omegaTheory*(t[i] - tMid)),
                    fit.valid ? aMid*std::exp(fit.rate*(t[i] - tMid)) : nan});
    }
    growth.close();

    const bool broken = breakup < times.size();
    std::cout << "\n" << setup.str() << "\n" << theory.str() << "\n" << measured.str() << "\n";
    if (broken)
    {
        std::cout << "Break-up (no unbroken jet left) at t = " << t[breakup] << " s\n";
    }
    else
    {
        std::cout << "The jet has not broken up by t = " << t.back() << " s\n";
    }
    std::cout << "Main drops at t = " << t.back() << " s: " << drops.back()
              << " (and " << satellites.back() << " satellites) against L/lambda_opt = "
              << sph::formatFixed(prediction, 3) << " (ratio " << sph::formatFixed(ratio.back(), 3)
              << ")";
    if (!lastDrops.empty())
    {
        std::cout << "; particles per drop:";
        for (std::size_t n : lastDrops) std::cout << " " << n;
    }
    std::cout << "\n\nwriting " << fs::relative(dat.path(), caseDir).string() << "\n";

    if (app.found("check"))
    {
        const bool countOk = std::abs(ratio.back() - 1) <= 0.25;
        std::cout << "check: jet broken up " << (broken ? "yes" : "no") << ", main drop count within 25 %"
                  " of L/lambda_opt " << (countOk ? "yes" : "no") << "\n";
        if (!broken || !countOk)
        {
            throw sph::Error("jetBreakup -check failed: " + std::string(broken ? "" : "no break-up; ")
                             + sph::formatFixed(drops.back(), 0) + " main drops against "
                             + sph::formatFixed(prediction, 3) + " predicted");
        }
    }
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("jetBreakup",
        "Drops, neck radius and mode growth of a periodic liquid jet against Rayleigh:"
        " postProcessing/jetBreakup/<t0>/jetBreakup.dat");
    app.addTimeOptions();
    app.addCloudOption();
    app.options().add_options()
        ("check", "exit status 1 unless the jet has broken up at the last time into"
            " L/lambda_opt drops within 25 %");
    return app.run(argc, argv, run);
}
